#include "core/sim/Scene.h"

#include <algorithm>

namespace sw::sim {

Scene::Scene(Wall wall, std::vector<Solid> solids) : wall_(std::move(wall)), solids_(std::move(solids)) {
  std::stable_sort(solids_.begin(), solids_.end(),
                   [](const Solid& a, const Solid& b) { return a.z_min < b.z_min; });
  z_min_.reserve(solids_.size());
  for (const Solid& s : solids_) {
    z_min_.push_back(s.z_min);
    max_z_span_ = std::max(max_z_span_, s.z_max - s.z_min);
  }
}

std::optional<RayHit> Scene::castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir_in,
                                     double max_range) const {
  const double len = dir_in.norm();
  if (!(len > 0) || !(max_range > 0)) return std::nullopt;
  const Eigen::Vector3d dir = dir_in / len;
  std::optional<RayHit> best;
  double limit = max_range;
  if (const auto t = wall_.castRay(origin, dir, max_range)) {
    best = RayHit{*t, Eigen::Vector3d::Zero(), Material::Rock, -1};
    limit = *t;
  }
  // Only solids whose z range overlaps the ray segment [0, limit] can be hit first.
  const double z0 = std::min(origin.z(), origin.z() + limit * dir.z());
  const double z1 = std::max(origin.z(), origin.z() + limit * dir.z());
  const auto first = std::lower_bound(z_min_.begin(), z_min_.end(), z0 - max_z_span_);
  const auto last = std::upper_bound(z_min_.begin(), z_min_.end(), z1);
  for (auto it = first; it != last; ++it) {
    const auto i = static_cast<std::size_t>(it - z_min_.begin());
    const Solid& s = solids_[i];
    if (s.z_max < z0) continue;
    Eigen::Vector3d n;
    if (const auto t = s.intersect(origin, dir, limit, &n)) {
      if (*t < limit) {
        limit = *t;
        best = RayHit{*t, n, s.material, static_cast<int>(i)};
      }
    }
  }
  if (best && best->solid < 0) best->normal = wall_.normalAt(origin + best->t * dir);
  return best;
}

bool Scene::isFree(const Eigen::Vector3d& p) const {
  if (wall_.implicit(p) >= 0) return false;
  const auto last = std::upper_bound(z_min_.begin(), z_min_.end(), p.z());
  for (auto it = std::lower_bound(z_min_.begin(), z_min_.end(), p.z() - max_z_span_);
       it != last; ++it) {
    const Solid& s = solids_[static_cast<std::size_t>(it - z_min_.begin())];
    if (s.z_max >= p.z() && s.contains(p)) return false;
  }
  return true;
}

}  // namespace sw::sim
