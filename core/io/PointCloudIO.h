#pragma once
// Point-cloud readers and writers: PLY, PCD, XYZ/CSV text and LAS 1.2-1.4.
//
// Every reader parses from bytes and a display name, so files, fuzzers and tests share one
// code path. A malformed input throws InputError naming the file and the line or byte offset;
// readers never crash, never hang and never allocate more than the input can justify.

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "core/geometry/PointCloud.h"

namespace sw {

enum class CloudFormat { Ply, Pcd, Xyz, Las };

struct CloudReadOptions {
  // Absolute coordinates are stored relative to this origin. Unset: the reader picks one from
  // the data (the first point rounded to metres; for LAS, the centre of the data rounded to
  // metres, since many writers leave the header offset at 0 for UTM data).
  std::optional<Eigen::Vector3d> origin;
};

// Chooses the reader by extension: .ply, .pcd, .xyz/.txt/.csv/.pts, .las. ".laz" is refused
// with a message saying that compressed LAS is not supported.
CloudFormat cloudFormatFromPath(const std::filesystem::path& path);

PointCloud readPointCloud(const std::filesystem::path& path, const CloudReadOptions& options = {});

PointCloud parsePly(std::span<const std::byte> bytes, const std::string& name,
                    const CloudReadOptions& options = {});
PointCloud parsePcd(std::span<const std::byte> bytes, const std::string& name,
                    const CloudReadOptions& options = {});
PointCloud parseXyz(std::span<const std::byte> bytes, const std::string& name,
                    const CloudReadOptions& options = {});
PointCloud parseLas(std::span<const std::byte> bytes, const std::string& name,
                    const CloudReadOptions& options = {});

enum class PlyEncoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyWriteOptions {
  PlyEncoding encoding = PlyEncoding::BinaryLittleEndian;
  // Double coordinates keep absolute (e.g. UTM) coordinates exact; float is half the size and
  // enough for sensor-frame clouds.
  bool double_precision = false;
  // Write origin + point (absolute) rather than the stored relative coordinates.
  bool absolute = false;
};

// Atomic: a failed write leaves any previous file in place.
void writePly(const std::filesystem::path& path, const PointCloud& cloud,
              const PlyWriteOptions& options = {});

// Plain "x y z" text with full double precision, one point per line.
void writeXyz(const std::filesystem::path& path, const PointCloud& cloud);

}  // namespace sw
