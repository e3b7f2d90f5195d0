#pragma once
// The cube map of range images behind PointsModel (internal to core/tsd).
//
// Six pinhole faces of 90 degrees around the sensor origin. A direction's dominant axis picks the
// face; the other two coordinates divided by it give the position on the face in [-1, 1]. Each
// pixel holds the plane that its voxels are compared with: n . p = d in the sensor frame, n
// towards the sensor, so a voxel centre p has the signed distance sd = n . p - d (positive in
// front of the surface). The plane goes through the pixel's mean point, with the normal its
// neighbours give, or faces the sensor where they give none; an empty pixel holds its nearest
// measured neighbour's plane; d is NaN where there is neither.
//
// The voxel update of a whole block is the hot loop of fusing a scan (docs/performance.md). It
// has two implementations that give the same voxels to the bit: portable C++, and AVX2, which
// takes the 8 voxels of a block row at once (the planes read with 16-byte loads and transposed,
// which is cheaper than gathers here) when the row lies inside one face. The AVX2 one is used
// when the CPU has it (cpuHasAvx2); the build itself stays x86-64 baseline.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/tsd/ProjectiveIntegration.h"
#include "core/tsd/SensorModel.h"

namespace sw::detail {

struct CubeCoord {
  int face = -1, row = 0, col = 0;
};

// The pixel along one face axis of coordinate a on a face at distance m (both in the sensor frame).
inline int facePixel(float a, float m, float half, int n) {
  return std::clamp(static_cast<int>((a / m + 1.0f) * half), 0, n - 1);
}

// Cube face and pixel of a direction. No trigonometry, so a voxel projects in a few nanoseconds.
inline CubeCoord cubeCoord(const Eigen::Vector3f& p, int n) {
  const float ax = std::abs(p.x()), ay = std::abs(p.y()), az = std::abs(p.z());
  CubeCoord c;
  float a, b, m;
  if (ax >= ay && ax >= az) {
    c.face = p.x() > 0 ? 0 : 1, a = p.y(), b = p.z(), m = ax;
  } else if (ay >= az) {
    c.face = p.y() > 0 ? 2 : 3, a = p.x(), b = p.z(), m = ay;
  } else {
    c.face = p.z() > 0 ? 4 : 5, a = p.x(), b = p.y(), m = az;
  }
  if (!(m > 0)) return {};
  const float half = 0.5f * static_cast<float>(n);
  c.col = facePixel(a, m, half, n);
  c.row = facePixel(b, m, half, n);
  return c;
}

inline int pixelIndex(const CubeCoord& c, int n) {
  return (c.face * n + c.row) * n + c.col;
}

// The face whose cone holds p with a relative margin of 1e-5, or -1. The cone is convex, so a
// segment whose ends lie inside one face's cone lies inside it, and cubeCoord picks that face
// for every point of it.
inline int interiorFace(const Eigen::Vector3f& p) {
  const float ax = std::abs(p.x()), ay = std::abs(p.y()), az = std::abs(p.z());
  constexpr float kMargin = 1.0f + 1e-5f;
  if (ax > kMargin * std::max(ay, az)) return p.x() > 0 ? 0 : 1;
  if (ay > kMargin * std::max(ax, az)) return p.y() > 0 ? 2 : 3;
  if (az > kMargin * std::max(ax, ay)) return p.z() > 0 ? 4 : 5;
  return -1;
}

struct CubeMap {
  const CubePlane* planes = nullptr;  // 6 * n * n, face by face, row by row
  int n = 0;                          // pixels along a face edge

  // The signed distance of p (sensor frame) to its pixel's plane, NaN where nothing was
  // measured; the pixel goes to `pixel` when p projects at all.
  float signedDistance(const Eigen::Vector3f& p, int* pixel = nullptr) const {
    const CubeCoord c = cubeCoord(p, n);
    if (c.face < 0) return std::numeric_limits<float>::quiet_NaN();
    const int index = pixelIndex(c, n);
    if (pixel != nullptr) *pixel = index;
    return planes[index].signedDistance(p);
  }
};

// Updates every voxel of the block that projects into a measured pixel and lies at most a
// truncation behind its plane. The dispatching one picks the AVX2 variant when the CPU has it.
void updateCubeBlock(const CubeMap& map, const BlockInSensor& block_sensor,
                     const VoxelUpdate& update, VoxelBlock& block);
void updateCubeBlockPortable(const CubeMap& map, const BlockInSensor& block_sensor,
                             const VoxelUpdate& update, VoxelBlock& block);
// Call only when cpuHasAvx2().
void updateCubeBlockAvx2(const CubeMap& map, const BlockInSensor& block_sensor,
                         const VoxelUpdate& update, VoxelBlock& block);

// The free-space state of the points first + k step, k < count (sensor frame), for
// markFreeCells: 0 where no plane was measured, 2 where sd > margin, else 1.
void classifyCubeRow(const CubeMap& map, const Eigen::Vector3f& first, const Eigen::Vector3f& step,
                     int count, float margin, std::uint8_t* states);
void classifyCubeRowPortable(const CubeMap& map, const Eigen::Vector3f& first,
                             const Eigen::Vector3f& step, int count, float margin,
                             std::uint8_t* states);
void classifyCubeRowAvx2(const CubeMap& map, const Eigen::Vector3f& first,
                         const Eigen::Vector3f& step, int count, float margin,
                         std::uint8_t* states);

bool cpuHasAvx2();

}  // namespace sw::detail
