// The data and geometry of a change's cross-section (CrossSection.h); the drawing is in
// CrossSectionRender.cpp.
#include "core/change/CrossSection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sw {
namespace {

Eigen::Vector2d pixelCentre(const SliceImage& s, int col, int row) {
  return {s.x0 + col * s.pixel_m, s.y0 + row * s.pixel_m};
}

// Where the tsd crosses zero between two voxel centres (linear).
Eigen::Vector2d crossing(const Eigen::Vector2d& pa, float va, const Eigen::Vector2d& pb, float vb) {
  const double t = static_cast<double>(va) / (static_cast<double>(va) - static_cast<double>(vb));
  return pa + t * (pb - pa);
}

}  // namespace

std::vector<Segment2> sliceOutline(const SliceImage& s) {
  std::vector<Segment2> out;
  if (s.empty()) return out;
  for (int row = 0; row + 1 < s.height; ++row)
    for (int col = 0; col + 1 < s.width; ++col) {
      // Corners counter-clockwise from the south-west; edge k joins corner k and k + 1.
      const std::array<std::array<int, 2>, 4> c = {
          {{col, row}, {col + 1, row}, {col + 1, row + 1}, {col, row + 1}}};
      std::array<float, 4> v{};
      bool observed = true;
      for (std::size_t k = 0; k < 4 && observed; ++k) {
        observed = s.observed(c[k][0], c[k][1]);
        v[k] = s.tsd[s.index(c[k][0], c[k][1])];
      }
      if (!observed) continue;
      std::array<Eigen::Vector2d, 4> p;
      std::array<bool, 4> cut{};
      int cuts = 0;
      for (std::size_t k = 0; k < 4; ++k) {
        const std::size_t k1 = (k + 1) % 4;
        cut[k] = (v[k] < 0) != (v[k1] < 0);
        if (!cut[k]) continue;
        p[k] = crossing(pixelCentre(s, c[k][0], c[k][1]), v[k], pixelCentre(s, c[k1][0], c[k1][1]),
                        v[k1]);
        ++cuts;
      }
      if (cuts == 2) {
        std::array<std::size_t, 2> e{};
        std::size_t m = 0;
        for (std::size_t k = 0; k < 4; ++k)
          if (cut[k]) e[m++] = k;
        out.push_back({p[e[0]], p[e[1]]});
      } else if (cuts == 4) {
        // A saddle: the cell centre's mean decides which diagonal pair is connected.
        const bool centre_rock = (v[0] + v[1] + v[2] + v[3]) < 0;
        if (centre_rock == (v[0] < 0)) {  // corners 0 and 2 connected: cut off 1 and 3
          out.push_back({p[0], p[1]});
          out.push_back({p[2], p[3]});
        } else {  // cut off 0 and 2
          out.push_back({p[3], p[0]});
          out.push_back({p[1], p[2]});
        }
      }
    }
  return out;
}

std::optional<double> outlineDistance(const std::vector<Segment2>& outline,
                                      const Eigen::Vector2d& from, double bearing_deg) {
  const double b = bearing_deg * std::numbers::pi / 180.0;
  const Eigen::Vector2d d(std::sin(b), std::cos(b));  // clockwise from +y
  double best = std::numeric_limits<double>::infinity();
  for (const Segment2& s : outline) {
    // from + t d = a + u (b - a): solve the 2x2 system by cross products.
    const Eigen::Vector2d e = s.b - s.a;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) < 1e-15) continue;
    const Eigen::Vector2d w = s.a - from;
    const double t = (w.x() * e.y() - w.y() * e.x()) / den;
    const double u = (w.x() * d.y() - w.y() * d.x()) / den;
    if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
  }
  if (!std::isfinite(best)) return std::nullopt;
  return best;
}

std::vector<Eigen::Vector2d> boxSection(const Box3& box, double z_world) {
  std::array<Eigen::Vector3d, 8> corner;
  for (int k = 0; k < 8; ++k) {
    Eigen::Vector3d p = box.center;
    for (int a = 0; a < 3; ++a)
      p += (((k >> a) & 1) != 0 ? 0.5 : -0.5) * box.extent[a] * box.axes.row(a).transpose();
    corner[static_cast<std::size_t>(k)] = p;
  }
  // The 12 edges join corners that differ in one bit.
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int j = i | bit;
      if (j == i) continue;
      const Eigen::Vector3d& p = corner[static_cast<std::size_t>(i)];
      const Eigen::Vector3d& q = corner[static_cast<std::size_t>(j)];
      const double dp = p.z() - z_world, dq = q.z() - z_world;
      if ((dp < 0) == (dq < 0) && dp != 0) continue;
      if (dp == dq) {  // an edge lying in the plane
        pts.emplace_back(p.head<2>());
        pts.emplace_back(q.head<2>());
        continue;
      }
      const double t = dp / (dp - dq);
      pts.emplace_back((p + t * (q - p)).head<2>());
    }
  if (pts.size() < 3) return {};
  // Convex hull by angle about the mean (the section of a box is convex).
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : pts)
    m += p;
  m /= static_cast<double>(pts.size());
  std::sort(pts.begin(), pts.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::atan2(a.y() - m.y(), a.x() - m.x()) < std::atan2(b.y() - m.y(), b.x() - m.x());
  });
  std::vector<Eigen::Vector2d> hull;
  for (const Eigen::Vector2d& p : pts)
    if (hull.empty() || (p - hull.back()).norm() > 1e-9) hull.push_back(p);
  if (hull.size() > 1 && (hull.front() - hull.back()).norm() <= 1e-9) hull.pop_back();
  return hull.size() >= 3 ? hull : std::vector<Eigen::Vector2d>{};
}

CrossSectionData sampleCrossSection(const TsdVolume& reference, const TsdVolume& current,
                                    const ShaftAxis& axis, double z_world) {
  if (reference.blockCount() == 0)
    throw std::invalid_argument("cross-section: the reference volume is empty");
  if (current.blockCount() == 0)
    throw std::invalid_argument("cross-section: the current volume is empty");
  if (reference.config().voxel_size_m != current.config().voxel_size_m)
    throw std::invalid_argument("cross-section: voxel sizes differ (reference " +
                                std::to_string(reference.config().voxel_size_m) + " m, current " +
                                std::to_string(current.config().voxel_size_m) + " m)");
  if (!std::isfinite(z_world)) throw std::invalid_argument("cross-section: height is not finite");
  CrossSectionData d;
  d.reference_slice = extractSlice(reference, z_world);
  d.current_slice = extractSlice(current, z_world);
  if (d.reference_slice.empty() && d.current_slice.empty())
    throw std::invalid_argument(
        "cross-section: neither volume has a voxel layer at z = " + std::to_string(z_world) + " m");
  // Volumes of one voxel size share the lattice of voxel centres (TsdVolume.h): the same layer.
  d.z_world = d.reference_slice.empty() ? d.current_slice.z_world : d.reference_slice.z_world;
  d.centre = axis.centreAt(d.z_world);
  d.reference = sliceOutline(d.reference_slice);
  d.current = sliceOutline(d.current_slice);
  return d;
}

}  // namespace sw
