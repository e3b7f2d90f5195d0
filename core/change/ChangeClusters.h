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
  double compared_length_m = 0;  // the length of shaft whose walls were compared
};

// The false-alarm limit on the excess volume, from the excess volumes of all clusters, nearly
// all of them noise. Above their median they fall off about exponentially; the scale comes from
// the body of the distribution, the median and the upper quartile, which the few real changes
// cannot move (a short shaft with many changes has a tenth or more of its clusters from them,
// enough to set any upper percentile), times kTailToBody: far out the tail is heavier than the
// body's exponential. The limit is where that tail expects `rate_per_100m` clusters per 100 m of
// `length_m`. No limit (0) with fewer than kMinTailClusters clusters, a rate of 0 or no length.
inline constexpr std::size_t kMinTailClusters = 50;
// The scale of the far tail (from the 75th to the 95th percentile) over that of the body (50th to
// 75th), measured on the noise clusters of four simulated shafts with 250 to 1,100 clusters each
// (nochange, survey122, and stretches of nochange and deep1000 without changes): 1.18 to 1.32.
inline constexpr double kTailToBody = 1.3;
struct ExcessTail {
  double scale_m3 = 0;  // 0: not fitted
  double limit_m3 = 0;  // 0: none
};
ExcessTail fitExcessTail(std::vector<double> excess_m3, double length_m, double rate_per_100m);

// What measureChanges found, with the limit the clusters' tail set.
struct MeasuredChanges {
  std::vector<DetectedChange> changes;
  std::size_t clusters = 0;  // clusters measured (the tail's population)
  ExcessTail tail;
  std::size_t below_excess = 0;  // clusters above the splinter area that the limit turned away
};

// Groups of indices into `voxels`: 26-connected voxels of one kind, and groups of one kind
// closer than `gap_voxels` (Euclidean, in voxels) merged. Groups are ordered by their first voxel.
std::vector<std::vector<std::size_t>> clusterVoxels(const std::vector<ChangedVoxel>& voxels,
                                                    double gap_voxels);

MeasuredChanges measureChanges(const std::vector<ChangedVoxel>& voxels,
                               const ClusterContext& context);
std::vector<UncoveredArea> measureUncovered(const std::vector<ChangedVoxel>& voxels,
                                            const ClusterContext& context);

}  // namespace sw
