// LAS 1.0-1.4 reader, uncompressed point data record formats 0-10 (ASPRS LAS 1.4 R15).
//
// Only what ShaftWatch uses is read: x y z, intensity and, where the format has it, RGB. VLRs,
// EVLRs and waveform data are skipped. See docs/formats.md for the choices made here.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "core/io/ByteCursor.h"
#include "core/io/PointCloudIO.h"
#include "core/util/Error.h"

namespace sw {
namespace {

constexpr int kMaxFormat = 10;
// The smallest record of each point data record format (LAS 1.4 R15, tables 7-17), bytes.
constexpr std::array<std::uint16_t, kMaxFormat + 1> kMinRecordLength = {20, 28, 26, 34, 57, 63,
                                                                        30, 36, 38, 59, 67};
// Where the red/green/blue uint16 triple starts inside a record; 0 means the format has none.
constexpr std::array<std::uint16_t, kMaxFormat + 1> kRgbOffset = {0, 0,  20, 28, 0, 28,
                                                                  0, 30, 30, 0,  30};
// Every format starts with int32 X, Y, Z and uint16 intensity.
constexpr std::size_t kIntensityOffset = 12;

// Byte offsets of the public header block fields we use (LAS 1.4 R15, table 3).
constexpr std::size_t kVersionAt = 24;
constexpr std::size_t kHeaderSizeAt = 94;
constexpr std::size_t kOffsetToPointsAt = 96;
constexpr std::size_t kPointFormatAt = 104;
constexpr std::size_t kLegacyCountAt = 107;
constexpr std::size_t kScaleAt = 131;
constexpr std::size_t kCount64At = 247;

struct LasHeader {
  int minor = 0;
  std::uint16_t header_size = 0;
  std::uint32_t offset_to_points = 0;
  int format = 0;
  std::uint16_t record_length = 0;
  std::uint64_t point_count = 0;
  Eigen::Vector3d scale, offset;
};

// Smallest public header block of each minor version: 1.3 adds the waveform offset, 1.4 the
// EVLR fields and the 64-bit point counts.
std::uint16_t minHeaderSize(int minor) {
  return minor <= 2 ? 227 : minor == 3 ? 235 : 375;
}

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string printable(std::span<const std::byte> raw) {
  std::string s;
  for (std::byte b : raw) {
    const auto c = static_cast<unsigned char>(b);
    s += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  return s;
}

LasHeader readHeader(ByteCursor& in) {
  LasHeader h;
  const auto signature = in.take(4, "the LAS signature");
  if (std::memcmp(signature.data(), "LASF", 4) != 0)
    in.fail(0, "not a LAS file: the signature is '" + printable(signature) + "', expected 'LASF'");

  in.seek(kVersionAt, "the LAS version");
  const int major = in.read<std::uint8_t>("the LAS version");
  h.minor = in.read<std::uint8_t>("the LAS version");
  if (major != 1 || h.minor > 4)
    in.fail(kVersionAt, "unsupported LAS version " + std::to_string(major) + "." +
                            std::to_string(h.minor) + " (supported: 1.0 to 1.4)");

  in.seek(kHeaderSizeAt, "the header size");
  h.header_size = in.read<std::uint16_t>("the header size");
  if (h.header_size < minHeaderSize(h.minor))
    in.fail(kHeaderSizeAt, "header size " + std::to_string(h.header_size) +
                               " is too small for LAS 1." + std::to_string(h.minor) +
                               " (needs at least " + std::to_string(minHeaderSize(h.minor)) +
                               " bytes)");
  in.need(h.header_size - kHeaderSizeAt - 2, "the LAS header");

  in.seek(kOffsetToPointsAt, "the offset to point data");
  h.offset_to_points = in.read<std::uint32_t>("the offset to point data");
  in.seek(kPointFormatAt, "the point data format");
  const auto format_byte = in.read<std::uint8_t>("the point data format");
  // LASzip marks compressed point data by setting bit 7 (and bit 6 for some writers) of the
  // format; the records are then not laid out as the format says.
  if ((format_byte & 0xC0) != 0)
    in.fail(kPointFormatAt,
            "LAZ (compressed LAS) is not supported; decompress it to .las first, e.g. with "
            "laszip or PDAL");
  h.format = format_byte;
  if (h.format > kMaxFormat)
    in.fail(kPointFormatAt, "unsupported point data format " + std::to_string(h.format) +
                                " (LAS defines formats 0 to 10)");
  h.record_length = in.read<std::uint16_t>("the point data record length");
  if (h.record_length < kMinRecordLength[static_cast<std::size_t>(h.format)])
    in.fail(kPointFormatAt + 1,
            "point data record length " + std::to_string(h.record_length) +
                " is shorter than the " +
                std::to_string(kMinRecordLength[static_cast<std::size_t>(h.format)]) +
                " bytes point data format " + std::to_string(h.format) + " needs");

  in.seek(kLegacyCountAt, "the number of point records");
  const std::uint32_t legacy_count = in.read<std::uint32_t>("the number of point records");
  h.point_count = legacy_count;
  if (h.minor >= 4) {
    in.seek(kCount64At, "the 64-bit number of point records");
    const auto count64 = in.read<std::uint64_t>("the 64-bit number of point records");
    // LAS 1.4 keeps the legacy count only for old readers (and must write 0 for formats 6-10).
    // A few writers fill only the legacy field; accept that rather than read no points.
    if (count64 != 0 || legacy_count == 0) h.point_count = count64;
  }

  in.seek(kScaleAt, "the scale factors");
  const char* axis = "xyz";
  for (int k = 0; k < 3; ++k) {
    const std::size_t at = in.offset();
    h.scale[k] = in.read<double>("the scale factors");
    if (!std::isfinite(h.scale[k]) || h.scale[k] <= 0)
      in.fail(at, std::string(1, axis[k]) + " scale factor " + formatNumber(h.scale[k]) +
                      " is not a positive finite number");
  }
  for (int k = 0; k < 3; ++k) {
    const std::size_t at = in.offset();
    h.offset[k] = in.read<double>("the offsets");
    if (!std::isfinite(h.offset[k]))
      in.fail(at,
              std::string(1, axis[k]) + " offset " + formatNumber(h.offset[k]) + " is not finite");
  }

  if (h.offset_to_points > in.size())
    in.fail(kOffsetToPointsAt, "offset to point data (" + std::to_string(h.offset_to_points) +
                                   ") lies beyond the end of the file (" +
                                   std::to_string(in.size()) + " bytes)");
  if (h.offset_to_points < h.header_size)
    in.fail(kOffsetToPointsAt, "offset to point data (" + std::to_string(h.offset_to_points) +
                                   ") lies inside the header (" + std::to_string(h.header_size) +
                                   " bytes)");
  return h;
}

}  // namespace

PointCloud parseLas(std::span<const std::byte> bytes, const std::string& name,
                    const CloudReadOptions& options) {
  ByteCursor in(bytes, name);
  const LasHeader h = readHeader(in);

  // Check the declared count against the bytes present before anything is allocated: a header
  // may claim far more points than the file holds. Point data may be followed by EVLRs or
  // waveform data, so more bytes than needed are fine.
  in.seek(h.offset_to_points, "the point data");
  const std::size_t present = in.remaining();
  if (h.point_count > present / h.record_length)
    in.fail("truncated point data: the header declares " + std::to_string(h.point_count) +
            " points of " + std::to_string(h.record_length) + " bytes, but the file holds " +
            std::to_string(present / h.record_length) + " (" + std::to_string(present) +
            " bytes after the offset to point data)");
  const auto n = static_cast<std::size_t>(h.point_count);
  const std::size_t stride = h.record_length;
  const std::byte* const data = in.take(n * stride, "the point data").data();
  const std::size_t rgb_at = kRgbOffset[static_cast<std::size_t>(h.format)];

  // First pass: the extent in integer units (for the origin) and the largest colour value
  // (LAS says colours are 16-bit, but many writers store 8-bit values unscaled).
  std::array<std::int32_t, 3> lo{std::numeric_limits<std::int32_t>::max(),
                                 std::numeric_limits<std::int32_t>::max(),
                                 std::numeric_limits<std::int32_t>::max()};
  std::array<std::int32_t, 3> hi{std::numeric_limits<std::int32_t>::min(),
                                 std::numeric_limits<std::int32_t>::min(),
                                 std::numeric_limits<std::int32_t>::min()};
  std::uint16_t max_color = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::byte* rec = data + i * stride;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto v = loadLittle<std::int32_t>(rec + 4 * k);
      lo[k] = std::min(lo[k], v);
      hi[k] = std::max(hi[k], v);
    }
    if (rgb_at != 0)
      for (std::size_t k = 0; k < 3; ++k)
        max_color = std::max(max_color, loadLittle<std::uint16_t>(rec + rgb_at + 2 * k));
  }

  PointCloud cloud;
  if (n == 0) {
    cloud.origin = options.origin.value_or(h.offset.array().round().matrix());
    return cloud;
  }
  Eigen::Vector3d min_abs, max_abs;  // absolute, metres
  for (std::size_t k = 0; k < 3; ++k) {
    const int a = static_cast<int>(k);
    min_abs[a] = static_cast<double>(lo[k]) * h.scale[a] + h.offset[a];
    max_abs[a] = static_cast<double>(hi[k]) * h.scale[a] + h.offset[a];
  }
  // The centre of the data, rounded to whole metres. Not the header offset or bounds: many
  // writers leave the offset at 0 for UTM data, and bounds can be stale. The centre keeps every
  // relative coordinate as small as possible, so the floats lose the least.
  // (+ 0.0 turns a rounded -0 into 0.)
  cloud.origin =
      options.origin.value_or(((0.5 * (min_abs + max_abs)).array().round() + 0.0).matrix());
  const double reach = std::max((max_abs - cloud.origin).cwiseAbs().maxCoeff(),
                                (min_abs - cloud.origin).cwiseAbs().maxCoeff());
  if (!min_abs.allFinite() || !max_abs.allFinite() ||
      !(reach < static_cast<double>(std::numeric_limits<float>::max())))
    in.fail(kScaleAt,
            "the scale factors and offsets put the points beyond any coordinate a "
            "float can hold relative to the origin");

  cloud.points.resize(n);
  cloud.intensity.resize(n);
  if (rgb_at != 0) cloud.rgb.resize(n);
  // 16-bit colours keep their high byte; 8-bit ones are used as they are.
  const int color_shift = max_color > 255 ? 8 : 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::byte* rec = data + i * stride;
    Eigen::Vector3f& p = cloud.points[i];
    for (int k = 0; k < 3; ++k) {
      const auto raw = loadLittle<std::int32_t>(rec + 4 * static_cast<std::size_t>(k));
      const double absolute = static_cast<double>(raw) * h.scale[k] + h.offset[k];
      p[k] = static_cast<float>(absolute - cloud.origin[k]);
    }
    cloud.intensity[i] = static_cast<float>(loadLittle<std::uint16_t>(rec + kIntensityOffset));
    if (rgb_at != 0)
      for (std::size_t k = 0; k < 3; ++k)
        cloud.rgb[i][k] = static_cast<std::uint8_t>(
            loadLittle<std::uint16_t>(rec + rgb_at + 2 * k) >> color_shift);
  }
  return cloud;
}

}  // namespace sw
