#pragma once
// The shaft's centre line, estimated from the wall of the reference volume: the bearing and the
// developed view of a change are taken about it (DESIGN.md: bearing is degrees clockwise from +y,
// north, seen from above, in [0, 360)).
//
// The wall's zero crossings (extractSurfacePoints) with a roughly horizontal normal are binned by
// height. Each bin gets a centre: a robust circle fit when the wall is round (it stays right when
// only part of the circumference was seen), else the middle of the wall points' trimmed extent in
// x and y (a rectangular shaft, or any centrally symmetric section). Bins with too few points are
// interpolated from their neighbours; the centre is linear in z between bin centres and constant
// beyond the ends. Frames: world x, y (metres), z up.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/tsd/Mesh.h"
#include "core/tsd/TsdVolume.h"
#include "core/util/Progress.h"

namespace sw {

struct ShaftAxisConfig {
  double bin_m = 0.5;           // height of a depth bin (metres)
  std::size_t min_points = 50;  // a bin with fewer wall points is interpolated
  // Points whose normal has |n_z| above this are floors, tops of buntons and ledges: not wall.
  double max_normal_z = 0.5;
  // The wall is read a stretch of height at a time, holding the points of about this many
  // blocks at once (a few tens of megabytes at the default); the axis does not depend on it.
  std::size_t stretch_blocks = 65536;

  // Throws std::invalid_argument naming the bad parameter.
  void validate() const;
};

class ShaftAxis {
 public:
  enum class Fit { Circle, Extent, Interpolated };
  struct Sample {
    double z = 0;                                      // world z of the bin centre
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // world x, y
    double radius_m = 0;     // median distance of the bin's wall points from the centre
    std::size_t points = 0;  // wall points used
    Fit fit = Fit::Interpolated;
  };

  ShaftAxis() = default;
  // `samples` at z0, z0 + bin_m, ... (increasing z, evenly spaced, at least one). Throws
  // std::invalid_argument otherwise.
  ShaftAxis(std::vector<Sample> samples, double bin_m);

  bool empty() const { return samples_.empty(); }
  // World x, y of the axis at height z (metres). O(1).
  Eigen::Vector2d centreAt(double z_world) const;
  // Bearing of p about the axis at p's height: degrees clockwise from +y, in [0, 360). O(1).
  double bearingDeg(const Eigen::Vector3d& p_world) const;
  // Horizontal distance of p from the axis at its height (metres).
  double radialDistance(const Eigen::Vector3d& p_world) const;
  // Both at once.
  struct Polar {
    double bearing_deg = 0, radius_m = 0;
  };
  Polar polar(const Eigen::Vector3d& p_world) const;
  // Typical wall distance from the axis at z (interpolated like the centre).
  double radiusAt(double z_world) const;
  // Median of the samples' radii (metres): the radius the developed view unrolls at.
  double typicalRadius() const;

  const std::vector<Sample>& samples() const { return samples_; }
  double binM() const { return bin_m_; }
  double zMin() const;  // centre of the lowest bin
  double zMax() const;  // centre of the highest bin

 private:
  // Index of the lower sample and the weight of the upper one for height z.
  void locate(double z_world, std::size_t* i, double* t) const;

  std::vector<Sample> samples_;
  double bin_m_ = 0.5;
};

// From the reference volume's zero crossings. Throws std::invalid_argument when the volume is
// empty or holds no wall surface, Cancelled when cancelled.
ShaftAxis estimateShaftAxis(const TsdVolume& reference, const ShaftAxisConfig& config = {},
                            Progress& progress = NullProgress::instance());
// The same from surface points already extracted (their `origin` places them in the world).
ShaftAxis estimateShaftAxis(const SurfacePoints& wall, const ShaftAxisConfig& config = {});

}  // namespace sw
