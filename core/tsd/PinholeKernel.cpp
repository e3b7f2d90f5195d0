// The block update through a pinhole depth image (PinholeKernel.h): portable and AVX2.
#include "core/tsd/PinholeKernel.h"

#include "core/tsd/CubeMap.h"  // cpuHasAvx2

#if defined(__x86_64__) || defined(__i386__)
#include "core/tsd/VoxelUpdateAvx2.h"
#define SHAFTWATCH_HAVE_X86 1
#endif

namespace sw::detail {

void updatePinholeBlockPortable(const PinholeImage& image, const BlockInSensor& b,
                                const VoxelUpdate& u, VoxelBlock& block) {
  Voxel* row = block.data();
  for (int z = 0; z < kBlockSide; ++z)
    for (int y = 0; y < kBlockSide; ++y, row += kBlockSide) {
      const Eigen::Vector3f start = b.rowStart(y, z);
      for (int x = 0; x < kBlockSide; ++x) {
        float sd;
        int pixel;
        if (image.measure(pointAlong(start, b.step_x, x), &sd, &pixel) && sd >= u.min_sd_m)
          updateVoxel(row[x], std::min(sd * u.inv_truncation, 1.0f), u.max_weight);
      }
    }
}

#if SHAFTWATCH_HAVE_X86

// PinholeImage::measure, eight lanes at a time, in the same order of operations.
__attribute__((target("avx2"))) void updatePinholeBlockAvx2(const PinholeImage& image,
                                                            const BlockInSensor& b,
                                                            const VoxelUpdate& u,
                                                            VoxelBlock& block) {
  __m256 offset[3];
  laneOffsetsAvx2(b.step_x, offset);
  const __m256 fx = _mm256_set1_ps(image.fx), fy = _mm256_set1_ps(image.fy);
  const __m256 cx = _mm256_set1_ps(image.cx), cy = _mm256_set1_ps(image.cy);
  const __m256 half = _mm256_set1_ps(0.5f), minus_half = _mm256_set1_ps(-0.5f);
  const __m256 u_end = _mm256_set1_ps(static_cast<float>(image.width) - 0.5f);
  const __m256 v_end = _mm256_set1_ps(static_cast<float>(image.height) - 0.5f);
  const __m256 min_z = _mm256_set1_ps(1e-4f), one = _mm256_set1_ps(1.0f);
  const __m256 min_sd = _mm256_set1_ps(u.min_sd_m), zero = _mm256_setzero_ps();
  const __m256i width = _mm256_set1_epi32(image.width);

  Voxel* row = block.data();
  for (int z = 0; z < kBlockSide; ++z)
    for (int y = 0; y < kBlockSide; ++y, row += kBlockSide) {
      __m256 p[3];
      pointsAlongAvx2(b.rowStart(y, z), offset, p);
      __m256 in = _mm256_cmp_ps(p[2], min_z, _CMP_GT_OQ);
      if (_mm256_movemask_ps(in) == 0) continue;
      const __m256 inv_z = _mm256_div_ps(one, p[2]);
      const __m256 pu = _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(fx, p[0]), inv_z), cx);
      const __m256 pv = _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(fy, p[1]), inv_z), cy);
      in = _mm256_and_ps(in, _mm256_and_ps(_mm256_cmp_ps(pu, minus_half, _CMP_GT_OQ),
                                           _mm256_cmp_ps(pv, minus_half, _CMP_GT_OQ)));
      in = _mm256_and_ps(in, _mm256_and_ps(_mm256_cmp_ps(pu, u_end, _CMP_LT_OQ),
                                           _mm256_cmp_ps(pv, v_end, _CMP_LT_OQ)));
      if (_mm256_movemask_ps(in) == 0) continue;
      // Lanes outside the image get index 0 and are not read.
      const __m256i col = _mm256_cvttps_epi32(_mm256_and_ps(_mm256_add_ps(pu, half), in));
      const __m256i r = _mm256_cvttps_epi32(_mm256_and_ps(_mm256_add_ps(pv, half), in));
      const __m256i index = _mm256_add_epi32(_mm256_mullo_epi32(r, width), col);
      const __m256 d = _mm256_mask_i32gather_ps(zero, image.depth, index, in, 4);
      const __m256 measured = _mm256_cmp_ps(d, zero, _CMP_GT_OQ);  // false for 0 and NaN
      const __m256 norm = _mm256_sqrt_ps(
          _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(p[0], p[0]), _mm256_mul_ps(p[1], p[1])),
                        _mm256_mul_ps(p[2], p[2])));
      const __m256 sd = _mm256_mul_ps(_mm256_mul_ps(_mm256_sub_ps(d, p[2]), norm), inv_z);
      const __m256 take = _mm256_and_ps(measured, _mm256_cmp_ps(sd, min_sd, _CMP_GE_OQ));
      if (_mm256_movemask_ps(take) != 0) updateVoxelsAvx2(row, sd, take, u);
    }
}

#else

void updatePinholeBlockAvx2(const PinholeImage& image, const BlockInSensor& b, const VoxelUpdate& u,
                            VoxelBlock& block) {
  updatePinholeBlockPortable(image, b, u, block);
}

#endif

// cpuHasAvx2() is false off x86.
void updatePinholeBlock(const PinholeImage& image, const BlockInSensor& b, const VoxelUpdate& u,
                        VoxelBlock& block) {
  if (cpuHasAvx2())
    updatePinholeBlockAvx2(image, b, u, block);
  else
    updatePinholeBlockPortable(image, b, u, block);
}

}  // namespace sw::detail
