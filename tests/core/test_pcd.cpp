#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/io/Lzf.h"
#include "core/io/PointCloudIO.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"

#ifdef SHAFTWATCH_HAVE_PCL_IO
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#endif

namespace sw {
namespace {

using Rgb = std::array<std::uint8_t, 3>;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

CloudReadOptions atZero() {
  CloudReadOptions o;
  o.origin = Eigen::Vector3d::Zero();
  return o;
}

PointCloud parse(const std::string& bytes, const CloudReadOptions& options = atZero()) {
  return parsePcd(test::asBytes(bytes), "test.pcd", options);
}

// Little-endian host assumed, as everywhere in these tests.
template <typename T>
void append(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// A valid LZF stream that uses literal runs only (at most 32 bytes each).
std::string lzfLiterals(const std::string& raw) {
  std::string out;
  for (std::size_t i = 0; i < raw.size(); i += 32) {
    const std::size_t n = std::min<std::size_t>(32, raw.size() - i);
    out += static_cast<char>(n - 1);
    out += raw.substr(i, n);
  }
  return out;
}

std::string header(const std::string& fields, const std::string& size, const std::string& type,
                   const std::string& count, std::uint64_t width, std::uint64_t height,
                   const std::string& data) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " +
         size + "\nTYPE " + type + "\nCOUNT " + count + "\nWIDTH " + std::to_string(width) +
         "\nHEIGHT " + std::to_string(height) + "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(width * height) + "\nDATA " + data + "\n";
}

TEST(Pcd, ReadsAsciiWithIntensityAndPackedColour) {
  // PCL >= 1.8 prints a packed colour as an unsigned integer (TYPE U).
  const std::string pcd =
      header("x y z intensity rgb", "4 4 4 4 4", "F F F F U", "1 1 1 1 1", 2, 1, "ascii") +
      "1.5 -2.25 3 0.5 16744449\n"
      "-0.125 7 -8.5 100 255\n";
  const PointCloud cloud = parse(pcd);
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.points[0], Eigen::Vector3f(1.5f, -2.25f, 3.0f));
  EXPECT_EQ(cloud.points[1], Eigen::Vector3f(-0.125f, 7.0f, -8.5f));
  EXPECT_EQ(cloud.intensity, (std::vector<float>{0.5f, 100.0f}));
  ASSERT_EQ(cloud.rgb.size(), 2u);
  EXPECT_EQ(cloud.rgb[0], (Rgb{0xFF, 0x80, 0x01}));
  EXPECT_EQ(cloud.rgb[1], (Rgb{0, 0, 0xFF}));
}

TEST(Pcd, ReadsOldStyleFloatColoursAndCrLfLines) {
  // Old writers printed the packed colour as the float with the same bits.
  float packed = 0;
  const std::uint32_t bits = 0x00204060;
  std::memcpy(&packed, &bits, 4);
  char token[64];
  std::snprintf(token, sizeof token, "%.9g", static_cast<double>(packed));
  std::string pcd =
      "VERSION .7\r\n# a comment\r\nFIELDS x y z rgb\r\nSIZE 4 4 4 4\r\n"
      "TYPE F F F F\r\nWIDTH 1\r\nHEIGHT 1\r\nPOINTS 1\r\nDATA ascii\r\n";
  pcd += "1 2 3 " + std::string(token) + "\r\n";
  const PointCloud cloud = parse(pcd);
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(cloud.rgb[0], (Rgb{0x20, 0x40, 0x60}));
  EXPECT_FALSE(cloud.hasIntensity());
}

TEST(Pcd, MissingCountMeansOne) {
  std::string pcd =
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n"
      "DATA binary\n";
  for (float v : {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f})
    append(pcd, v);
  const PointCloud cloud = parse(pcd);
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.points[1], Eigen::Vector3f(4, 5, 6));
}

TEST(Pcd, SkipsFieldsItDoesNotUse) {
  // Padding, a 3-vector, a label and a double around x y z, intensity as U2.
  std::string pcd = header("_ normal x y label z intensity curvature", "1 4 4 4 4 4 2 8",
                           "U F F F U F U F", "3 3 1 1 1 1 1 1", 2, 1, "binary");
  for (int i = 0; i < 2; ++i) {
    pcd += "\x01\x02\x03";
    for (int k = 0; k < 3; ++k)
      append(pcd, 9.0f);
    append(pcd, 10.0f * static_cast<float>(i + 1));
    append(pcd, -1.5f);
    append(pcd, std::uint32_t{77});
    append(pcd, 0.25f);
    append(pcd, static_cast<std::uint16_t>(4000 + i));
    append(pcd, 0.125);
  }
  const PointCloud cloud = parse(pcd);
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.points[0], Eigen::Vector3f(10.0f, -1.5f, 0.25f));
  EXPECT_EQ(cloud.points[1], Eigen::Vector3f(20.0f, -1.5f, 0.25f));
  EXPECT_EQ(cloud.intensity, (std::vector<float>{4000.0f, 4001.0f}));
  EXPECT_FALSE(cloud.hasColor());
}

TEST(Pcd, DoubleCoordinatesKeepMillimetresAtUtm) {
  std::string pcd = header("x y z", "8 8 8", "F F F", "1 1 1", 2, 1, "binary");
  for (double v : {654321.123, 5712345.678, -812.001, 654400.0, 5712300.5, -790.25})
    append(pcd, v);
  const PointCloud cloud = parse(pcd, {});
  ASSERT_EQ(cloud.size(), 2u);
  // Without a caller's origin the first point, rounded to metres, is the origin.
  EXPECT_EQ(cloud.origin, Eigen::Vector3d(654321, 5712346, -812));
  EXPECT_NEAR(cloud.absolute(0).x(), 654321.123, 0.5e-3);
  EXPECT_NEAR(cloud.absolute(0).y(), 5712345.678, 0.5e-3);
  EXPECT_NEAR(cloud.absolute(0).z(), -812.001, 0.5e-3);
  EXPECT_NEAR(cloud.absolute(1).y(), 5712300.5, 0.5e-3);
}

TEST(Pcd, DropsPointsWithoutAMeasurement) {
  // An organized 3 x 2 cloud; two pixels have no return. Intensity stays aligned.
  const std::string ascii =
      header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", 3, 2, "ascii") +
      "1 1 1 10\nnan nan nan 11\n2 2 2 12\n\n3 3 3 13\n4 nan 4 14\n"
      "5 5 5 15\n";
  const PointCloud a = parse(ascii);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a.points[3], Eigen::Vector3f(5, 5, 5));
  EXPECT_EQ(a.intensity, (std::vector<float>{10, 12, 13, 15}));

  std::string binary = header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", 3, 2, "binary");
  for (float v : {1.0f, 1.0f, 1.0f, 10.0f, kNaN, kNaN, kNaN, 11.0f, 2.0f, 2.0f, 2.0f, 12.0f,
                  3.0f, 3.0f, 3.0f, 13.0f, 4.0f, 4.0f, kNaN, 14.0f, 5.0f, 5.0f, 5.0f, 15.0f})
    append(binary, v);
  const PointCloud b = parse(binary);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(b.intensity, (std::vector<float>{10, 12, 13, 15}));
}

TEST(Pcd, ReadsBinaryCompressedPlanes) {
  // Fields are stored one plane after the other: all x, all y, all z, all intensity.
  std::string planes;
  for (float v : {1.0f, 2.0f, 3.0f, -1.0f, -2.0f, -3.0f, 0.5f, 0.25f, 0.125f, 7.0f, 8.0f, 9.0f})
    append(planes, v);
  const std::string lzf = lzfLiterals(planes);
  std::string pcd =
      header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", 3, 1, "binary_compressed");
  append(pcd, static_cast<std::uint32_t>(lzf.size()));
  append(pcd, static_cast<std::uint32_t>(planes.size()));
  pcd += lzf;
  const PointCloud cloud = parse(pcd);
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud.points[0], Eigen::Vector3f(1.0f, -1.0f, 0.5f));
  EXPECT_EQ(cloud.points[2], Eigen::Vector3f(3.0f, -3.0f, 0.125f));
  EXPECT_EQ(cloud.intensity, (std::vector<float>{7, 8, 9}));
}

TEST(Pcd, ReadsAnEmptyCloud) {
  for (const char* data : {"ascii", "binary"})
    EXPECT_TRUE(parse(header("x y z", "4 4 4", "F F F", "1 1 1", 0, 1, data)).empty()) << data;
  std::string compressed = header("x y z", "4 4 4", "F F F", "1 1 1", 0, 1, "binary_compressed");
  append(compressed, std::uint64_t{0});
  EXPECT_TRUE(parse(compressed).empty());
}

TEST(Pcd, ReadsThroughTheFileDispatch) {
  test::TempDir dir;
  test::writeFile(dir / "frame.pcd",
                  header("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, "ascii") + "1 2 3\n");
  const PointCloud cloud = readPointCloud(dir / "frame.pcd");
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud.absolute(0), Eigen::Vector3d(1, 2, 3));
}

std::vector<std::byte> lzf(const std::string& in, std::size_t out_size) {
  std::vector<std::byte> out(out_size);
  lzfDecompress(test::asBytes(in), out, "data.lzf", 100);
  return out;
}

std::string text(const std::vector<std::byte>& b) {
  return {reinterpret_cast<const char*>(b.data()), b.size()};
}

TEST(Lzf, DecodesLiteralsAndBackReferences) {
  // "abc", then 6 bytes from distance 1 (a run of c), then 7 + 10 + 2 = 19 bytes from distance 9.
  const std::string in(
      "\x02"
      "abc"
      "\x80\x00"
      "\xE0\x0A\x08",
      9);
  EXPECT_EQ(text(lzf(in, 28)),
            "abccccccc"
            "abccccccc"
            "abccccccc"
            "a");
}

struct BadLzf {
  const char* label;
  std::string in;
  std::size_t out_size;
  const char* message;
};

class LzfErrors : public ::testing::TestWithParam<BadLzf> {};

TEST_P(LzfErrors, NameTheProblem) {
  try {
    lzf(GetParam().in, GetParam().out_size);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LzfErrors,
    ::testing::Values(
        BadLzf{"BeforeStart", std::string("\x00x\x80\x05", 4), 10,
               "data.lzf: byte 102: LZF data: back reference points before the start of the "
               "output"},
        BadLzf{"LiteralCut",
               "\x05"
               "ab",
               6, "byte 100: LZF data: literal run runs past the end of the data"},
        BadLzf{"BackReferenceCut", std::string("\x00x\x80", 3), 10,
               "byte 102: LZF data: back reference runs past the end of the data"},
        BadLzf{"LongBackReferenceCut", std::string("\x00x\xE0\x01", 4), 20,
               "back reference runs past the end of the data"},
        BadLzf{"LiteralOverflows",
               "\x03"
               "abcd",
               3, "byte 100: LZF data: output exceeds the declared uncompressed size"},
        BadLzf{"BackReferenceOverflows", std::string("\x00x\x80\x00", 4), 4,
               "byte 102: LZF data: output exceeds the declared uncompressed size"},
        BadLzf{"TooShort",
               "\x02"
               "abc",
               10, "byte 104: LZF data: decompresses to 3 bytes, the header declares 10"}),
    [](const auto& param_info) { return std::string(param_info.param.label); });

struct BadPcd {
  const char* label;
  std::string bytes;
  const char* message;  // expected substring, including the location
};

std::string xyzHeader(std::uint64_t width, const std::string& data) {
  return header("x y z", "4 4 4", "F F F", "1 1 1", width, 1, data);
}

std::string compressed(std::uint32_t packed_size, std::uint32_t raw_size, const std::string& lzf,
                       int width = 2) {
  std::string s = xyzHeader(width, "binary_compressed");
  append(s, packed_size);
  append(s, raw_size);
  return s + lzf;
}

// Two finite doubles 2e300 apart: no float holds their difference.
std::string farBinary() {
  std::string s = header("x y z", "8 8 8", "F F F", "1 1 1", 2, 1, "binary");
  for (double v : {1e300, 0.0, 0.0, -1e300, 0.0, 0.0})
    append(s, v);
  return s;
}

class PcdErrors : public ::testing::TestWithParam<BadPcd> {};

TEST_P(PcdErrors, NameTheProblem) {
  try {
    parsePcd(test::asBytes(GetParam().bytes), "bad.pcd");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos) << e.what();
  }
}

// Header lines of xyzHeader: 1 comment, 2 VERSION, 3 FIELDS, 4 SIZE, 5 TYPE, 6 COUNT, 7 WIDTH,
// 8 HEIGHT, 9 VIEWPOINT, 10 POINTS, 11 DATA. With WIDTH 2 it is 164 bytes long for binary and
// 175 for binary_compressed (sizes at 175 and 179, LZF data from 183).
INSTANTIATE_TEST_SUITE_P(
    Cases, PcdErrors,
    ::testing::Values(
        BadPcd{"MissingData", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\n",
               "bad.pcd: line 5: missing DATA line"},
        BadPcd{"Empty", "", "bad.pcd: line 0: missing DATA line"},
        BadPcd{"SizeLength", header("x y z", "4 4", "F F F", "1 1 1", 1, 1, "ascii") + "1 2 3\n",
               "bad.pcd: line 4: SIZE lists 2 values but FIELDS names 3 fields"},
        BadPcd{"TypeLength", header("x y z", "4 4 4", "F F F F", "1 1 1", 1, 1, "ascii"),
               "line 5: TYPE lists 4 values but FIELDS names 3 fields"},
        BadPcd{"CountLength", header("x y z", "4 4 4", "F F F", "1", 1, 1, "ascii"),
               "line 6: COUNT lists 1 values but FIELDS names 3 fields"},
        BadPcd{"NoSize", "FIELDS x y z\nTYPE F F F\nWIDTH 1\nDATA ascii\n",
               "line 4: the header has no SIZE line"},
        BadPcd{"PointsMismatch",
               "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nPOINTS 5\nDATA ascii\n",
               "line 6: POINTS 5 does not equal WIDTH x HEIGHT = 2 x 2 = 4"},
        BadPcd{"WidthOverflow",
               "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 9223372036854775808\nHEIGHT 4\n"
               "DATA binary\n",
               "line 5: WIDTH x HEIGHT overflows"},
        BadPcd{"WidthNotANumber", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH -3\nDATA ascii\n",
               "line 4: WIDTH must be one non-negative integer"},
        BadPcd{"SizeThree", header("x y z", "4 4 3", "F F U", "1 1 1", 1, 1, "ascii"),
               "line 4: bad SIZE 3 for TYPE U of field 'z'"},
        BadPcd{"FloatTwo", header("x y z", "4 2 4", "F F F", "1 1 1", 1, 1, "ascii"),
               "line 4: bad SIZE 2 for TYPE F of field 'y'"},
        BadPcd{"TypeX", header("x y z", "4 4 4", "F X F", "1 1 1", 1, 1, "ascii"),
               "line 5: TYPE 'X' of field 'y' is not F, U or I"},
        BadPcd{"CountZero", header("x y z", "4 4 4", "F F F", "1 0 1", 1, 1, "ascii"),
               "line 6: COUNT '0' of field 'y' is not a count from 1 to 1048576"},
        BadPcd{"PointTooLarge",
               header("x y z h", "4 4 4 8", "F F F F", "1 1 1 200000", 1, 1, "binary"),
               "line 4: a point takes more than 1048576 bytes"},
        BadPcd{"NoZ", header("x y intensity", "4 4 4", "F F F", "1 1 1", 1, 1, "ascii"),
               "line 3: no z field (FIELDS x y intensity)"},
        BadPcd{"IntegerX", header("x y z", "4 4 4", "I F F", "1 1 1", 1, 1, "ascii"),
               "line 5: field x must be one float (TYPE F, SIZE 4 or 8, COUNT 1)"},
        BadPcd{"UnknownLine", "VERSION 0.7\nFILEDS x y z\n",
               "line 2: unknown header line 'FILEDS' (is this a PCD file?)"},
        BadPcd{"SecondWidth", "FIELDS x y z\nWIDTH 1\nSIZE 4 4 4\nWIDTH 2\n",
               "line 4: second WIDTH line (the first is on line 2)"},
        BadPcd{"UnknownEncoding", xyzHeader(1, "binary_lz4"),
               "line 11: unknown DATA encoding 'binary_lz4'"},
        BadPcd{"AsciiTruncated", xyzHeader(3, "ascii") + "1 2 3\n4 5 6\n",
               "line 14: truncated data: the data ends after 2 of 3 points"},
        BadPcd{"AsciiTooFewValues", xyzHeader(2, "ascii") + "1 2 3\n4 5\n",
               "line 13: expected 3 values (FIELDS x y z), found 2"},
        BadPcd{"AsciiTooManyValues", xyzHeader(1, "ascii") + "1 2 3 4\n",
               "line 12: expected 3 values (FIELDS x y z), found more"},
        BadPcd{"AsciiExtraLine", xyzHeader(1, "ascii") + "1 2 3\n4 5 6\n",
               "line 13: more data lines than POINTS (1) declares"},
        BadPcd{"AsciiBadNumber", xyzHeader(1, "ascii") + "1 two 3\n",
               "line 12: 'two' is not a number, or out of range (field y)"},
        BadPcd{"AsciiFloatOutOfRange", xyzHeader(1, "ascii") + "0 1e50 3\n",
               "line 12: '1e50' is not a number, or out of range (field y)"},
        BadPcd{
            "AsciiTooFar",
            header("x y z", "8 8 8", "F F F", "1 1 1", 2, 1, "ascii") + "1e300 0 0\n-1e300 0 0\n",
            "line 13: a point lies too far from the origin to be stored as a float"},
        BadPcd{"BinaryTooFar", farBinary(),
               "byte 188: a point lies too far from the origin to be stored as a float"},
        BadPcd{"BinaryTruncated", xyzHeader(2, "binary") + std::string(20, '\0'),
               "bad.pcd: byte 164: truncated data: the header declares 2 points of 12 bytes, but "
               "only 20 bytes follow the header"},
        BadPcd{"BinaryHugeWidth", xyzHeader(2'000'000'000'000, "binary") + std::string(100, '\0'),
               "truncated data: the header declares"},
        BadPcd{"CompressedSizeMismatch", compressed(4, 20, std::string(4, '\0')),
               "byte 179: uncompressed size 20 does not match POINTS x point size = 2 x 12"},
        BadPcd{"CompressedTruncated", compressed(100, 24, std::string(10, '\0')),
               "byte 175: truncated data: the compressed size is 100 bytes, but only 10 bytes "
               "follow"},
        BadPcd{"CompressedExpansion", compressed(3, 24 * 100, std::string("\x00\x00\x00", 3), 200),
               "is more than LZF can produce from 3 bytes (at most 88 times)"},
        BadPcd{"CompressedCorrupt", compressed(4, 24, std::string("\x00x\x80\x05", 4)),
               "byte 185: LZF data: back reference points before the start of the output"},
        BadPcd{"CompressedShort", compressed(2, 24, std::string("\x00x", 2)),
               "byte 185: LZF data: decompresses to 1 bytes, the header declares 24"}),
    [](const auto& param_info) { return std::string(param_info.param.label); });

#ifdef SHAFTWATCH_HAVE_PCL_IO
// PCL as an independent writer: our reader must give back exactly what PCL saved (binary) or
// what PCL itself reads back (ascii, which PCL prints with 8 significant digits).
enum class PclEncoding { Ascii, Binary, Compressed };

template <typename PointT>
void savePcl(const std::string& path, const pcl::PointCloud<PointT>& cloud, PclEncoding e) {
  const int status = e == PclEncoding::Ascii    ? pcl::io::savePCDFileASCII(path, cloud)
                     : e == PclEncoding::Binary ? pcl::io::savePCDFileBinary(path, cloud)
                                                : pcl::io::savePCDFileBinaryCompressed(path, cloud);
  ASSERT_EQ(status, 0);
}

// An organized 40 x 25 cloud with a NaN every 7th pixel, as a depth sensor would give.
template <typename PointT, typename Fill>
pcl::PointCloud<PointT> organizedCloud(Fill fill) {
  pcl::PointCloud<PointT> cloud(40, 25);
  cloud.is_dense = false;
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> coord(-60.0f, 60.0f);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    PointT& p = cloud[i];
    p.x = coord(rng);
    p.y = coord(rng);
    p.z = coord(rng);
    if (i % 7 == 3) p.x = p.y = p.z = kNaN;
    fill(p, rng);
  }
  return cloud;
}

template <typename PointT>
std::size_t finiteCount(const pcl::PointCloud<PointT>& cloud) {
  std::size_t n = 0;
  for (const auto& p : cloud)
    n += std::isfinite(p.x) ? 1 : 0;
  return n;
}

class PclCrossCheck : public ::testing::TestWithParam<PclEncoding> {};

TEST_P(PclCrossCheck, PointXYZI) {
  auto written = organizedCloud<pcl::PointXYZI>([](pcl::PointXYZI& p, std::mt19937& rng) {
    p.intensity = std::uniform_real_distribution<float>(0.0f, 4000.0f)(rng);
  });
  test::TempDir dir;
  const std::string path = (dir / "xyzi.pcd").string();
  savePcl(path, written, GetParam());
  pcl::PointCloud<pcl::PointXYZI> expected = written;
  if (GetParam() == PclEncoding::Ascii) {
    ASSERT_EQ(pcl::io::loadPCDFile(path, expected), 0);
  }

  const PointCloud cloud = parsePcd(test::asBytes(test::readFile(path)), path, atZero());
  ASSERT_EQ(cloud.size(), finiteCount(expected));
  EXPECT_EQ(cloud.size(), 1000u - 143u);
  ASSERT_EQ(cloud.intensity.size(), cloud.size());
  EXPECT_FALSE(cloud.hasColor());
  std::size_t j = 0;
  for (const auto& p : expected) {
    if (!std::isfinite(p.x)) continue;
    ASSERT_EQ(cloud.points[j], Eigen::Vector3f(p.x, p.y, p.z)) << j;
    ASSERT_EQ(cloud.intensity[j], p.intensity) << j;
    ++j;
  }
}

TEST_P(PclCrossCheck, PointXYZRGB) {
  auto written = organizedCloud<pcl::PointXYZRGB>([](pcl::PointXYZRGB& p, std::mt19937& rng) {
    std::uniform_int_distribution<int> byte(0, 255);
    p.r = static_cast<std::uint8_t>(byte(rng));
    p.g = static_cast<std::uint8_t>(byte(rng));
    p.b = static_cast<std::uint8_t>(byte(rng));
  });
  written[0].r = written[0].g = written[0].b = 255;  // opaque white: the packed float is a NaN
  test::TempDir dir;
  const std::string path = (dir / "xyzrgb.pcd").string();
  savePcl(path, written, GetParam());
  pcl::PointCloud<pcl::PointXYZRGB> expected = written;
  if (GetParam() == PclEncoding::Ascii) {
    ASSERT_EQ(pcl::io::loadPCDFile(path, expected), 0);
  }

  const PointCloud cloud = parsePcd(test::asBytes(test::readFile(path)), path, atZero());
  ASSERT_EQ(cloud.size(), finiteCount(expected));
  ASSERT_EQ(cloud.rgb.size(), cloud.size());
  EXPECT_FALSE(cloud.hasIntensity());
  EXPECT_EQ(cloud.rgb[0], (Rgb{255, 255, 255}));
  std::size_t j = 0;
  for (const auto& p : expected) {
    if (!std::isfinite(p.x)) continue;
    ASSERT_EQ(cloud.points[j], Eigen::Vector3f(p.x, p.y, p.z)) << j;
    ASSERT_EQ(cloud.rgb[j], (Rgb{p.r, p.g, p.b})) << j;
    ++j;
  }
}

TEST(PclCrossCheck, CompressedRepetitiveCloudUsesBackReferences) {
  // Random floats compress badly, so PCL emits mostly literal runs; a grid with constant
  // intensity makes its compressor use back references, long ones included.
  pcl::PointCloud<pcl::PointXYZI> written;
  for (int i = 0; i < 5000; ++i) {
    pcl::PointXYZI p;
    p.x = static_cast<float>(i % 50) * 0.25f;
    p.y = static_cast<float>(i / 50) * 0.25f;
    p.z = -3.0f;
    p.intensity = 100.0f;
    written.push_back(p);
  }
  test::TempDir dir;
  const std::string path = (dir / "grid.pcd").string();
  savePcl(path, written, PclEncoding::Compressed);
  const std::string bytes = test::readFile(path);
  ASSERT_LT(bytes.size(), 5000u * 16u / 4u);  // at least 4:1, impossible with literals only
  const PointCloud cloud = parsePcd(test::asBytes(bytes), path, atZero());
  ASSERT_EQ(cloud.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    const auto& p = written[i];
    ASSERT_EQ(cloud.points[i], Eigen::Vector3f(p.x, p.y, p.z)) << i;
    ASSERT_EQ(cloud.intensity[i], 100.0f) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, PclCrossCheck,
                         ::testing::Values(PclEncoding::Ascii, PclEncoding::Binary,
                                           PclEncoding::Compressed),
                         [](const auto& param_info) {
                           return param_info.param == PclEncoding::Ascii ? std::string("Ascii")
                                  : param_info.param == PclEncoding::Binary
                                      ? std::string("Binary")
                                      : std::string("Compressed");
                         });
#endif

}  // namespace
}  // namespace sw
