// The block update through a cube map (CubeMap.h): portable and AVX2.
#include "core/tsd/CubeMap.h"

#if defined(__x86_64__) || defined(__i386__)
#include "core/tsd/VoxelUpdateAvx2.h"
#define SHAFTWATCH_HAVE_X86 1
#endif

namespace sw::detail {
namespace {

// One voxel, as both variants do it outside a face's interior.
inline void updateAt(const CubeMap& map, const Eigen::Vector3f& p, const VoxelUpdate& u, Voxel& v) {
  const float sd = map.signedDistance(p);
  // NaN (no plane) fails the comparison.
  if (sd >= u.min_sd_m) updateVoxel(v, std::min(sd * u.inv_truncation, 1.0f), u.max_weight);
}

inline void updateRowPortable(const CubeMap& map, const Eigen::Vector3f& row,
                              const Eigen::Vector3f& step, const VoxelUpdate& u, Voxel* voxels) {
  for (int x = 0; x < kBlockSide; ++x)
    updateAt(map, pointAlong(row, step, x), u, voxels[x]);
}

// The points start + k step, k < count (at most 8): 0 without a plane, 2 more than margin in front
// of it, else 1.
inline void classifyPortable(const CubeMap& map, const Eigen::Vector3f& start,
                             const Eigen::Vector3f& step, int count, float margin,
                             std::uint8_t* states) {
  for (int k = 0; k < count; ++k) {
    const float sd = map.signedDistance(pointAlong(start, step, k));
    states[k] = std::isnan(sd) ? 0 : (sd > margin ? 2 : 1);
  }
}

}  // namespace

void classifyCubeRowPortable(const CubeMap& map, const Eigen::Vector3f& first,
                             const Eigen::Vector3f& step, int count, float margin,
                             std::uint8_t* states) {
  // In runs of eight from first + k step, as the AVX2 variant makes them.
  for (int k = 0; k < count; k += 8)
    classifyPortable(map, pointAlong(first, step, k), step, std::min(8, count - k), margin,
                     states + k);
}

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

// Plane a in the lower half, b in the upper.
__attribute__((target("avx2"))) inline __m256 twoPlanes(const CubePlane& a, const CubePlane& b) {
  return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(&a.nx)), _mm_loadu_ps(&b.nx), 1);
}

// The signed distances of eight points inside one face's cone to their pixels' planes: the
// projection of cubeCoord and CubePlane::signedDistance, lane by lane. NaN without a plane.
__attribute__((target("avx2"))) inline __m256 planeDistances(const CubeMap& map, int face,
                                                             const __m256 (&p)[3]) {
  const int im = face >> 1, ia = im == 0 ? 1 : 0, ib = im == 2 ? 1 : 2;
  // |p[im]|: the sign is the face's, the same in every lane.
  const __m256 m = (face & 1) != 0 ? _mm256_xor_ps(p[im], _mm256_set1_ps(-0.0f)) : p[im];
  const __m256 half = _mm256_set1_ps(0.5f * static_cast<float>(map.n));
  const __m256i last_pixel = _mm256_set1_epi32(map.n - 1);
  const __m256i col = facePixels(p[ia], m, half, last_pixel);
  const __m256i row = facePixels(p[ib], m, half, last_pixel);
  const __m256i index =
      _mm256_add_epi32(_mm256_mullo_epi32(_mm256_add_epi32(_mm256_set1_epi32(face * map.n), row),
                                          _mm256_set1_epi32(map.n)),
                       col);
  // Eight 16-byte loads and a 4 x 4 transpose in each half: cheaper than four gathers on the
  // CPUs measured (docs/performance.md).
  alignas(32) std::int32_t at[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(at), index);
  const CubePlane* pl = map.planes;
  const __m256 r0 = twoPlanes(pl[at[0]], pl[at[4]]), r1 = twoPlanes(pl[at[1]], pl[at[5]]);
  const __m256 r2 = twoPlanes(pl[at[2]], pl[at[6]]), r3 = twoPlanes(pl[at[3]], pl[at[7]]);
  const __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1);
  const __m256 t2 = _mm256_unpacklo_ps(r2, r3), t3 = _mm256_unpackhi_ps(r2, r3);
  const __m256 nx = _mm256_shuffle_ps(t0, t2, 0x44), ny = _mm256_shuffle_ps(t0, t2, 0xee);
  const __m256 nz = _mm256_shuffle_ps(t1, t3, 0x44), d = _mm256_shuffle_ps(t1, t3, 0xee);
  return _mm256_sub_ps(
      _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx, p[0]), _mm256_mul_ps(ny, p[1])),
                    _mm256_mul_ps(nz, p[2])),
      d);
}

}  // namespace

// The same arithmetic as updateAt, in the same order and without fused multiply-adds, eight
// lanes at a time, so the voxels come out the same to the bit.
__attribute__((target("avx2"))) void updateCubeBlockAvx2(const CubeMap& map, const BlockInSensor& b,
                                                         const VoxelUpdate& u, VoxelBlock& block) {
  static_assert(kBlockSide == 8, "one AVX2 register per block row");
  __m256 offset[3];
  laneOffsetsAvx2(b.step_x, offset);
  const __m256 min_sd = _mm256_set1_ps(u.min_sd_m);

  // Most blocks lie inside one face's cone: then every row does, and is not checked.
  constexpr int kLast = kBlockSide - 1;
  int block_face = interiorFace(b.p0);
  for (int k = 1; k < 8 && block_face >= 0; ++k)
    if (interiorFace(pointAlong(b.rowStart((k & 2) != 0 ? kLast : 0, (k & 4) != 0 ? kLast : 0),
                                b.step_x, (k & 1) != 0 ? kLast : 0)) != block_face)
      block_face = -1;

  Voxel* row = block.data();
  for (int z = 0; z < kBlockSide; ++z)
    for (int y = 0; y < kBlockSide; ++y, row += kBlockSide) {
      const Eigen::Vector3f start = b.rowStart(y, z);
      int face = block_face;
      if (face < 0) {
        face = interiorFace(start);
        if (face < 0 || interiorFace(pointAlong(start, b.step_x, kLast)) != face) {
          updateRowPortable(map, start, b.step_x, u, row);
          continue;
        }
      }
      __m256 p[3];
      pointsAlongAvx2(start, offset, p);
      const __m256 sd = planeDistances(map, face, p);
      const __m256 take = _mm256_cmp_ps(sd, min_sd, _CMP_GE_OQ);  // false for NaN
      if (_mm256_movemask_ps(take) != 0) updateVoxelsAvx2(row, sd, take, u);
    }
}

__attribute__((target("avx2"))) void classifyCubeRowAvx2(const CubeMap& map,
                                                         const Eigen::Vector3f& first,
                                                         const Eigen::Vector3f& step, int count,
                                                         float margin, std::uint8_t* states) {
  __m256 offset[3];
  laneOffsetsAvx2(step, offset);
  const __m256 margin_v = _mm256_set1_ps(margin);
  int k = 0;
  for (; k + 8 <= count; k += 8) {
    const Eigen::Vector3f start = pointAlong(first, step, k);
    const int face = interiorFace(start);
    if (face < 0 || interiorFace(pointAlong(start, step, 7)) != face) {
      classifyPortable(map, start, step, 8, margin, states + k);
      continue;
    }
    __m256 p[3];
    pointsAlongAvx2(start, offset, p);
    const __m256 sd = planeDistances(map, face, p);
    const int measured = _mm256_movemask_ps(_mm256_cmp_ps(sd, sd, _CMP_ORD_Q));
    const int through = _mm256_movemask_ps(_mm256_cmp_ps(sd, margin_v, _CMP_GT_OQ));
    for (int i = 0; i < 8; ++i)
      states[k + i] = static_cast<std::uint8_t>(((measured >> i) & 1) + ((through >> i) & 1));
  }
  classifyPortable(map, pointAlong(first, step, k), step, count - k, margin, states + k);
}

#else

bool cpuHasAvx2() {
  return false;
}
void updateCubeBlockAvx2(const CubeMap& map, const BlockInSensor& b, const VoxelUpdate& u,
                         VoxelBlock& block) {
  updateCubeBlockPortable(map, b, u, block);
}

void classifyCubeRowAvx2(const CubeMap& map, const Eigen::Vector3f& first,
                         const Eigen::Vector3f& step, int count, float margin,
                         std::uint8_t* states) {
  classifyCubeRowPortable(map, first, step, count, margin, states);
}

#endif

// The dispatchers; cpuHasAvx2() is false off x86.
void updateCubeBlock(const CubeMap& map, const BlockInSensor& b, const VoxelUpdate& u,
                     VoxelBlock& block) {
  if (cpuHasAvx2())
    updateCubeBlockAvx2(map, b, u, block);
  else
    updateCubeBlockPortable(map, b, u, block);
}

void classifyCubeRow(const CubeMap& map, const Eigen::Vector3f& first, const Eigen::Vector3f& step,
                     int count, float margin, std::uint8_t* states) {
  if (cpuHasAvx2())
    classifyCubeRowAvx2(map, first, step, count, margin, states);
  else
    classifyCubeRowPortable(map, first, step, count, margin, states);
}

}  // namespace sw::detail
