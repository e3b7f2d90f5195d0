#include "core/geometry/CircleFit.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "core/util/Statistics.h"

namespace sw {

std::optional<Circle2> fitCircleAlgebraic(const std::vector<Eigen::Vector2d>& pts,
                                          const std::vector<char>& use) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();  // the normal equations normal * x = rhs
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (use[i] == 0) continue;
    const Eigen::Vector3d row(pts[i].x(), pts[i].y(), 1.0);
    normal += row * row.transpose();
    rhs -= row * pts[i].squaredNorm();
    ++n;
  }
  if (n < 3) return std::nullopt;
  const Eigen::Vector3d x = normal.ldlt().solve(rhs);
  if (!x.allFinite()) return std::nullopt;
  Circle2 c;
  c.centre = -0.5 * x.head<2>();
  const double r2 = c.centre.squaredNorm() - x.z();
  if (!(r2 > 0)) return std::nullopt;
  c.radius = std::sqrt(r2);
  return c;
}

std::optional<Circle2> fitCircleRobust(const std::vector<Eigen::Vector2d>& pts, int iterations,
                                       double* spread) {
  std::vector<char> use(pts.size(), 1);
  std::optional<Circle2> c = fitCircleAlgebraic(pts, use);
  std::vector<double> residual(pts.size());
  for (int iteration = 0; iteration < iterations && c; ++iteration) {
    for (std::size_t i = 0; i < pts.size(); ++i)
      residual[i] = std::abs((pts[i] - c->centre).norm() - c->radius);
    const double sigma = 1.4826 * median(residual);
    if (spread != nullptr) *spread = sigma;
    const double limit = std::max(3.0 * sigma, 0.01);  // metres
    for (std::size_t i = 0; i < pts.size(); ++i)
      use[i] = residual[i] <= limit ? 1 : 0;
    c = fitCircleAlgebraic(pts, use);
  }
  return c;
}

}  // namespace sw
