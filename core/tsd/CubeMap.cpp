// The block update through a cube map (CubeMap.h): portable and AVX2.
#include "core/tsd/CubeMap.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define SHAFTWATCH_HAVE_X86 1
#endif

namespace sw::detail {
namespace {

// One voxel, as both variants do it outside a face's interior.
inline void updateAt(const CubeMap& map, const Eigen::Vector3f& p, const VoxelUpdate& u, Voxel& v) {
  const CubeCoord c = cubeCoord(p, map.n);
  if (c.face < 0) return;
  const float sd = map.planes[pixelIndex(c, map.n)].signedDistance(p);
  // NaN (no plane) fails the comparison.
  if (sd >= u.min_sd_m) updateVoxel(v, std::min(sd * u.inv_truncation, 1.0f), u.max_weight);
}

inline void updateRowPortable(const CubeMap& map, const Eigen::Vector3f& row,
                              const Eigen::Vector3f& step, const VoxelUpdate& u, Voxel* voxels) {
  for (int x = 0; x < kBlockSide; ++x)
    updateAt(map, BlockInSensor::along(row, step, x), u, voxels[x]);
}

}  // namespace

void updateCubeBlockPortable(const CubeMap& map, const BlockInSensor& b, const VoxelUpdate& u,
                             VoxelBlock& block) {
  Voxel* row = block.data();
  for (int z = 0; z < kBlockSide; ++z)
    for (int y = 0; y < kBlockSide; ++y, row += kBlockSide)
      updateRowPortable(map, b.rowStart(y, z), b.step_x, u, row);
}

#if SHAFTWATCH_HAVE_X86

bool cpuHasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2") != 0;
  return has;
}

namespace {

// The pixel coordinates of eight points along one face axis: facePixel, lane by lane.
__attribute__((target("avx2"))) inline __m256i facePixels(__m256 a, __m256 m, __m256 half,
                                                          __m256i last_pixel) {
  const __m256 t = _mm256_mul_ps(_mm256_add_ps(_mm256_div_ps(a, m), _mm256_set1_ps(1.0f)), half);
  return _mm256_min_epi32(_mm256_max_epi32(_mm256_cvttps_epi32(t), _mm256_setzero_si256()),
                          last_pixel);
}

}  // namespace

// The same arithmetic as updateAt and updateVoxel, in the same order and without fused
// multiply-adds, eight lanes at a time, so the voxels come out the same to the bit.
__attribute__((target("avx2"))) void updateCubeBlockAvx2(const CubeMap& map, const BlockInSensor& b,
                                                         const VoxelUpdate& u, VoxelBlock& block) {
  static_assert(kBlockSide == 8, "one AVX2 register per block row");
  static_assert(sizeof(Voxel) == 4 && offsetof(Voxel, tsd_q) == 0 && offsetof(Voxel, weight) == 2);
  const __m256 lane = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 offset[3] = {_mm256_mul_ps(lane, _mm256_set1_ps(b.step_x.x())),
                            _mm256_mul_ps(lane, _mm256_set1_ps(b.step_x.y())),
                            _mm256_mul_ps(lane, _mm256_set1_ps(b.step_x.z()))};
  const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
  const __m256 half = _mm256_set1_ps(0.5f * static_cast<float>(map.n));
  const __m256i last_pixel = _mm256_set1_epi32(map.n - 1), n = _mm256_set1_epi32(map.n);
  const __m256 min_sd = _mm256_set1_ps(u.min_sd_m), inv_trunc = _mm256_set1_ps(u.inv_truncation);
  const __m256 scale = _mm256_set1_ps(Voxel::kScale), neg_scale = _mm256_set1_ps(-Voxel::kScale);
  const __m256 round_up = _mm256_set1_ps(0.5f), round_down = _mm256_set1_ps(-0.5f);
  const __m256i low16 = _mm256_set1_epi32(0xffff), one_i = _mm256_set1_epi32(1);
  const __m256i max_weight = _mm256_set1_epi32(u.max_weight);
  const __m256 sign_bit = _mm256_set1_ps(-0.0f);
  const float* plane_base = &map.planes[0].nx;

  Voxel* row = block.data();
  for (int z = 0; z < kBlockSide; ++z)
    for (int y = 0; y < kBlockSide; ++y, row += kBlockSide) {
      const Eigen::Vector3f start = b.rowStart(y, z);
      const int face = interiorFace(start);
      if (face < 0 || interiorFace(BlockInSensor::along(start, b.step_x, kBlockSide - 1)) != face) {
        updateRowPortable(map, start, b.step_x, u, row);
        continue;
      }
      const __m256 p[3] = {_mm256_add_ps(_mm256_set1_ps(start.x()), offset[0]),
                           _mm256_add_ps(_mm256_set1_ps(start.y()), offset[1]),
                           _mm256_add_ps(_mm256_set1_ps(start.z()), offset[2])};
      const int im = face >> 1, ia = im == 0 ? 1 : 0, ib = im == 2 ? 1 : 2;
      // |p[im]|: the sign is the face's, the same in every lane.
      const __m256 m = (face & 1) != 0 ? _mm256_xor_ps(p[im], sign_bit) : p[im];
      const __m256i col = facePixels(p[ia], m, half, last_pixel);
      const __m256i row_px = facePixels(p[ib], m, half, last_pixel);
      const __m256i index = _mm256_add_epi32(
          _mm256_mullo_epi32(_mm256_add_epi32(_mm256_set1_epi32(face * map.n), row_px), n), col);
      const __m256i at = _mm256_slli_epi32(index, 2);  // 4 floats a plane
      const __m256 nx = _mm256_i32gather_ps(plane_base, at, 4);
      const __m256 ny = _mm256_i32gather_ps(plane_base + 1, at, 4);
      const __m256 nz = _mm256_i32gather_ps(plane_base + 2, at, 4);
      const __m256 d = _mm256_i32gather_ps(plane_base + 3, at, 4);
      const __m256 sd = _mm256_sub_ps(
          _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx, p[0]), _mm256_mul_ps(ny, p[1])),
                        _mm256_mul_ps(nz, p[2])),
          d);
      const __m256 take = _mm256_cmp_ps(sd, min_sd, _CMP_GE_OQ);  // false for NaN
      if (_mm256_movemask_ps(take) == 0) continue;
      const __m256 tsd = _mm256_min_ps(_mm256_mul_ps(sd, inv_trunc), one);

      auto* bits = reinterpret_cast<__m256i*>(row);
      const __m256i v = _mm256_loadu_si256(bits);
      const __m256i tsd_q = _mm256_srai_epi32(_mm256_slli_epi32(v, 16), 16);
      const __m256i weight = _mm256_srli_epi32(v, 16);
      const __m256i weight_plus = _mm256_add_epi32(weight, one_i);
      const __m256 avg = _mm256_div_ps(
          _mm256_add_ps(_mm256_mul_ps(_mm256_cvtepi32_ps(tsd_q), _mm256_cvtepi32_ps(weight)),
                        _mm256_mul_ps(tsd, scale)),
          _mm256_cvtepi32_ps(weight_plus));
      const __m256 clamped = _mm256_min_ps(_mm256_max_ps(avg, neg_scale), scale);
      const __m256 rounded = _mm256_add_ps(
          clamped,
          _mm256_blendv_ps(round_down, round_up, _mm256_cmp_ps(clamped, zero, _CMP_GE_OQ)));
      const __m256i new_tsd = _mm256_and_si256(_mm256_cvttps_epi32(rounded), low16);
      const __m256i new_weight = _mm256_min_epi32(weight_plus, max_weight);
      const __m256i updated = _mm256_or_si256(_mm256_slli_epi32(new_weight, 16), new_tsd);
      _mm256_storeu_si256(bits, _mm256_blendv_epi8(v, updated, _mm256_castps_si256(take)));
    }
}

void updateCubeBlock(const CubeMap& map, const BlockInSensor& b, const VoxelUpdate& u,
                     VoxelBlock& block) {
  if (cpuHasAvx2())
    updateCubeBlockAvx2(map, b, u, block);
  else
    updateCubeBlockPortable(map, b, u, block);
}

#else

bool cpuHasAvx2() {
  return false;
}
void updateCubeBlockAvx2(const CubeMap& map, const BlockInSensor& b, const VoxelUpdate& u,
                         VoxelBlock& block) {
  updateCubeBlockPortable(map, b, u, block);
}
void updateCubeBlock(const CubeMap& map, const BlockInSensor& b, const VoxelUpdate& u,
                     VoxelBlock& block) {
  updateCubeBlockPortable(map, b, u, block);
}

#endif

}  // namespace sw::detail
