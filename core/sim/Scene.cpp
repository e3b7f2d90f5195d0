#include "core/sim/Scene.h"

#include <algorithm>
#include <cmath>

namespace sw::sim {
namespace {

constexpr double kCell = 0.5;  // metres of height per cell of the solid index

}  // namespace

Scene::Scene(Wall wall, std::vector<Solid> solids)
    : wall_(std::move(wall)), solids_(std::move(solids)) {
  if (solids_.empty()) return;
  double z_lo = solids_[0].z_min, z_hi = solids_[0].z_max;
  for (const Solid& s : solids_) {
    z_lo = std::min(z_lo, s.z_min);
    z_hi = std::max(z_hi, s.z_max);
  }
  z_base_ = std::floor(z_lo / kCell) * kCell;
  const auto cells = static_cast<std::size_t>(std::floor((z_hi - z_base_) / kCell)) + 1;
  auto cellOf = [&](double z) {
    return std::min(cells - 1, static_cast<std::size_t>(std::max(0.0, (z - z_base_) / kCell)));
  };
  std::vector<std::uint32_t> count(cells + 1, 0);
  for (const Solid& s : solids_)
    for (std::size_t c = cellOf(s.z_min); c <= cellOf(s.z_max); ++c)
      ++count[c + 1];
  for (std::size_t c = 0; c < cells; ++c)
    count[c + 1] += count[c];
  cell_start_ = count;
  cell_solids_.resize(count.back());
  for (std::uint32_t i = 0; i < solids_.size(); ++i)
    for (std::size_t c = cellOf(solids_[i].z_min); c <= cellOf(solids_[i].z_max); ++c)
      cell_solids_[count[c]++] = i;
}

void Scene::candidates(double z0, double z1, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (cell_start_.empty()) return;
  const double cells = static_cast<double>(cell_start_.size() - 1);
  const double c0 = std::floor((z0 - z_base_) / kCell), c1 = std::floor((z1 - z_base_) / kCell);
  if (c1 < 0 || c0 >= cells) return;
  const auto first = static_cast<std::size_t>(std::max(0.0, c0));
  const auto last = static_cast<std::size_t>(std::min(cells - 1, c1));
  for (std::size_t c = first; c <= last; ++c)
    out.insert(out.end(), cell_solids_.begin() + cell_start_[c],
               cell_solids_.begin() + cell_start_[c + 1]);
  if (last > first) {
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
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
  // Only solids whose height range overlaps the ray segment [0, limit] can be hit first.
  thread_local std::vector<std::uint32_t> ids;
  candidates(std::min(origin.z(), origin.z() + limit * dir.z()),
             std::max(origin.z(), origin.z() + limit * dir.z()), ids);
  for (const std::uint32_t i : ids) {
    Eigen::Vector3d n;
    if (const auto t = solids_[i].intersect(origin, dir, limit, &n)) {
      if (*t < limit) {
        limit = *t;
        best = RayHit{*t, n, solids_[i].material, static_cast<int>(i)};
      }
    }
  }
  if (best && best->solid < 0) best->normal = wall_.normalAt(origin + best->t * dir);
  return best;
}

bool Scene::isFree(const Eigen::Vector3d& p) const {
  if (wall_.implicit(p) >= 0) return false;
  thread_local std::vector<std::uint32_t> ids;
  candidates(p.z(), p.z(), ids);
  for (const std::uint32_t i : ids)
    if (solids_[i].contains(p)) return false;
  return true;
}

}  // namespace sw::sim
