#pragma once
// Circles fitted to the wall points of a horizontal slice of a shaft: import-cloud uses them for
// the axis of a whole-shaft cloud, change detection for the axis bearings are measured about.
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace sw {

struct Circle2 {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0;
};

// Kasa's algebraic fit, x^2 + y^2 + D x + E y + F = 0 by linear least squares, on the points
// marked in `use` (same size as `pts`). nullopt for fewer than 3 points or a degenerate set.
std::optional<Circle2> fitCircleAlgebraic(const std::vector<Eigen::Vector2d>& pts,
                                          const std::vector<char>& use);

// Refits `iterations` times on the points within three robust sigmas (1.4826 MAD of the radial
// residual, at least 1 cm) of the circle, so that buntons, pipes and cables inside the shaft do
// not pull the centre. `spread`, when given, receives the last robust sigma (metres).
std::optional<Circle2> fitCircleRobust(const std::vector<Eigen::Vector2d>& pts, int iterations,
                                       double* spread = nullptr);

}  // namespace sw
