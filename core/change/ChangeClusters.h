#pragma once
// Internal to core/change: from the changed voxels of the slice comparison to measured changes
// (ChangeDetection.h). Changed voxels are connected in 3D (26-neighbours of one kind), clusters
// closer than the merge gap are joined, and each cluster is measured on the surface points of
// both volumes inside it.

#include <Eigen/Core>
#include <vector>

#include "core/change/ChangeDetection.h"
#include "core/change/Changes.h"
#include "core/change/ShaftAxis.h"
#include "core/tsd/TsdVolume.h"

namespace sw {

struct ChangedVoxel {
  VoxelIndex v;  // reference lattice
  ChangeKind kind;
};

struct ClusterContext {
  const TsdVolume& reference;
  const TsdVolume& current;
  Eigen::Vector3i offset;  // (current origin - reference origin) / voxel
  const ChangeConfig& config;
  const DetectionLimit& limit;
  const ShaftAxis& axis;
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
