#include "core/change/ChangeClusters.h"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "core/align/CloudKdTree.h"
#include "core/util/Statistics.h"

namespace sw {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct VoxelHash {
  std::size_t operator()(const VoxelIndex& v) const {
    std::uint64_t h = static_cast<std::uint32_t>(v.x);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(v.y);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(v.z);
    return static_cast<std::size_t>(h * 0x9E3779B97F4A7C15ull >> 16);
  }
};

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

 private:
  std::vector<std::size_t> parent_, size_;
};

int floorDiv(int a, int b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

// What a volume knows at a world point: the trilinear tsd where it is fused, +1 where it saw
// through the free-space cell, NaN otherwise.
float knownAt(const TsdVolume& volume, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3f p = volume.toVolume(p_world);
  if (const std::optional<float> t = volume.interpolate(p)) return *t;
  const VoxelIndex v = volume.nearestVoxel(p);
  const Voxel voxel = volume.voxel(v);
  if (voxel.observed()) return voxel.tsd();
  return volume.freeSpace().seenFree(v) ? 1.0f : kNaN;
}

// Zero crossings of `volume` on the voxel edges touching the cluster, each edge once (world).
std::vector<Eigen::Vector3d> clusterSurface(const TsdVolume& volume, const Eigen::Vector3i& offset,
                                            const std::vector<VoxelIndex>& cluster,
                                            const std::unordered_set<VoxelIndex, VoxelHash>& in,
                                            const Eigen::Vector3d& reference_origin, double voxel,
                                            int min_weight) {
  auto value = [&](const VoxelIndex& v_ref) {
    const Voxel v =
        volume.voxel({v_ref.x - offset.x(), v_ref.y - offset.y(), v_ref.z - offset.z()});
    return v.weight >= min_weight ? v.tsd() : kNaN;
  };
  std::vector<Eigen::Vector3d> out;
  for (const VoxelIndex& v : cluster) {
    const float a = value(v);
    if (std::isnan(a)) continue;
    for (int axis = 0; axis < 3; ++axis)
      for (int dir : {1, -1}) {
        VoxelIndex u = v;
        (axis == 0 ? u.x : axis == 1 ? u.y : u.z) += dir;
        if (dir < 0 && in.count(u) != 0) continue;  // counted from u
        const float b = value(u);
        if (std::isnan(b) || (a > 0) == (b > 0)) continue;
        const double t = a / (a - b);
        Eigen::Vector3d p_vox(v.x, v.y, v.z);
        p_vox[axis] += dir * t;
        out.push_back(reference_origin + voxel * p_vox);
      }
  }
  return out;
}

// Every zero crossing of `volume` on the voxel edges inside the box [lo, hi] (reference lattice,
// inclusive), world frame. The box is walked block by block and the blocks `volume` lacks are
// passed whole: the box is padded by the displacement search radius, so most of it is the
// shaft's empty inside.
std::vector<Eigen::Vector3f> surfaceInBox(const TsdVolume& volume, const Eigen::Vector3i& offset,
                                          const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
                                          const Eigen::Vector3d& reference_origin, double voxel,
                                          int min_weight) {
  // In `volume`'s own lattice from here on.
  const VoxelIndex lo_v{lo.x() - offset.x(), lo.y() - offset.y(), lo.z() - offset.z()};
  const VoxelIndex hi_v{hi.x() - offset.x(), hi.y() - offset.y(), hi.z() - offset.z()};
  const BlockIndex b0 = blockOf(lo_v), b1 = blockOf(hi_v);
  auto value = [&](const Voxel& v) { return v.weight >= min_weight ? v.tsd() : kNaN; };
  std::vector<Eigen::Vector3f> out;
  for (int bz = b0.z; bz <= b1.z; ++bz)
    for (int by = b0.y; by <= b1.y; ++by)
      for (int bx = b0.x; bx <= b1.x; ++bx) {
        const BlockIndex b{bx, by, bz};
        const VoxelBlock* block = inPackableRange(b) ? volume.findBlock(b) : nullptr;
        if (block == nullptr) continue;
        const VoxelIndex first = firstVoxel(b);
        const int x0 = std::max(lo_v.x, first.x), x1 = std::min(hi_v.x, first.x + kBlockSide - 1);
        const int y0 = std::max(lo_v.y, first.y), y1 = std::min(hi_v.y, first.y + kBlockSide - 1);
        const int z0 = std::max(lo_v.z, first.z), z1 = std::min(hi_v.z, first.z + kBlockSide - 1);
        for (int z = z0; z <= z1; ++z)
          for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
              const VoxelIndex v{x, y, z};
              const int k = offsetInBlock(v);
              const float a = value((*block)[static_cast<std::size_t>(k)]);
              if (std::isnan(a)) continue;
              const int along[3] = {x - first.x, y - first.y, z - first.z};
              for (int axis = 0; axis < 3; ++axis) {
                constexpr int kStride[3] = {1, kBlockSide, kBlockSide * kBlockSide};
                // The neighbour is in this block unless v lies on its far face.
                const Voxel next =
                    along[axis] + 1 < kBlockSide
                        ? (*block)[static_cast<std::size_t>(k + kStride[axis])]
                        : volume.voxel({x + (axis == 0), y + (axis == 1), z + (axis == 2)});
                const float c = value(next);
                if (std::isnan(c) || (a > 0) == (c > 0)) continue;
                Eigen::Vector3d p(x + offset.x(), y + offset.y(), z + offset.z());
                p[axis] += static_cast<double>(a / (a - c));
                out.push_back((reference_origin + voxel * p).cast<float>());
              }
            }
      }
  return out;
}

Box3 pcaBox(const std::vector<Eigen::Vector3d>& points) {
  Box3 box;
  if (points.empty()) return box;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points)
    mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points)
    cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  // Largest spread first; right-handed.
  Eigen::Matrix3d axes;
  axes.row(0) = eig.eigenvectors().col(2).transpose();
  axes.row(1) = eig.eigenvectors().col(1).transpose();
  axes.row(2) = axes.row(0).cross(axes.row(1)).normalized();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = axes * (p - mean);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  box.axes = axes;
  box.extent = hi - lo;
  box.center = mean + axes.transpose() * (0.5 * (lo + hi));
  return box;
}

// Area of the points seen along the box's third axis, on a grid of `cell` metres.
double footprintArea(const std::vector<Eigen::Vector3d>& points, const Box3& box, double cell) {
  std::unordered_set<std::uint64_t> cells;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = box.axes * (p - box.center);
    const auto i = static_cast<std::int64_t>(std::floor(q.x() / cell));
    const auto j = static_cast<std::int64_t>(std::floor(q.y() / cell));
    cells.insert(static_cast<std::uint64_t>(i + (1 << 30)) << 32 |
                 static_cast<std::uint32_t>(j + (1 << 30)));
  }
  return static_cast<double>(cells.size()) * cell * cell;
}

// How near a small fragment must lie to the fragments that place a change's box to place it too
// (boxVoxels), metres: less than half the merge gap. The edge fragments of the simulated bulges
// lie 4 to 13 cm from the bulge; the noise splinter that rect60 joins to a bulge in a corner
// lies 19 cm away.
constexpr double kEdgeGapM = 0.08;

// The voxels of a cluster that place its box: those of its fragments (the 26-connected parts
// that the merge gap joined into it) that are not splinters on their own, and the small
// fragments at their edge. A splinter of noise beside a change joins it within the gap and adds
// to its area and displacement, but in the box it would stretch the change by the gap and move
// its centre (by 14 cm on a 0.4 m bulge in a corner of rect60). Empty when every voxel places
// it: one fragment, or none that reaches the splinter area on its own (a change that the noise
// broke into pieces).
std::unordered_set<VoxelIndex, VoxelHash> boxVoxels(const std::vector<VoxelIndex>& cluster,
                                                    double voxel, double min_area_m2) {
  std::vector<ChangedVoxel> as_changed;
  as_changed.reserve(cluster.size());
  for (const VoxelIndex& v : cluster)
    as_changed.push_back({v, ChangeKind::Gain});  // one kind: only the connectivity counts
  std::vector<std::vector<VoxelIndex>> fragments;
  for (const std::vector<std::size_t>& group : clusterVoxels(as_changed, 1.0)) {
    std::vector<VoxelIndex>& fragment = fragments.emplace_back();
    fragment.reserve(group.size());
    for (std::size_t i : group)
      fragment.push_back(cluster[i]);
  }
  std::unordered_set<VoxelIndex, VoxelHash> kept;
  if (fragments.size() == 1) return kept;
  std::vector<bool> placing(fragments.size(), false);
  for (std::size_t i = 0; i < fragments.size(); ++i) {
    std::vector<Eigen::Vector3d> centres;
    centres.reserve(fragments[i].size());
    for (const VoxelIndex& v : fragments[i])
      centres.emplace_back(voxel * v.x, voxel * v.y, voxel * v.z);
    if (footprintArea(centres, pcaBox(centres), voxel) >= min_area_m2) {
      placing[i] = true;
      kept.insert(fragments[i].begin(), fragments[i].end());
    }
  }
  if (kept.empty()) return kept;
  // The change's own edge, broken off by the noise where the displacement tapers below the
  // threshold, lies close to it: a small fragment within kEdgeGapM of the fragments that
  // place the box places it too, and so on outwards.
  const int r = std::max(1, static_cast<int>(std::lround(kEdgeGapM / voxel)));
  auto touches = [&](const std::vector<VoxelIndex>& fragment) {
    for (const VoxelIndex& v : fragment)
      for (int dz = -r; dz <= r; ++dz)
        for (int dy = -r; dy <= r; ++dy)
          for (int dx = -r; dx <= r; ++dx)
            if (dx * dx + dy * dy + dz * dz <= r * r &&
                kept.count({v.x + dx, v.y + dy, v.z + dz}) != 0)
              return true;
    return false;
  };
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t i = 0; i < fragments.size(); ++i)
      if (!placing[i] && touches(fragments[i])) {
        placing[i] = grew = true;
        kept.insert(fragments[i].begin(), fragments[i].end());
      }
  }
  if (kept.size() == cluster.size()) kept.clear();
  return kept;
}

// Whether a surface point found at the edges of the cluster's voxels lies at one of `voxels`
// (reference lattice; empty: all of them).
bool atVoxels(const Eigen::Vector3d& p_world,
              const std::unordered_set<VoxelIndex, VoxelHash>& voxels,
              const Eigen::Vector3d& reference_origin, double voxel) {
  if (voxels.empty()) return true;
  const Eigen::Vector3d q = (p_world - reference_origin) / voxel;
  const VoxelIndex v{static_cast<std::int32_t>(std::lround(q.x())),
                     static_cast<std::int32_t>(std::lround(q.y())),
                     static_cast<std::int32_t>(std::lround(q.z()))};
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (voxels.count({v.x + dx, v.y + dy, v.z + dz}) != 0) return true;
  return false;
}

// Standard normal cumulative distribution.
double normalCdf(double x) {
  return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

}  // namespace

std::vector<std::vector<std::size_t>> clusterVoxels(const std::vector<ChangedVoxel>& voxels,
                                                    double gap_voxels) {
  std::unordered_map<VoxelIndex, std::size_t, VoxelHash> index;
  index.reserve(voxels.size());
  for (std::size_t i = 0; i < voxels.size(); ++i)
    index.emplace(voxels[i].v, i);
  DisjointSets sets(voxels.size());
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const VoxelIndex& v = voxels[i].v;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = index.find({v.x + dx, v.y + dy, v.z + dz});
          if (it != index.end() && voxels[it->second].kind == voxels[i].kind)
            sets.join(i, it->second);
        }
  }
  // Join groups closer than the gap: voxels are bucketed in cells of the gap's size, and pairs of
  // voxels in neighbouring cells compared while their groups differ.
  const int cell = std::max(1, static_cast<int>(std::ceil(gap_voxels)));
  if (gap_voxels > 1.5) {
    std::unordered_map<VoxelIndex, std::vector<std::size_t>, VoxelHash> cells;
    auto cellOf = [&](const VoxelIndex& v) {
      return VoxelIndex{floorDiv(v.x, cell), floorDiv(v.y, cell), floorDiv(v.z, cell)};
    };
    for (std::size_t i = 0; i < voxels.size(); ++i)
      cells[cellOf(voxels[i].v)].push_back(i);
    const double gap2 = gap_voxels * gap_voxels;
    for (std::size_t i = 0; i < voxels.size(); ++i) {
      const VoxelIndex& v = voxels[i].v;
      const VoxelIndex c = cellOf(v);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const auto it = cells.find({c.x + dx, c.y + dy, c.z + dz});
            if (it == cells.end()) continue;
            for (std::size_t j : it->second) {
              if (j <= i || voxels[j].kind != voxels[i].kind) continue;
              if (sets.find(i) == sets.find(j)) continue;
              const VoxelIndex& u = voxels[j].v;
              const double d2 =
                  std::pow(u.x - v.x, 2) + std::pow(u.y - v.y, 2) + std::pow(u.z - v.z, 2);
              if (d2 <= gap2) sets.join(i, j);
            }
          }
    }
  }
  std::unordered_map<std::size_t, std::size_t> group_of_root;
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const auto [it, fresh] = group_of_root.try_emplace(sets.find(i), groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(i);
  }
  return groups;
}

namespace {

// One cluster of changed voxels of one kind measured on the surfaces of both volumes; nothing
// where it has no measurable displacement. Splinters are measured too (the false-alarm limit
// is fitted to every cluster); the caller drops them.
// `placing`: the voxels that place the box (atVoxels), or null for boxVoxels of the cluster.
std::optional<DetectedChange> measureCluster(
    const std::vector<VoxelIndex>& cluster, ChangeKind kind, const ClusterContext& ctx,
    const std::unordered_set<VoxelIndex, VoxelHash>* placing = nullptr) {
  const double voxel = ctx.reference.config().voxel_size_m;
  const std::unordered_set<VoxelIndex, VoxelHash> in(cluster.begin(), cluster.end());
  const std::vector<Eigen::Vector3d> cur = clusterSurface(
      ctx.current, ctx.offset, cluster, in, ctx.reference.origin(), voxel, ctx.config.min_weight);
  const std::vector<Eigen::Vector3d> ref =
      clusterSurface(ctx.reference, Eigen::Vector3i::Zero(), cluster, in, ctx.reference.origin(),
                     voxel, ctx.config.min_weight);
  if (cur.size() + ref.size() < 8) return std::nullopt;

  // Displacement: how far the wall moved, from the surface that bounds the change on the
  // free-space side (a gain: the current wall; a loss: the reference wall) to the nearest
  // surface of the other campaign, taken only at points on the kind's side of that surface
  // (the reference tsd at a current wall point is positive for a gain).
  const bool from_current = kind == ChangeKind::Gain;
  const std::vector<Eigen::Vector3d>& own = from_current ? cur : ref;
  const TsdVolume& other = from_current ? ctx.reference : ctx.current;
  const Eigen::Vector3i other_offset = from_current ? Eigen::Vector3i::Zero() : ctx.offset;
  Eigen::Vector3i lo(cluster.front().x, cluster.front().y, cluster.front().z), hi = lo;
  for (const VoxelIndex& v : cluster) {
    lo = lo.cwiseMin(Eigen::Vector3i(v.x, v.y, v.z));
    hi = hi.cwiseMax(Eigen::Vector3i(v.x, v.y, v.z));
  }
  const int margin = static_cast<int>(std::ceil(ctx.config.max_displacement_m / voxel));
  const Eigen::Vector3i pad = Eigen::Vector3i::Constant(margin);
  std::vector<Eigen::Vector3f> other_points =
      surfaceInBox(other, other_offset, lo - pad, hi + pad, ctx.reference.origin(), voxel,
                   ctx.config.min_weight);
  std::vector<double> displacement;
  // Where each displacement ends: the other campaign's wall that bounds the change.
  std::vector<Eigen::Vector3d> moved_to, moved_from;
  std::size_t without_other = 0;
  if (!other_points.empty()) {
    const CloudKdTree tree(std::move(other_points));
    const float max_m = static_cast<float>(ctx.config.max_displacement_m);
    for (const Eigen::Vector3d& s : own) {
      const float t = knownAt(other, s);
      // Where the other campaign knows nothing, or the point lies on the wrong side of its
      // wall, the point says nothing about this change's displacement.
      if (!(t > 0)) continue;
      CloudNeighbour n;
      if (tree.nearest(s.cast<float>(), max_m, &n)) {
        displacement.push_back(std::sqrt(static_cast<double>(n.distance_sq)));
        moved_to.push_back(tree.points()[n.index].cast<double>());
        moved_from.push_back(s);
      } else {
        ++without_other;
      }
    }
  } else {
    without_other = own.size();
  }
  // An installation that is gone (or one that is new) has no wall of the other campaign
  // within reach of much of it: its displacement is its thickness, the smallest side of its
  // box.
  if (4 * without_other > own.size() && own.size() >= 8) {
    displacement.assign(1, pcaBox(own).extent.minCoeff());
    moved_to.clear();
    moved_from.clear();
  }
  if (displacement.empty()) return std::nullopt;

  // The area is that of the changed surfaces of both campaigns, seen along their own thinnest
  // direction, as the splinter limit expects. The box holds the changed material or space: those
  // surfaces and the walls the displacements end on. The compared voxels lie on the free-space
  // side only (the far wall is buried deeper than the tsd reaches), so a box of them alone would
  // sit on the new surface of a gain rather than around what was added; but the ends may reach
  // sideways (the nearest point of a wall round a corner) and turn the box, so they stay out of
  // the area.
  std::vector<Eigen::Vector3d> points = cur;
  points.insert(points.end(), ref.begin(), ref.end());
  const double area_m2 = footprintArea(points, pcaBox(points), voxel);
  // The box leaves out the fragments that are splinters beside the change (boxVoxels).
  const std::unordered_set<VoxelIndex, VoxelHash> own_placing =
      placing ? std::unordered_set<VoxelIndex, VoxelHash>{}
              : boxVoxels(cluster, voxel, ctx.config.min_area_m2);
  const std::unordered_set<VoxelIndex, VoxelHash>& box_voxels = placing ? *placing : own_placing;
  const Eigen::Vector3d& origin = ctx.reference.origin();
  std::vector<Eigen::Vector3d> box_points;
  for (const Eigen::Vector3d& p : points)
    if (atVoxels(p, box_voxels, origin, voxel)) box_points.push_back(p);
  for (std::size_t i = 0; i < moved_to.size(); ++i)
    if (atVoxels(moved_from[i], box_voxels, origin, voxel)) box_points.push_back(moved_to[i]);
  if (box_points.empty()) {
    box_points = std::move(points);
    box_points.insert(box_points.end(), moved_to.begin(), moved_to.end());
  }
  DetectedChange c;
  c.kind = kind;
  c.box = pcaBox(box_points);
  c.area_m2 = area_m2;
  c.max_displacement_m = percentile(displacement, 0.95);
  c.mean_displacement_m = std::accumulate(displacement.begin(), displacement.end(), 0.0) /
                          static_cast<double>(displacement.size());
  c.volume_m3 = c.area_m2 * c.mean_displacement_m;
  c.excess_volume_m3 = c.area_m2 * (c.mean_displacement_m - ctx.limit.threshold_m);
  c.depth_m = -c.box.center.z();
  c.bearing_deg = ctx.axis.bearingDeg(c.box.center);
  const double sigma = std::max(ctx.limit.threshold_m / 1.96, 1e-4);
  c.score = normalCdf((c.mean_displacement_m - ctx.limit.threshold_m) / sigma);
  c.voxels = cluster.size();
  c.z_min = ctx.reference.origin().z() + voxel * lo.z();
  c.z_max = ctx.reference.origin().z() + voxel * hi.z();
  return c;
}

}  // namespace

ExcessTail fitExcessTail(std::vector<double> excess_m3, double length_m, double rate_per_100m) {
  const std::size_t n = excess_m3.size();
  if (n < kMinTailClusters || !(rate_per_100m > 0) || !(length_m > 0)) return {};
  const double q50 = percentile(excess_m3, 0.5), q75 = percentile(excess_m3, 0.75);
  ExcessTail tail;
  tail.scale_m3 = std::max(kTailToBody * (q75 - q50) / std::log(2.0), 1e-12);
  // 0.5 n exp(-(s - q50) / scale) clusters at least s, per the shaft's length.
  const double allowed = rate_per_100m * length_m / 100.0;
  tail.limit_m3 =
      std::max(0.0, q50 + tail.scale_m3 * std::log(0.5 * static_cast<double>(n) / allowed));
  return tail;
}

// How far above the false-alarm limit a change must stand to be left out of the next fit of the
// tail (measureChanges).
constexpr double kClearlyReal = 2.0;

MeasuredChanges measureChanges(const std::vector<ChangedVoxel>& voxels, const ClusterContext& ctx) {
  const double voxel = ctx.reference.config().voxel_size_m;
  auto clusterOf = [](const std::vector<ChangedVoxel>& from,
                      const std::vector<std::size_t>& group) {
    std::vector<VoxelIndex> cluster;
    cluster.reserve(group.size());
    for (std::size_t i : group)
      cluster.push_back(from[i].v);
    return cluster;
  };
  // First the fragments of the threshold join into clusters within the merge gap, and each is
  // measured (in parallel; each result in its group's place, so the order is the same).
  const std::vector<std::vector<std::size_t>> groups =
      clusterVoxels(voxels, ctx.config.merge_gap_m / voxel);
  std::vector<std::optional<DetectedChange>> measured(groups.size());
  tbb::parallel_for(std::size_t{0}, groups.size(), [&](std::size_t i) {
    measured[i] = measureCluster(clusterOf(voxels, groups[i]), voxels[groups[i].front()].kind, ctx);
  });
  // The false-alarm limit from the tail of all of them, nearly all noise. What stands far
  // above the limit (kClearlyReal times it), and the clusters within the join gap of it (its
  // fragments), are not noise: the tail is fitted again without them, until no more are found.
  // In a long shaft that changes little; in a short one with many changes they are a large part
  // of the clusters. What passes the limit narrowly stays in the tail, so that noise which
  // passed cannot lower the limit for the next.
  std::vector<Eigen::AlignedBox3d> extent(groups.size());
  for (std::size_t i = 0; i < groups.size(); ++i)
    for (std::size_t k : groups[i])
      extent[i].extend(Eigen::Vector3d(voxels[k].v.x, voxels[k].v.y, voxels[k].v.z));
  const double join_voxels = std::max(ctx.config.join_gap_m, ctx.config.merge_gap_m) / voxel;
  MeasuredChanges result;
  auto passes = [&](std::size_t i) {
    return measured[i] && measured[i]->area_m2 >= ctx.config.min_area_m2 &&
           measured[i]->excess_volume_m3 >= result.tail.limit_m3;
  };
  std::vector<bool> not_noise(groups.size(), false);
  for (int fit = 0; fit < 4; ++fit) {
    std::vector<double> excess;
    for (std::size_t i = 0; i < groups.size(); ++i)
      if (measured[i] && !not_noise[i]) excess.push_back(measured[i]->excess_volume_m3);
    const std::size_t clusters = excess.size();
    const ExcessTail tail =
        fitExcessTail(std::move(excess), ctx.compared_length_m, ctx.config.false_rate_per_100m);
    // A refit left with too few clusters for a tail keeps the fit before it.
    if (tail.limit_m3 == 0 && fit > 0) break;
    result.clusters = clusters;
    result.tail = tail;
    if (tail.limit_m3 == 0) break;
    std::vector<std::size_t> found;
    for (std::size_t i = 0; i < groups.size(); ++i)
      if (!not_noise[i] && passes(i) &&
          measured[i]->excess_volume_m3 >= kClearlyReal * result.tail.limit_m3)
        found.push_back(i);
    if (found.empty()) break;
    for (std::size_t f : found)
      for (std::size_t i = 0; i < groups.size(); ++i)
        if (!not_noise[i] && extent[i].exteriorDistance(extent[f]) <= join_voxels)
          not_noise[i] = true;
  }
  // Splinters and the clusters within the noise's tail drop out.
  std::vector<ChangedVoxel> kept;
  std::vector<std::size_t> kept_from;  // per kept voxel, its change in `out`
  std::vector<DetectedChange> out;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    if (!measured[i] || measured[i]->area_m2 < ctx.config.min_area_m2) continue;
    if (!passes(i)) {
      ++result.below_excess;
      continue;
    }
    for (std::size_t k : groups[i]) {
      kept.push_back(voxels[k]);
      kept_from.push_back(out.size());
    }
    out.push_back(*measured[i]);
  }
  // Then changes of one kind that each stand on their own but lie within the join gap are one
  // finding (a missing bunton that a remaining guide rail cuts in two). Joining only measured
  // changes keeps sub-threshold fragments from adding up to a change of their own.
  if (ctx.config.join_gap_m > ctx.config.merge_gap_m && out.size() > 1) {
    const std::vector<std::vector<std::size_t>> joined =
        clusterVoxels(kept, ctx.config.join_gap_m / voxel);
    if (joined.size() < out.size()) {
      std::vector<DetectedChange> findings;
      for (const std::vector<std::size_t>& group : joined) {
        // A group of one change's voxels is that change, already measured.
        const std::size_t first = kept_from[group.front()];
        if (kept_from[group.back()] == first) {
          findings.push_back(out[first]);
          continue;
        }
        // Each change joined places the box as it placed its own.
        std::unordered_map<std::size_t, std::vector<VoxelIndex>> parts;
        for (std::size_t k : group)
          parts[kept_from[k]].push_back(kept[k].v);
        std::unordered_set<VoxelIndex, VoxelHash> placing;
        for (const auto& entry : parts) {
          const std::vector<VoxelIndex>& part = entry.second;
          const std::unordered_set<VoxelIndex, VoxelHash> own =
              boxVoxels(part, voxel, ctx.config.min_area_m2);
          if (own.empty())
            placing.insert(part.begin(), part.end());
          else
            placing.insert(own.begin(), own.end());
        }
        const ChangeKind kind = kept[group.front()].kind;
        if (std::optional<DetectedChange> c =
                measureCluster(clusterOf(kept, group), kind, ctx, &placing))
          findings.push_back(*c);
      }
      out = std::move(findings);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const DetectedChange& a, const DetectedChange& b) { return a.depth_m < b.depth_m; });
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i].id = static_cast<int>(i + 1);
  result.changes = std::move(out);
  return result;
}

std::vector<UncoveredArea> measureUncovered(const std::vector<ChangedVoxel>& voxels,
                                            const ClusterContext& ctx) {
  const double voxel = ctx.reference.config().voxel_size_m;
  // Whole stretches of shaft may be seen by one campaign only: the voxels are pooled into cells
  // of kCell voxels first, which keeps the clustering cheap and is fine enough for a report.
  constexpr int kCell = 5;
  struct CellKey {
    VoxelIndex c;
    ChangeKind kind;
    bool operator==(const CellKey& o) const { return c == o.c && kind == o.kind; }
  };
  struct CellKeyHash {
    std::size_t operator()(const CellKey& k) const {
      return VoxelHash{}(k.c) ^ (k.kind == ChangeKind::Gain ? 0x9E3779B9u : 0u);
    }
  };
  std::unordered_map<CellKey, std::size_t, CellKeyHash> index;
  std::vector<ChangedVoxel> cells;
  std::vector<std::size_t> count;
  for (const ChangedVoxel& v : voxels) {
    const CellKey key{{floorDiv(v.v.x, kCell), floorDiv(v.v.y, kCell), floorDiv(v.v.z, kCell)},
                      v.kind};
    const auto [it, fresh] = index.try_emplace(key, cells.size());
    if (fresh) {
      cells.push_back({key.c, v.kind});
      count.push_back(0);
    }
    ++count[it->second];
  }
  const double cell_m = kCell * voxel;
  const double gap = std::max(ctx.config.merge_gap_m, 0.25);
  const std::vector<std::vector<std::size_t>> groups = clusterVoxels(cells, gap / cell_m);
  // A wall band of |tsd| < 0.5 is one truncation thick: its volume over that is its area.
  const double area_per_voxel = voxel * voxel * voxel / ctx.reference.config().truncation_m;
  std::vector<UncoveredArea> out;
  for (const std::vector<std::size_t>& group : groups) {
    UncoveredArea u;
    std::size_t n = 0;
    for (std::size_t i : group)
      n += count[i];
    u.area_m2 = static_cast<double>(n) * area_per_voxel;
    if (u.area_m2 < ctx.config.min_uncovered_area_m2) continue;
    u.seen_by = cells[group.front()].kind == ChangeKind::Gain ? "current" : "reference";
    std::vector<Eigen::Vector3d> points;
    points.reserve(group.size());
    for (std::size_t i : group) {
      const VoxelIndex& c = cells[i].v;
      points.push_back(ctx.reference.origin() +
                       cell_m * (Eigen::Vector3d(c.x, c.y, c.z) + Eigen::Vector3d::Constant(0.5)));
    }
    u.box = pcaBox(points);
    u.box.extent += Eigen::Vector3d::Constant(cell_m);
    u.depth_m = -u.box.center.z();
    u.bearing_deg = ctx.axis.bearingDeg(u.box.center);
    u.z_min = INFINITY;
    u.z_max = -INFINITY;
    for (const Eigen::Vector3d& p : points) {
      u.z_min = std::min(u.z_min, p.z() - 0.5 * cell_m);
      u.z_max = std::max(u.z_max, p.z() + 0.5 * cell_m);
    }
    out.push_back(u);
  }
  std::sort(out.begin(), out.end(),
            [](const UncoveredArea& a, const UncoveredArea& b) { return a.depth_m < b.depth_m; });
  return out;
}

}  // namespace sw
