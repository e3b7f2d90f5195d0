#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/PointCloudIO.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

// A minimal LAS writer, for test inputs only: the public header block of LAS 1.2/1.3/1.4, one
// VLR, and point records of formats 0-10 (x y z, intensity, RGB, other fields filled with
// recognisable values). Little-endian host assumed, as everywhere in these tests.
struct LasPoint {
  Eigen::Vector3d xyz;  // absolute, metres
  std::uint16_t intensity = 0;
  std::array<std::uint16_t, 3> rgb{};
};

struct LasSpec {
  int minor = 2;
  int format = 0;
  int extra_bytes = 0;  // appended to each record, beyond what the format defines
  Eigen::Vector3d scale = Eigen::Vector3d::Constant(0.001);
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<LasPoint> points;
};

constexpr std::array<std::uint16_t, 11> kRecordLength = {20, 28, 26, 34, 57, 63,
                                                         30, 36, 38, 59, 67};
constexpr std::array<std::size_t, 11> kRgbAt = {0, 0, 20, 28, 0, 28, 0, 30, 30, 0, 30};

template <typename T>
void put(std::string& s, std::size_t at, T v) {
  ASSERT_LE(at + sizeof v, s.size());
  std::memcpy(s.data() + at, &v, sizeof v);
}

std::size_t headerSize(int minor) {
  return minor <= 2 ? 227 : minor == 3 ? 235 : 375;
}

std::string makeLas(const LasSpec& spec) {
  const std::size_t header_size = headerSize(spec.minor);
  constexpr std::size_t kVlrSize = 54 + 10;
  const std::size_t record_length = kRecordLength[static_cast<std::size_t>(spec.format)] +
                                    static_cast<std::size_t>(spec.extra_bytes);
  const std::size_t n = spec.points.size();
  std::string s(header_size + kVlrSize + n * record_length, '\0');

  std::memcpy(s.data(), "LASF", 4);
  s[24] = 1;
  s[25] = static_cast<char>(spec.minor);
  std::memcpy(s.data() + 26, "ShaftWatch test", 15);
  put<std::uint16_t>(s, 94, static_cast<std::uint16_t>(header_size));
  put<std::uint32_t>(s, 96, static_cast<std::uint32_t>(header_size + kVlrSize));
  put<std::uint32_t>(s, 100, 1);
  s[104] = static_cast<char>(spec.format);
  put<std::uint16_t>(s, 105, static_cast<std::uint16_t>(record_length));
  // LAS 1.4 writes the legacy count as 0 for formats 6-10.
  const bool legacy_zero = spec.minor >= 4 && spec.format >= 6;
  put<std::uint32_t>(s, 107, legacy_zero ? 0u : static_cast<std::uint32_t>(n));
  for (int k = 0; k < 3; ++k) {
    put<double>(s, 131 + 8 * static_cast<std::size_t>(k), spec.scale[k]);
    put<double>(s, 155 + 8 * static_cast<std::size_t>(k), spec.offset[k]);
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    lo = i == 0 ? spec.points[i].xyz : lo.cwiseMin(spec.points[i].xyz);
    hi = i == 0 ? spec.points[i].xyz : hi.cwiseMax(spec.points[i].xyz);
  }
  for (int k = 0; k < 3; ++k) {
    put<double>(s, 179 + 16 * static_cast<std::size_t>(k), hi[k]);
    put<double>(s, 187 + 16 * static_cast<std::size_t>(k), lo[k]);
  }
  if (spec.minor >= 4) put<std::uint64_t>(s, 247, n);

  // One VLR with a 10-byte payload between the header and the points.
  std::memcpy(s.data() + header_size + 2, "ShaftWatchTest", 14);
  put<std::uint16_t>(s, header_size + 18, 1234);
  put<std::uint16_t>(s, header_size + 20, 10);
  std::memset(s.data() + header_size + 54, 0x5A, 10);

  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t rec = header_size + kVlrSize + i * record_length;
    const LasPoint& p = spec.points[i];
    for (int k = 0; k < 3; ++k) {
      const long long q = std::llround((p.xyz[k] - spec.offset[k]) / spec.scale[k]);
      if (q < std::numeric_limits<std::int32_t>::min() ||
          q > std::numeric_limits<std::int32_t>::max())
        throw std::runtime_error("makeLas: coordinate does not fit int32 at this scale");
      put<std::int32_t>(s, rec + 4 * static_cast<std::size_t>(k), static_cast<std::int32_t>(q));
    }
    put<std::uint16_t>(s, rec + 12, p.intensity);
    s[rec + 14] = 0x11;  // return 1 of 1
    s[rec + 15] = 2;     // classification (formats 0-5) or flags
    if (spec.format == 1 || spec.format == 3 || spec.format == 4 || spec.format == 5)
      put<double>(s, rec + 20, 123456.789);  // GPS time
    if (spec.format >= 6) put<double>(s, rec + 22, 123456.789);
    const std::size_t rgb_at = kRgbAt[static_cast<std::size_t>(spec.format)];
    if (rgb_at != 0)
      for (std::size_t k = 0; k < 3; ++k)
        put<std::uint16_t>(s, rgb_at + rec + 2 * k, p.rgb[k]);
    if (spec.format == 8 || spec.format == 10) put<std::uint16_t>(s, rec + 36, 0xBEEF);  // NIR
    for (int e = 0; e < spec.extra_bytes; ++e)
      s[rec + kRecordLength[static_cast<std::size_t>(spec.format)] + static_cast<std::size_t>(e)] =
          static_cast<char>(0xAB);
  }
  return s;
}

// The example from the task: a UTM point that needs millimetres.
LasSpec utmSpec(int minor, int format) {
  LasSpec spec;
  spec.minor = minor;
  spec.format = format;
  spec.offset = {654000, 5712000, 0};
  spec.points = {{{654321.123, 5712345.678, -812.001}, 1200, {200, 100, 50}},
                 {{654310.500, 5712350.250, -790.000}, 65535, {0, 255, 7}}};
  return spec;
}

PointCloud parse(const std::string& bytes, const CloudReadOptions& options = {}) {
  return parseLas(test::asBytes(bytes), "test.las", options);
}

struct Variant {
  int minor;
  int format;
};

class LasVariants : public ::testing::TestWithParam<Variant> {};

TEST_P(LasVariants, RecoversUtmPointsWithinHalfAMillimetre) {
  const LasSpec spec = utmSpec(GetParam().minor, GetParam().format);
  const PointCloud cloud = parse(makeLas(spec));
  ASSERT_EQ(cloud.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const Eigen::Vector3d p = cloud.absolute(i);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(p[k], spec.points[i].xyz[k], 0.5e-3) << i << k;
  }
  // The origin is the centre of the data rounded to metres, so relative values stay small.
  EXPECT_EQ(cloud.origin, Eigen::Vector3d(654316, 5712348, -801));
  ASSERT_EQ(cloud.intensity.size(), 2u);
  EXPECT_EQ(cloud.intensity[0], 1200.0f);
  EXPECT_EQ(cloud.intensity[1], 65535.0f);
  const bool has_rgb = kRgbAt[static_cast<std::size_t>(GetParam().format)] != 0;
  ASSERT_EQ(cloud.hasColor(), has_rgb);
  if (has_rgb) {
    EXPECT_EQ(cloud.rgb[0], (std::array<std::uint8_t, 3>{200, 100, 50}));
    EXPECT_EQ(cloud.rgb[1], (std::array<std::uint8_t, 3>{0, 255, 7}));
  }
}

INSTANTIATE_TEST_SUITE_P(FormatsAndVersions, LasVariants,
                         ::testing::Values(Variant{2, 0}, Variant{2, 1}, Variant{2, 2},
                                           Variant{2, 3}, Variant{3, 0}, Variant{3, 1},
                                           Variant{3, 2}, Variant{3, 3}, Variant{4, 0},
                                           Variant{4, 1}, Variant{4, 2}, Variant{4, 3},
                                           Variant{4, 6}, Variant{4, 7}, Variant{4, 8}),
                         [](const auto& param_info) {
                           return "v1" + std::to_string(param_info.param.minor) + "_format" +
                                  std::to_string(param_info.param.format);
                         });

TEST(Las, SixteenBitColoursKeepTheirHighByte) {
  LasSpec spec = utmSpec(2, 2);
  spec.points[0].rgb = {65535, 32768, 256};
  spec.points[1].rgb = {0, 255, 511};
  const PointCloud cloud = parse(makeLas(spec));
  ASSERT_EQ(cloud.rgb.size(), 2u);
  EXPECT_EQ(cloud.rgb[0], (std::array<std::uint8_t, 3>{255, 128, 1}));
  EXPECT_EQ(cloud.rgb[1], (std::array<std::uint8_t, 3>{0, 0, 1}));
}

TEST(Las, SkipsExtraBytesAfterEachRecord) {
  for (int format : {0, 3, 7}) {
    LasSpec spec = utmSpec(4, format);
    spec.extra_bytes = 7;
    spec.points.push_back({{654330.001, 5712340.002, -800.003}, 77, {1, 2, 3}});
    const PointCloud cloud = parse(makeLas(spec));
    ASSERT_EQ(cloud.size(), 3u) << format;
    EXPECT_NEAR(cloud.absolute(2).x(), 654330.001, 0.5e-3) << format;
    EXPECT_NEAR(cloud.absolute(2).z(), -800.003, 0.5e-3) << format;
    EXPECT_EQ(cloud.intensity[2], 77.0f) << format;
    if (format != 0) {
      EXPECT_EQ(cloud.rgb[2], (std::array<std::uint8_t, 3>{1, 2, 3})) << format;
    }
  }
}

TEST(Las, UsesTheCallersOrigin) {
  CloudReadOptions options;
  options.origin = Eigen::Vector3d(654000, 5712000, 0);
  const PointCloud cloud = parse(makeLas(utmSpec(2, 0)), options);
  EXPECT_EQ(cloud.origin, *options.origin);
  EXPECT_NEAR(cloud.points[0].x(), 321.123, 1e-4);
  EXPECT_NEAR(cloud.points[0].y(), 345.678, 1e-4);
  EXPECT_NEAR(cloud.points[0].z(), -812.001, 1e-4);
}

TEST(Las, KeepsMillimetresWhenTheHeaderOffsetIsZero) {
  // Some writers leave the offset at 0 for UTM data (then a 1 cm scale is needed to fit int32);
  // the origin must still come from the data, or the floats would keep only decimetres.
  LasSpec spec = utmSpec(2, 0);
  spec.offset = Eigen::Vector3d::Zero();
  spec.scale = Eigen::Vector3d::Constant(0.01);
  spec.points[0].xyz = {654321.12, 5712345.68, -812.01};
  const PointCloud cloud = parse(makeLas(spec));
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_NEAR(cloud.absolute(0).x(), 654321.12, 0.5e-3);
  EXPECT_NEAR(cloud.absolute(0).y(), 5712345.68, 0.5e-3);
  EXPECT_NEAR(cloud.absolute(0).z(), -812.01, 0.5e-3);
  EXPECT_NEAR(cloud.absolute(1).y(), 5712350.25, 0.5e-3);
}

TEST(Las, Version14PrefersThe64BitCount) {
  LasSpec spec = utmSpec(4, 1);
  std::string bytes = makeLas(spec);
  put<std::uint32_t>(bytes, 107, 1);  // a stale legacy count
  EXPECT_EQ(parse(bytes).size(), 2u);
  // A writer that filled only the legacy count.
  put<std::uint32_t>(bytes, 107, 2);
  put<std::uint64_t>(bytes, 247, 0);
  EXPECT_EQ(parse(bytes).size(), 2u);
  // Version 1.2 has no 64-bit count: the legacy one says 1 point, so only one is read.
  std::string v12 = makeLas(utmSpec(2, 1));
  put<std::uint32_t>(v12, 107, 1);
  EXPECT_EQ(parse(v12).size(), 1u);
}

TEST(Las, IgnoresBytesAfterThePointData) {
  std::string bytes = makeLas(utmSpec(4, 6));
  bytes += std::string(100, '\x7F');  // e.g. an EVLR
  EXPECT_EQ(parse(bytes).size(), 2u);
}

TEST(Las, ReadsAnEmptyFile) {
  LasSpec spec = utmSpec(3, 2);
  spec.points.clear();
  const PointCloud cloud = parse(makeLas(spec));
  EXPECT_TRUE(cloud.empty());
  EXPECT_FALSE(cloud.hasColor());
  EXPECT_EQ(cloud.origin, Eigen::Vector3d(654000, 5712000, 0));
}

TEST(Las, ReadsThroughTheFileDispatch) {
  test::TempDir dir;
  test::writeFile(dir / "scan.LAS", makeLas(utmSpec(4, 7)));
  const PointCloud cloud = readPointCloud(dir / "scan.LAS");
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_NEAR(cloud.absolute(1).x(), 654310.5, 0.5e-3);
}

TEST(Las, AClaimOfATrillionPointsFailsWithoutAllocating) {
  std::string bytes = makeLas(utmSpec(4, 0));
  bytes.resize(1024, '\0');
  put<std::uint64_t>(bytes, 247, 1'000'000'000'000ull);
  try {
    parse(bytes);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("declares 1000000000000 points of 20 bytes, but the file "
                                         "holds 29 (585 bytes after the offset to point data)"),
              std::string::npos)
        << e.what();
  }
}

struct BadLas {
  const char* label;
  std::function<void(std::string&)> mutate;
  const char* message;  // expected substring of the error
};

class LasErrors : public ::testing::TestWithParam<BadLas> {};

TEST_P(LasErrors, NameTheProblem) {
  std::string bytes = makeLas(utmSpec(2, 0));
  GetParam().mutate(bytes);
  try {
    parseLas(test::asBytes(bytes), "bad.las");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.las: byte ", 0), 0u) << what;
    EXPECT_NE(what.find(GetParam().message), std::string::npos) << what;
  }
}

std::string v14(int format) {
  return makeLas(utmSpec(4, format));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LasErrors,
    ::testing::Values(
        BadLas{"Empty", [](std::string& b) { b.clear(); },
               "file ends inside the LAS signature"},
        BadLas{"Signature", [](std::string& b) { b[3] = 'X'; },
               "not a LAS file: the signature is 'LASX'"},
        BadLas{"Version20", [](std::string& b) {
                 b[24] = 2;
                 b[25] = 0;
               },
               "unsupported LAS version 2.0 (supported: 1.0 to 1.4)"},
        BadLas{"Version15", [](std::string& b) { b[25] = 5; }, "unsupported LAS version 1.5"},
        BadLas{"HeaderTooSmall", [](std::string& b) { put<std::uint16_t>(b, 94, 200); },
               "header size 200 is too small for LAS 1.2 (needs at least 227 bytes)"},
        BadLas{"HeaderTooSmallFor14",
               [](std::string& b) {
                 b = v14(0);
                 put<std::uint16_t>(b, 94, 235);
               },
               "header size 235 is too small for LAS 1.4 (needs at least 375 bytes)"},
        BadLas{"HeaderCut", [](std::string& b) { b.resize(150); },
               "file ends inside the LAS header"},
        BadLas{"OffsetBeyondFile", [](std::string& b) { put<std::uint32_t>(b, 96, 999999); },
               "offset to point data (999999) lies beyond the end of the file (331 bytes)"},
        BadLas{"OffsetInsideHeader", [](std::string& b) { put<std::uint32_t>(b, 96, 100); },
               "offset to point data (100) lies inside the header (227 bytes)"},
        BadLas{"Truncated", [](std::string& b) { put<std::uint32_t>(b, 107, 10); },
               "truncated point data: the header declares 10 points of 20 bytes, but the file "
               "holds 2 (40 bytes after the offset to point data)"},
        BadLas{"LastRecordCut", [](std::string& b) { b.pop_back(); },
               "declares 2 points of 20 bytes, but the file holds 1"},
        BadLas{"CountOverflows",
               [](std::string& b) {
                 b = v14(0);
                 put<std::uint64_t>(b, 247, std::numeric_limits<std::uint64_t>::max());
               },
               "declares 18446744073709551615 points"},
        BadLas{"ZeroScale", [](std::string& b) { put<double>(b, 131, 0.0); },
               "x scale factor 0 is not a positive finite number"},
        BadLas{"NegativeScale", [](std::string& b) { put<double>(b, 139, -0.01); },
               "y scale factor -0.01 is not a positive finite number"},
        BadLas{"NanScale",
               [](std::string& b) { put<double>(b, 147, std::numeric_limits<double>::quiet_NaN()); },
               "z scale factor nan is not a positive finite number"},
        BadLas{"InfiniteOffset",
               [](std::string& b) { put<double>(b, 155, std::numeric_limits<double>::infinity()); },
               "x offset inf is not finite"},
        BadLas{"HugeScale", [](std::string& b) { put<double>(b, 131, 1e300); },
               "beyond any coordinate a float can hold"},
        BadLas{"Format11", [](std::string& b) { b[104] = 11; },
               "unsupported point data format 11 (LAS defines formats 0 to 10)"},
        BadLas{"Laz", [](std::string& b) { b[104] = static_cast<char>(0x80 | 3); },
               "LAZ (compressed LAS) is not supported; decompress it to .las first, e.g. with "
               "laszip or PDAL"},
        BadLas{"LazBit6", [](std::string& b) { b[104] = static_cast<char>(0x40 | 1); },
               "LAZ (compressed LAS) is not supported"},
        BadLas{"RecordTooShort", [](std::string& b) { put<std::uint16_t>(b, 105, 19); },
               "point data record length 19 is shorter than the 20 bytes point data format 0 "
               "needs"},
        BadLas{"RecordTooShortFor8",
               [](std::string& b) {
                 b = v14(8);
                 put<std::uint16_t>(b, 105, 36);
               },
               "point data record length 36 is shorter than the 38 bytes point data format 8"}),
    [](const auto& param_info) { return std::string(param_info.param.label); });

}  // namespace
}  // namespace sw
