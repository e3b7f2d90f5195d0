#include "core/change/PointCheck.h"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/align/CloudKdTree.h"
#include "core/campaign/CampaignCheck.h"
#include "core/util/Statistics.h"

namespace sw {
namespace {

// The points of a change: those inside its box grown by a voxel. A change's box is fitted to
// its changed surface points, so the points of its edge lie just outside it.
constexpr double kInsideMarginVoxels = 1;
// The wall around a change, from this far outside its box to that (metres): near enough to
// share its scans' local noise, misfit and corners, far enough that a change's taper (the part
// below the threshold, outside its box) hardly reaches it.
constexpr double kRingFromM = 0.10, kRingToM = 0.35;
// Points are gathered this far outside a box: the ring and the neighbours of its points.
constexpr double kGatherMarginM = kRingToM + 0.15;
// A point's distance from the other campaign's surface is measured to the plane of this many
// nearest points of it...
constexpr std::size_t kNeighbours = 12;
// ... when the nearest lies within this many voxels; farther, the other campaign did not measure
// a surface there, and the distance counts as this gap, in the change's direction.
constexpr double kSurfaceGapVoxels = 4;
// Fewer points than this inside a box (or in its ring) tell nothing.
constexpr std::size_t kMinPoints = 10;
// The stand-out is taken at the upper quartile: a change's box also holds the low edge of the
// change, and part of it may be unchanged.
constexpr double kQuantile = 0.75;

// One campaign's points near one change, relative to the box centre, with the direction from
// each point to the sensor that measured it.
struct Gathered {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> towards_sensor;
};

struct Hit {
  std::uint32_t change = 0;
  Eigen::Vector3f p_about_center;  // world axes, relative to the box centre
  Eigen::Vector3f towards_sensor;
};

// The box's own coordinates of a point relative to its centre.
Eigen::Vector3d inBoxFrame(const Box3& box, const Eigen::Vector3f& p_about_center) {
  return box.axes * p_about_center.cast<double>();
}

bool within(const Box3& box, const Eigen::Vector3d& q, double margin) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(q[i]) > 0.5 * box.extent[i] + margin) return false;
  return true;
}

// The world-axis bounds of a box grown by `margin`.
Bounds3d grownBounds(const Box3& box, double margin) {
  Bounds3d b;
  const Eigen::Vector3d half = 0.5 * box.extent + Eigen::Vector3d::Constant(margin);
  // The box's corners span |axes^T| * half about the centre.
  const Eigen::Vector3d reach = box.axes.transpose().cwiseAbs() * half;
  b.extend(box.center - reach);
  b.extend(box.center + reach);
  return b;
}

bool overlaps(const Bounds3d& a, const Bounds3d& b) {
  return !a.empty() && !b.empty() && (a.min.array() <= b.max.array()).all() &&
         (b.min.array() <= a.max.array()).all();
}

// Every point of `campaign` near each of `changes`, frame by frame in frame order (so the
// result does not depend on the threads).
std::vector<Gathered> gather(const Campaign& campaign, const std::vector<DetectedChange>& changes,
                             const std::vector<Bounds3d>& bounds, ProgressCounter& counter,
                             const Progress& progress) {
  const std::size_t n = campaign.frames.size();
  std::vector<std::vector<Hit>> per_frame(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    progress.checkCancel();
    const PointCloud cloud = readFramePoints(campaign, i);
    const Pose& T_world_sensor = campaign.frames[i].T_world_sensor;
    const Eigen::Vector3d sensor = T_world_sensor.translation();
    std::vector<Eigen::Vector3d> p_world(cloud.size());
    Bounds3d extent;
    for (std::size_t k = 0; k < cloud.size(); ++k) {
      p_world[k] = T_world_sensor * cloud.absolute(k);
      extent.extend(p_world[k]);
    }
    std::vector<std::uint32_t> near;
    for (std::size_t c = 0; c < changes.size(); ++c)
      if (overlaps(extent, bounds[c])) near.push_back(static_cast<std::uint32_t>(c));
    for (const Eigen::Vector3d& p : p_world)
      for (std::uint32_t c : near) {
        const Box3& box = changes[c].box;
        if (!within(box, box.axes * (p - box.center), kGatherMarginM)) continue;
        per_frame[i].push_back(
            {c, (p - box.center).cast<float>(), (sensor - p).normalized().cast<float>()});
      }
    counter.add();
  });
  std::vector<Gathered> out(changes.size());
  for (const std::vector<Hit>& hits : per_frame)
    for (const Hit& h : hits) {
      out[h.change].points.push_back(h.p_about_center);
      out[h.change].towards_sensor.push_back(h.towards_sensor);
    }
  return out;
}

// The distance of each of `points` from the surface of `other`, positive on the side of the
// sensors that measured `other` and then multiplied by `sign`; `gap` where `other` has no point
// that near.
std::vector<float> distances(const std::vector<Eigen::Vector3f>& points, const Gathered& other,
                             const CloudKdTree& tree, float gap, float sign) {
  std::vector<float> out;
  out.reserve(points.size());
  std::vector<CloudNeighbour> near;
  for (const Eigen::Vector3f& p : points) {
    tree.nearestK(p, kNeighbours, &near);
    const float nearest = std::sqrt(near.front().distance_sq);
    if (nearest > gap) {
      out.push_back(gap);
      continue;
    }
    Eigen::Vector3f mean = Eigen::Vector3f::Zero(), towards = Eigen::Vector3f::Zero();
    for (const CloudNeighbour& q : near) {
      mean += tree.point(q.index);
      towards += other.towards_sensor[q.index];
    }
    mean /= static_cast<float>(near.size());
    Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
    for (const CloudNeighbour& q : near) {
      const Eigen::Vector3f d = tree.point(q.index) - mean;
      cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig(cov);
    Eigen::Vector3f normal = eig.eigenvectors().col(0);
    if (normal.dot(towards) < 0) normal = -normal;
    const float to_plane = normal.dot(p - mean);
    // Across an edge or a corner the plane of the neighbours is no surface; the nearest point
    // bounds the distance there.
    float d = to_plane;
    if (std::abs(to_plane) > nearest) {
      const Eigen::Vector3f& q0 = tree.point(near.front().index);
      d = (p - q0).dot(other.towards_sensor[near.front().index]) >= 0 ? nearest : -nearest;
    }
    out.push_back(sign * d);
  }
  return out;
}

// How far the points of `mine` inside the box stand out of `other`'s surface, less how far those
// of the ring around it do; nullopt with too few points inside.
std::optional<double> standout(const Box3& box, const Gathered& mine, const Gathered& other,
                               double voxel_m, float sign, std::size_t* inside_count) {
  std::vector<Eigen::Vector3f> inside, ring;
  for (const Eigen::Vector3f& p : mine.points) {
    const Eigen::Vector3d q = inBoxFrame(box, p);
    if (within(box, q, kInsideMarginVoxels * voxel_m))
      inside.push_back(p);
    else if (!within(box, q, kRingFromM) && within(box, q, kRingToM))
      ring.push_back(p);
  }
  *inside_count = inside.size();
  if (inside.size() < kMinPoints) return std::nullopt;
  const auto gap = static_cast<float>(kSurfaceGapVoxels * voxel_m);
  if (other.points.empty()) return gap;
  const CloudKdTree tree(other.points);
  const float in = percentile(distances(inside, other, tree, gap, sign), kQuantile);
  const float around = ring.size() < kMinPoints
                           ? 0.0f
                           : percentile(distances(ring, other, tree, gap, sign), kQuantile);
  return static_cast<double>(in - std::max(0.0f, around));
}

void renumber(std::vector<DetectedChange>& changes) {
  int id = 0;
  for (DetectedChange& c : changes)
    c.id = ++id;
}

}  // namespace

std::vector<PointEvidence> measurePointEvidence(const Campaign& reference, const Campaign& current,
                                                const std::vector<DetectedChange>& changes,
                                                double voxel_m, Progress& progress) {
  std::vector<PointEvidence> out(changes.size());
  if (changes.empty()) return out;
  std::vector<Bounds3d> bounds;
  bounds.reserve(changes.size());
  for (const DetectedChange& c : changes)
    bounds.push_back(grownBounds(c.box, kGatherMarginM));
  ProgressCounter counter(progress, "checking the changes against the campaigns' points",
                          reference.frames.size() + current.frames.size());
  const std::vector<Gathered> ref = gather(reference, changes, bounds, counter, progress);
  const std::vector<Gathered> cur = gather(current, changes, bounds, counter, progress);
  tbb::parallel_for(std::size_t{0}, changes.size(), [&](std::size_t i) {
    const DetectedChange& c = changes[i];
    // A gain puts the current's points in front of the reference's surface, and the
    // reference's behind the current's.
    const float gain = c.kind == ChangeKind::Gain ? 1.0f : -1.0f;
    PointEvidence& e = out[i];
    const std::optional<double> forward =
        standout(c.box, cur[i], ref[i], voxel_m, gain, &e.current_points);
    const std::optional<double> back =
        standout(c.box, ref[i], cur[i], voxel_m, -gain, &e.reference_points);
    e.checked = forward || back;
    if (e.checked) e.standout_m = std::max(forward.value_or(-INFINITY), back.value_or(-INFINITY));
  });
  return out;
}

void checkChangesAgainstPoints(ChangeSet& set, const Campaign& reference, const Campaign& current,
                               double voxel_m, Progress& progress) {
  const std::vector<PointEvidence> evidence =
      measurePointEvidence(reference, current, set.changes, voxel_m, progress);
  std::vector<DetectedChange> kept;
  for (std::size_t i = 0; i < set.changes.size(); ++i) {
    DetectedChange& c = set.changes[i];
    const PointEvidence& e = evidence[i];
    if (e.checked) c.point_standout_m = e.standout_m;
    if (e.checked && e.standout_m < set.limit.threshold_m)
      set.dismissed.push_back(std::move(c));
    else
      kept.push_back(std::move(c));
  }
  set.changes = std::move(kept);
  renumber(set.changes);
  renumber(set.dismissed);
  set.limit.points_checked = true;
}

std::string describePointCheck(const ChangeSet& set) {
  if (!set.limit.points_checked)
    return "not checked against the campaigns' own points (two volumes were compared)";
  const std::size_t dismissed = set.dismissed.size();
  if (dismissed == 0)
    return "checked against the campaigns' own points: every change stands out of them by the "
           "detection limit or more";
  char line[256];
  std::snprintf(line, sizeof line,
                "checked against the campaigns' own points: %zu change%s of the volumes "
                "dismissed, which the points do not show (they agree there within the detection "
                "limit)",
                dismissed, dismissed == 1 ? "" : "s");
  return line;
}

}  // namespace sw
