#pragma once
// Tiff3D: one multi-page TIFF per frame of the 8-camera panoramic rig (docs/tiff3d.md).
// Per camera k: an RGB 8-bit page, then a float32 depth page (z-depth in metres along the optical
// axis; 0 or NaN = no measurement) whose ImageDescription holds the camera's JSON:
// {"camera": k, "width", "height", "fx", "fy", "cx", "cy", "T_rig_camera": [16 row-major]}.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/geometry/PointCloud.h"
#include "core/geometry/Pose.h"

namespace sw {

struct PinholeIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
};

struct Tiff3DCamera {
  int index = 0;
  PinholeIntrinsics intrinsics;
  Pose T_rig_camera = Pose::Identity();
  std::vector<float> depth_m;     // width*height, row-major; 0 or NaN = no measurement
  std::vector<std::uint8_t> rgb;  // width*height*3, or empty when written without colour

  float depthAt(int u, int v) const {
    return depth_m[static_cast<std::size_t>(v) * static_cast<std::size_t>(intrinsics.width) +
                   static_cast<std::size_t>(u)];
  }
};

struct Tiff3DFrame {
  std::vector<Tiff3DCamera> cameras;
};

Tiff3DFrame readTiff3D(const std::filesystem::path& path);
// The same from memory (used by the fuzzer); `name` appears in messages.
Tiff3DFrame parseTiff3D(std::span<const std::byte> bytes, const std::string& name);

// Atomic; cameras with empty rgb get a grey colour page so every camera has both pages.
void writeTiff3D(const std::filesystem::path& path, const Tiff3DFrame& frame);
// The bytes writeTiff3D stores. Both throw std::invalid_argument for a frame that parseTiff3D
// would refuse (no camera, sizes that disagree, fx <= 0, negative or infinite depth, ...).
std::vector<std::byte> encodeTiff3D(const Tiff3DFrame& frame);

// Camera frame (OpenCV): x right, y down, z forward along the optical axis; metres. Pixel (u, v)
// is column u, row v, and integer coordinates are pixel centres, so a depth z at (u, v) is the
// point ((u - cx) z / fx, (v - cy) z / fy, z). Pixels with depth 0 or NaN are skipped; `stride`
// (>= 1) takes every stride-th column and row. Colour comes along when the camera has rgb.
PointCloud pointsInCameraFrame(const Tiff3DCamera& camera, int stride = 1);
// All cameras' points mapped by T_rig_camera into the rig frame (origin zero). Colour is kept
// when any camera has it; cameras without rgb then contribute grey points.
PointCloud pointsInRigFrame(const Tiff3DFrame& frame, int stride = 1);

}  // namespace sw
