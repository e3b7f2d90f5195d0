#pragma once
// A small static kd-tree over float points, for nearest-neighbour association and for the
// neighbourhoods of PCA normals in cloud-to-cloud registration (CloudRegistration.h).
//
// Built once, then queried read-only from any number of threads. Each node splits its points
// at the median of the widest axis of their bounding box; leaves hold a handful of points,
// stored contiguously so that a query touches little memory. Queries are exact, and ties in
// distance go to the smaller index, so every answer is reproducible.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace sw {

struct CloudNeighbour {
  std::uint32_t index = 0;  // into the points the tree was built from
  float distance_sq = std::numeric_limits<float>::infinity();  // squared, in the points' units
};

class CloudKdTree {
 public:
  // Throws std::invalid_argument for more points than a 32-bit index can address.
  explicit CloudKdTree(std::vector<Eigen::Vector3f> points);

  std::size_t size() const { return points_.size(); }
  const Eigen::Vector3f& point(std::size_t i) const { return points_[i]; }
  const std::vector<Eigen::Vector3f>& points() const { return points_; }

  // The nearest point closer than `max_distance`; false when there is none.
  bool nearest(const Eigen::Vector3f& query, float max_distance, CloudNeighbour* out) const;

  // The k nearest points (fewer if the tree is smaller), nearest first, into `out`.
  void nearestK(const Eigen::Vector3f& query, std::size_t k,
                std::vector<CloudNeighbour>* out) const;

 private:
  struct Node {
    float split = 0;
    std::uint32_t begin = 0, end = 0;  // range in order_ (leaves only)
    std::int32_t left = -1, right = -1;
    std::uint8_t axis = 0;
    bool leaf() const { return left < 0; }
  };
  std::int32_t build(std::uint32_t begin, std::uint32_t end);
  template <typename Visit>
  void search(const Eigen::Vector3f& query, float* bound_sq, Visit&& visit) const;

  std::vector<Eigen::Vector3f> points_;       // as given
  std::vector<std::uint32_t> order_;          // indices into points_, leaf by leaf
  std::vector<Eigen::Vector3f> leaf_points_;  // points_[order_[i]], for locality
  std::vector<Node> nodes_;
};

}  // namespace sw
