#include "core/tsd/VertexDisplacement.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <optional>

namespace sw {
namespace {

// Beyond this |tsd| the value is clamped by the truncation and no longer a distance.
constexpr float kSaturated = 0.9f;

// The first zero crossing of the reference tsd along q + s * dir, s in (0, max_s], walking in
// half-voxel steps from the value `start` at s = 0 (which may be unknown). `from_positive`: the
// crossing sought goes from free space (tsd > 0) to rock; otherwise from rock to free space.
// Returns the distance s of the crossing, linearly interpolated between the two samples.
std::optional<float> crossingAlong(const TsdVolume& v, const Eigen::Vector3f& q,
                                   const Eigen::Vector3f& dir, float max_s, bool from_positive,
                                   std::optional<float> start) {
  const float h = 0.5f * v.voxelSize();
  std::optional<float> prev = start;
  for (float s = h; s <= max_s + 1e-6f; s += h) {
    const std::optional<float> cur = v.interpolate(q + s * dir);
    if (prev && cur) {
      const float a = from_positive ? *prev : -*prev;
      const float b = from_positive ? *cur : -*cur;
      if (a > 0 && b <= 0) return s - h + h * a / (a - b);
    }
    prev = cur;
  }
  return std::nullopt;
}

float displacementAt(const TsdVolume& ref, const Eigen::Vector3f& q, const Eigen::Vector3f& n,
                     float max_follow) {
  const std::optional<float> t0 = ref.interpolate(q);
  if (t0 && std::abs(*t0) < kSaturated) return *t0 * ref.truncation();
  // In the reference's free space its wall lies behind the current one (along -n): the current
  // wall came inward, a gain. In its rock the wall lies ahead (+n): a loss.
  std::optional<float> gain, loss;
  if (!t0 || *t0 > 0) gain = crossingAlong(ref, q, -n, max_follow, true, t0);
  if (!t0 || *t0 < 0) loss = crossingAlong(ref, q, n, max_follow, false, t0);
  if (gain && (!loss || *gain <= *loss)) return *gain;
  if (loss) return -*loss;
  if (t0) return *t0 > 0 ? max_follow : -max_follow;
  return std::numeric_limits<float>::quiet_NaN();
}

}  // namespace

std::vector<float> vertexDisplacement(const TsdVolume& reference, const TriangleMesh& current,
                                      const VertexDisplacementConfig& config, Progress& progress) {
  const std::size_t n = current.vertices.size();
  std::vector<float> out(n, std::numeric_limits<float>::quiet_NaN());
  if (n == 0) return out;
  const auto max_follow = static_cast<float>(config.max_follow_m);
  // The mesh and the volume both keep float coordinates relative to their own origins; the
  // difference of the origins is applied in double once.
  const Eigen::Vector3f shift = reference.toVolume(current.origin);
  const bool have_normals = current.normals.size() == n;
  constexpr std::size_t kChunk = 16384;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  ProgressCounter counter(progress, "comparing the surfaces", chunks);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1), [&](const auto& range) {
    for (std::size_t c = range.begin(); c != range.end(); ++c) {
      progress.checkCancel();
      const std::size_t end = std::min(n, (c + 1) * kChunk);
      for (std::size_t i = c * kChunk; i < end; ++i) {
        const Eigen::Vector3f q = current.vertices[i] + shift;
        const Eigen::Vector3f nrm = have_normals ? current.normals[i] : Eigen::Vector3f::Zero();
        if (have_normals) {
          out[i] = displacementAt(reference, q, nrm, max_follow);
        } else {
          const std::optional<float> t = reference.interpolate(q);
          if (t) out[i] = *t * reference.truncation();
        }
      }
      counter.add();
    }
  });
  return out;
}

}  // namespace sw
