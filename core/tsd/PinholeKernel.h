#pragma once
// The voxel update of a block through a pinhole depth image (internal to core/tsd; PinholeModel).
//
// A voxel centre p (camera frame, z forward) projects to u = fx x / z + cx, v = fy y / z + cy,
// rounded to the nearest pixel (integer coordinates are pixel centres). Where that pixel holds a
// depth d > 0, the voxel's signed distance is taken along the ray: sd = (d - z) |p| / z. Like the
// cube map's (CubeMap.h), the update has a portable and an AVX2 implementation that give the same
// voxels to the bit; the AVX2 one is used when the CPU has it.

#include <cmath>

#include "core/tsd/ProjectiveIntegration.h"

namespace sw::detail {

struct PinholeImage {
  const float* depth = nullptr;  // width * height, row by row; 0 or NaN: no measurement
  int width = 0, height = 0;
  float fx = 0, fy = 0, cx = 0, cy = 0;

  // The signed distance of p and the pixel it projects to; false where nothing was measured.
  bool measure(const Eigen::Vector3f& p, float* sd, int* pixel) const {
    const float z = p.z();
    if (!(z > 1e-4f)) return false;
    const float inv_z = 1.0f / z;
    const float u = fx * p.x() * inv_z + cx;
    const float v = fy * p.y() * inv_z + cy;
    if (!(u > -0.5f && v > -0.5f && u < static_cast<float>(width) - 0.5f &&
          v < static_cast<float>(height) - 0.5f))
      return false;
    const int index = static_cast<int>(v + 0.5f) * width + static_cast<int>(u + 0.5f);
    const float d = depth[index];
    if (!(d > 0)) return false;
    const float norm = std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z());
    *sd = (d - z) * norm * inv_z;
    *pixel = index;
    return true;
  }
};

void updatePinholeBlock(const PinholeImage& image, const BlockInSensor& block_camera,
                        const VoxelUpdate& update, VoxelBlock& block);
void updatePinholeBlockPortable(const PinholeImage& image, const BlockInSensor& block_camera,
                                const VoxelUpdate& update, VoxelBlock& block);
// Call only when cpuHasAvx2() (CubeMap.h).
void updatePinholeBlockAvx2(const PinholeImage& image, const BlockInSensor& block_camera,
                            const VoxelUpdate& update, VoxelBlock& block);

}  // namespace sw::detail
