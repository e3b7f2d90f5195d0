#pragma once
// Internal to core/change: from the changed voxels of the slice comparison to measured changes
// (ChangeDetection.h). Changed voxels are connected in 3D (26-neighbours of one kind), clusters
// closer than the merge gap are joined, and each cluster is measured on the surface points of
// both volumes inside it.

#include <Eigen/Core>
#include <vector>

#include "core/change/ChangeDetection.h"
#include "core/change/Changes.h"
#include "core/tsd/TsdVolume.h"

namespace sw {

struct ChangedVoxel {
  VoxelIndex v;  // reference lattice
  ChangeKind kind;
};

// The shaft's centre line from the reference wall's centroid per voxel layer, smoothed along
// depth: where bearings are measured from.
class ShaftCentreLine {
 public:
  void add(double z_world, const Eigen::Vector2d& centre_xy, double weight);
  // Sorts the layers and averages each over +-window_m of depth.
  void finish(double window_m);
  bool empty() const { return z_.empty(); }
  Eigen::Vector2d centreAt(double z_world) const;
  // Degrees clockwise from +y (north), [0, 360).
  double bearingDeg(const Eigen::Vector3d& p_world) const;

 private:
  std::vector<double> z_, w_;
  std::vector<Eigen::Vector2d> c_;
};

struct ClusterContext {
  const TsdVolume& reference;
  const TsdVolume& current;
  Eigen::Vector3i offset;  // (current origin - reference origin) / voxel
  const ChangeConfig& config;
  const DetectionLimit& limit;
  const ShaftCentreLine& axis;
};

// Groups of indices into `voxels`: 26-connected voxels of one kind, and groups of one kind
// closer than `gap_voxels` (Euclidean, in voxels) merged. Groups are ordered by their first voxel.
std::vector<std::vector<std::size_t>> clusterVoxels(const std::vector<ChangedVoxel>& voxels,
                                                    double gap_voxels);

std::vector<DetectedChange> measureChanges(const std::vector<ChangedVoxel>& voxels,
                                           const ClusterContext& context);
std::vector<UncoveredArea> measureUncovered(const std::vector<ChangedVoxel>& voxels,
                                            const ClusterContext& context);

}  // namespace sw
