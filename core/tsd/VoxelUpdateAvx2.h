#pragma once
// The running average of ProjectiveIntegration.h's updateVoxel for the 8 voxels of a block row,
// with AVX2 (internal to core/tsd; include only from x86 code compiled for the target "avx2").
// The same arithmetic in the same order and without fused multiply-adds, so the voxels come out
// as updateVoxel makes them, to the bit.

#include <immintrin.h>

#include <cstddef>

#include "core/tsd/ProjectiveIntegration.h"

namespace sw::detail {

// Updates the voxels of `row` whose lane is set in `take` with min(sd / truncation, 1).
__attribute__((target("avx2"))) inline void updateVoxelsAvx2(Voxel* row, __m256 sd, __m256 take,
                                                             const VoxelUpdate& u) {
  static_assert(sizeof(Voxel) == 4 && offsetof(Voxel, tsd_q) == 0 && offsetof(Voxel, weight) == 2);
  const __m256 scale = _mm256_set1_ps(Voxel::kScale);
  const __m256 tsd =
      _mm256_min_ps(_mm256_mul_ps(sd, _mm256_set1_ps(u.inv_truncation)), _mm256_set1_ps(1.0f));
  auto* bits = reinterpret_cast<__m256i*>(row);
  const __m256i v = _mm256_loadu_si256(bits);
  const __m256i tsd_q = _mm256_srai_epi32(_mm256_slli_epi32(v, 16), 16);
  const __m256i weight = _mm256_srli_epi32(v, 16);
  const __m256i weight_plus = _mm256_add_epi32(weight, _mm256_set1_epi32(1));
  const __m256 avg = _mm256_div_ps(
      _mm256_add_ps(_mm256_mul_ps(_mm256_cvtepi32_ps(tsd_q), _mm256_cvtepi32_ps(weight)),
                    _mm256_mul_ps(tsd, scale)),
      _mm256_cvtepi32_ps(weight_plus));
  const __m256 clamped = _mm256_min_ps(_mm256_max_ps(avg, _mm256_set1_ps(-Voxel::kScale)), scale);
  const __m256 half = _mm256_blendv_ps(_mm256_set1_ps(-0.5f), _mm256_set1_ps(0.5f),
                                       _mm256_cmp_ps(clamped, _mm256_setzero_ps(), _CMP_GE_OQ));
  const __m256i new_tsd = _mm256_and_si256(_mm256_cvttps_epi32(_mm256_add_ps(clamped, half)),
                                           _mm256_set1_epi32(0xffff));
  const __m256i new_weight = _mm256_min_epi32(weight_plus, _mm256_set1_epi32(u.max_weight));
  const __m256i updated = _mm256_or_si256(_mm256_slli_epi32(new_weight, 16), new_tsd);
  _mm256_storeu_si256(bits, _mm256_blendv_epi8(v, updated, _mm256_castps_si256(take)));
}

// Eight points start + k step (pointAlong), k = 0 .. 7, given offset[i] = k step[i].
__attribute__((target("avx2"))) inline void pointsAlongAvx2(const Eigen::Vector3f& start,
                                                            const __m256 (&offset)[3],
                                                            __m256 (&p)[3]) {
  p[0] = _mm256_add_ps(_mm256_set1_ps(start.x()), offset[0]);
  p[1] = _mm256_add_ps(_mm256_set1_ps(start.y()), offset[1]);
  p[2] = _mm256_add_ps(_mm256_set1_ps(start.z()), offset[2]);
}

// k step for k = 0 .. 7.
__attribute__((target("avx2"))) inline void laneOffsetsAvx2(const Eigen::Vector3f& step,
                                                            __m256 (&offset)[3]) {
  const __m256 lane = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
  for (int i = 0; i < 3; ++i)
    offset[i] = _mm256_mul_ps(lane, _mm256_set1_ps(step[i]));
}

}  // namespace sw::detail
