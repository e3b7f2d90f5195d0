#include "core/align/CloudKdTree.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>

namespace sw {
namespace {

constexpr std::uint32_t kLeafSize = 8;

// (distance, index) ordering: ties in distance go to the smaller index.
bool closer(float d_a, std::uint32_t i_a, float d_b, std::uint32_t i_b) {
  return d_a < d_b || (d_a == d_b && i_a < i_b);
}

}  // namespace

CloudKdTree::CloudKdTree(std::vector<Eigen::Vector3f> points) : points_(std::move(points)) {
  if (points_.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("kd-tree: too many points for 32-bit indices");
  for (const Eigen::Vector3f& p : points_)
    if (!p.allFinite()) throw std::invalid_argument("kd-tree: points must be finite");
  order_.resize(points_.size());
  std::iota(order_.begin(), order_.end(), std::uint32_t{0});
  if (points_.empty()) return;
  nodes_.reserve(2 * points_.size() / kLeafSize + 2);
  build(0, static_cast<std::uint32_t>(points_.size()));
  leaf_points_.resize(points_.size());
  for (std::size_t i = 0; i < order_.size(); ++i)
    leaf_points_[i] = points_[order_[i]];
}

std::int32_t CloudKdTree::build(std::uint32_t begin, std::uint32_t end) {
  const auto index = static_cast<std::int32_t>(nodes_.size());
  nodes_.emplace_back();
  nodes_.back().begin = begin;
  nodes_.back().end = end;
  if (end - begin <= kLeafSize) return index;
  Eigen::Vector3f lo = points_[order_[begin]], hi = lo;
  for (std::uint32_t i = begin + 1; i < end; ++i) {
    lo = lo.cwiseMin(points_[order_[i]]);
    hi = hi.cwiseMax(points_[order_[i]]);
  }
  Eigen::Index axis = 0;
  (hi - lo).maxCoeff(&axis);
  // Median split: the left half is <= split and the right half >= split along `axis`, which is
  // all the query's pruning relies on. The depth is at most log2(size), whatever the data.
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) {
                     const float pa = points_[a][axis], pb = points_[b][axis];
                     return pa < pb || (pa == pb && a < b);
                   });
  const float split = points_[order_[mid]][axis];
  const std::int32_t left = build(begin, mid);
  const std::int32_t right = build(mid, end);
  Node& node = nodes_[static_cast<std::size_t>(index)];
  node.split = split;
  node.axis = static_cast<std::uint8_t>(axis);
  node.left = left;
  node.right = right;
  return index;
}

// Depth-first, nearer child first. `visit(index, distance_sq)` sees every point of every leaf
// not pruned; it may shrink *bound_sq. A subtree is skipped only when its lower bound exceeds
// the bound, so points tied with the bound are still seen.
template <typename Visit>
void CloudKdTree::search(const Eigen::Vector3f& query, float* bound_sq, Visit&& visit) const {
  if (nodes_.empty()) return;
  struct Pending {
    std::int32_t node;
    float min_sq;
  };
  std::array<Pending, 80> stack;  // depth <= 32 (median splits of < 2^32 points), +1 per level
  std::size_t top = 0;
  stack[top++] = {0, 0.0f};
  while (top > 0) {
    const Pending pending = stack[--top];
    if (pending.min_sq > *bound_sq) continue;
    const Node& node = nodes_[static_cast<std::size_t>(pending.node)];
    if (node.leaf()) {
      for (std::uint32_t i = node.begin; i < node.end; ++i)
        visit(order_[i], (leaf_points_[i] - query).squaredNorm());
      continue;
    }
    const float diff = query[node.axis] - node.split;
    const bool go_left = diff < 0;
    stack[top++] = {go_left ? node.right : node.left, std::max(pending.min_sq, diff * diff)};
    stack[top++] = {go_left ? node.left : node.right, pending.min_sq};
  }
}

bool CloudKdTree::nearest(const Eigen::Vector3f& query, float max_distance,
                          CloudNeighbour* out) const {
  float bound_sq = max_distance * max_distance;
  bool found = false;
  CloudNeighbour best;
  search(query, &bound_sq, [&](std::uint32_t index, float d_sq) {
    if (found ? closer(d_sq, index, best.distance_sq, best.index) : d_sq < bound_sq) {
      best = {index, d_sq};
      bound_sq = d_sq;
      found = true;
    }
  });
  if (found) *out = best;
  return found;
}

void CloudKdTree::nearestK(const Eigen::Vector3f& query, std::size_t k,
                           std::vector<CloudNeighbour>* out) const {
  out->clear();
  if (k == 0) return;
  float bound_sq = std::numeric_limits<float>::infinity();
  search(query, &bound_sq, [&](std::uint32_t index, float d_sq) {
    if (out->size() == k && !closer(d_sq, index, out->back().distance_sq, out->back().index))
      return;
    // Insertion into the short sorted list (k is a neighbourhood size, a few tens at most).
    auto at = std::find_if(out->begin(), out->end(), [&](const CloudNeighbour& n) {
      return closer(d_sq, index, n.distance_sq, n.index);
    });
    out->insert(at, {index, d_sq});
    if (out->size() > k) out->pop_back();
    if (out->size() == k) bound_sq = out->back().distance_sq;
  });
}

}  // namespace sw
