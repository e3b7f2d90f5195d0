// PLY reader (core/io/PlyReader.cpp), its round trip with writePly, and the format dispatch of
// readPointCloud (core/io/PointCloudIO.cpp).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "core/io/ByteCursor.h"
#include "core/io/PointCloudIO.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

PointCloud parse(const std::string& bytes, const CloudReadOptions& options = {}) {
  return parsePly(test::asBytes(bytes), "t.ply", options);
}

// Appends binary values to a PLY body in the chosen byte order.
struct Body {
  bool big = false;
  std::string bytes;
  template <typename T>
  Body& put(T v) {
    if (big != (std::endian::native == std::endian::big)) v = ByteCursor::byteswapValue(v);
    bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    return *this;
  }
};

std::string errorOf(const std::string& bytes) {
  try {
    parse(bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

// The vertex count a PLY header declares, read independently of the reader under test.
std::size_t headerVertexCount(const std::string& file) {
  const std::size_t at = file.find("element vertex ");
  return at == std::string::npos ? 0 : std::stoul(file.substr(at + 15, 20));
}

TEST(PlyReader, ReadsAsciiAndTakesTheFirstPointRoundedAsOrigin) {
  const PointCloud c = parse(
      "ply\nformat ascii 1.0\ncomment hello\nelement vertex 2\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n"
      "1.25 -2.5 3.75\n\n4 5.5 -6\n");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.origin, Eigen::Vector3d(1, -3, 4));  // round(1.25), round(-2.5), round(3.75)
  EXPECT_EQ(c.absolute(0), Eigen::Vector3d(1.25, -2.5, 3.75));
  EXPECT_EQ(c.absolute(1), Eigen::Vector3d(4, 5.5, -6));
  EXPECT_FALSE(c.hasIntensity());
  EXPECT_FALSE(c.hasColor());
}

TEST(PlyReader, AcceptsCrlfHeaderAndTypeAliases) {
  const PointCloud c = parse(
      "ply\r\nformat ascii 1.0\r\nelement vertex 1\r\nproperty float32 x\r\n"
      "property float64 y\r\nproperty int16 z\r\nproperty uint8 i\r\nend_header\r\n"
      "0.5 1.5 -7 200\r\n");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.absolute(0), Eigen::Vector3d(0.5, 1.5, -7));
  ASSERT_TRUE(c.hasIntensity());
  EXPECT_EQ(c.intensity[0], 200.0f);
}

TEST(PlyReader, KeepsMillimetresAtUtmCoordinatesInDoublePly) {
  const Eigen::Vector3d utm(654321.1234, 5712345.6789, -812.0005);
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2\n"
      "property double x\nproperty double y\nproperty double z\nend_header\n";
  Body b;
  b.put(utm.x()).put(utm.y()).put(utm.z());
  b.put(utm.x() + 12.3456).put(utm.y() - 7.8912).put(utm.z() + 0.0042);
  const PointCloud c = parse(header + b.bytes);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.origin, Eigen::Vector3d(654321, 5712346, -812));
  EXPECT_LT((c.absolute(0) - utm).cwiseAbs().maxCoeff(), 0.5e-3);
  EXPECT_LT(
      (c.absolute(1) - (utm + Eigen::Vector3d(12.3456, -7.8912, 0.0042))).cwiseAbs().maxCoeff(),
      0.5e-3);
  // A float alone keeps only half a metre at y = 5.7e6: the precision comes from the origin.
  EXPECT_GT(std::abs(static_cast<double>(static_cast<float>(utm.y())) - utm.y()), 0.1);
}

TEST(PlyReader, StoresRelativeToTheCallersOrigin) {
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
      "property double z\nend_header\n654321.1234 5712345.6789 -812.0005\n";
  CloudReadOptions options;
  options.origin = Eigen::Vector3d(654000, 5712000, -800);
  const PointCloud c = parse(text, options);
  EXPECT_EQ(c.origin, *options.origin);
  EXPECT_NEAR(c.points[0].x(), 321.1234f, 1e-4f);
  EXPECT_LT((c.absolute(0) - Eigen::Vector3d(654321.1234, 5712345.6789, -812.0005)).norm(), 0.5e-3);
}

TEST(PlyReader, OriginCommentRestoresTheOrigin) {
  const std::string text =
      "ply\nformat ascii 1.0\ncomment origin 654321 5712345 -812\nelement vertex 1\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n0.1234 0.6789 -0.0005\n";
  const PointCloud c = parse(text);
  EXPECT_EQ(c.origin, Eigen::Vector3d(654321, 5712345, -812));
  EXPECT_LT((c.absolute(0) - Eigen::Vector3d(654321.1234, 5712345.6789, -812.0005)).norm(), 1e-6);

  // A caller's origin decides where points are stored; the comment still says where they are.
  CloudReadOptions options;
  options.origin = Eigen::Vector3d(654300, 5712300, -800);
  const PointCloud d = parse(text, options);
  EXPECT_EQ(d.origin, *options.origin);
  EXPECT_LT((d.absolute(0) - Eigen::Vector3d(654321.1234, 5712345.6789, -812.0005)).norm(), 1e-5);
}

struct RoundTrip {
  PlyEncoding encoding;
  bool double_precision;
  bool absolute;
};

class PlyRoundTrip : public ::testing::TestWithParam<RoundTrip> {};

TEST_P(PlyRoundTrip, WritePlyThenParsePlyGivesTheSameCloud) {
  PointCloud cloud;
  cloud.origin = Eigen::Vector3d(654321, 5712345, -812);
  for (int i = 0; i < 50; ++i) {
    cloud.points.emplace_back(0.1234f * static_cast<float>(i),
                              -3.5f + 0.01f * static_cast<float>(i),
                              static_cast<float>(i % 7) * 1.5f);
    cloud.intensity.push_back(0.25f * static_cast<float>(i));
    cloud.rgb.push_back({static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(255 - i),
                         static_cast<std::uint8_t>(i * 5)});
  }
  test::TempDir tmp;
  const auto path = tmp / "c.ply";
  PlyWriteOptions w;
  w.encoding = GetParam().encoding;
  w.double_precision = GetParam().double_precision;
  w.absolute = GetParam().absolute;
  writePly(path, cloud, w);
  const PointCloud back = readPointCloud(path);
  ASSERT_EQ(back.size(), cloud.size());
  // Relative writes carry the origin in a comment; absolute ones get the first point rounded.
  EXPECT_EQ(back.origin,
            GetParam().absolute ? Eigen::Vector3d(654321, 5712342, -812) : cloud.origin);
  // Float absolute coordinates at y = 5.7e6 are only good to 0.25 m: that is what double is for.
  const double tol = GetParam().absolute && !GetParam().double_precision ? 0.5 : 1e-6;
  ASSERT_EQ(back.intensity.size(), cloud.size());
  ASSERT_EQ(back.rgb.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_LT((back.absolute(i) - cloud.absolute(i)).cwiseAbs().maxCoeff(), tol) << i;
    EXPECT_EQ(back.intensity[i], cloud.intensity[i]);
    EXPECT_EQ(back.rgb[i], cloud.rgb[i]);
  }
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, PlyRoundTrip,
                         ::testing::Values(RoundTrip{PlyEncoding::Ascii, false, false},
                                           RoundTrip{PlyEncoding::Ascii, true, false},
                                           RoundTrip{PlyEncoding::Ascii, true, true},
                                           RoundTrip{PlyEncoding::BinaryLittleEndian, false, false},
                                           RoundTrip{PlyEncoding::BinaryLittleEndian, true, false},
                                           RoundTrip{PlyEncoding::BinaryLittleEndian, true, true},
                                           RoundTrip{PlyEncoding::BinaryLittleEndian, false, true},
                                           RoundTrip{PlyEncoding::BinaryBigEndian, false, false},
                                           RoundTrip{PlyEncoding::BinaryBigEndian, true, false},
                                           RoundTrip{PlyEncoding::BinaryBigEndian, true, true}));

TEST(PlyReader, UtmDoubleRoundTripThroughWritePlyAbsolute) {
  PointCloud cloud;
  cloud.origin = Eigen::Vector3d(654321, 5712345, -812);
  cloud.points.emplace_back(0.1234f, 0.6789f, -0.0005f);
  test::TempDir tmp;
  PlyWriteOptions w;
  w.double_precision = true;
  w.absolute = true;
  writePly(tmp / "utm.ply", cloud, w);
  const PointCloud back = readPointCloud(tmp / "utm.ply");
  EXPECT_LT((back.absolute(0) - Eigen::Vector3d(654321.1234, 5712345.6789, -812.0005))
                .cwiseAbs()
                .maxCoeff(),
            0.5e-3);
}

// A big-endian file with a face element (list properties) before the vertices, a vertex list
// property, extra scalar properties of several types, r/g/b and a ushort scalar_intensity.
TEST(PlyReader, SkipsOtherElementsListsAndExtraPropertiesInBigEndian) {
  const std::string header =
      "ply\nformat binary_big_endian 1.0\nobj_info test\n"
      "element face 2\nproperty list uchar int vertex_indices\nproperty short flags\n"
      "element empty 1000000000\n"
      "element vertex 2\nproperty char c\nproperty float x\nproperty list ushort double nn\n"
      "property float y\nproperty ushort scalar_intensity\nproperty double z\n"
      "property uchar r\nproperty uchar g\nproperty uchar b\nproperty uint extra\n"
      "element edge 1\nproperty list uchar int ends\nend_header\n";
  Body b{true, {}};
  b.put<std::uint8_t>(3).put<std::int32_t>(0).put<std::int32_t>(1).put<std::int32_t>(2);
  b.put<std::int16_t>(-1);
  b.put<std::uint8_t>(0).put<std::int16_t>(7);  // an empty list
  const auto vertex = [&](float x, std::uint16_t n_list, float y, std::uint16_t inten, double z,
                          std::uint8_t red) {
    b.put<std::int8_t>(-5).put(x).put(n_list);
    for (std::uint16_t k = 0; k < n_list; ++k)
      b.put(1e300);
    b.put(y).put(inten).put(z).put(red).put<std::uint8_t>(20).put<std::uint8_t>(30);
    b.put<std::uint32_t>(0xdeadbeef);
  };
  vertex(1.5f, 3, -2.25f, 65535, 10.125, 10);
  vertex(-4.0f, 0, 8.0f, 7, -0.5, 255);
  b.put<std::uint8_t>(2).put<std::int32_t>(0).put<std::int32_t>(1);
  const PointCloud c = parse(header + b.bytes);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.absolute(0), Eigen::Vector3d(1.5, -2.25, 10.125));
  EXPECT_EQ(c.absolute(1), Eigen::Vector3d(-4.0, 8.0, -0.5));
  ASSERT_EQ(c.intensity.size(), 2u);
  EXPECT_EQ(c.intensity[0], 65535.0f);
  EXPECT_EQ(c.intensity[1], 7.0f);
  ASSERT_EQ(c.rgb.size(), 2u);
  EXPECT_EQ(c.rgb[0], (std::array<std::uint8_t, 3>{10, 20, 30}));
  EXPECT_EQ(c.rgb[1], (std::array<std::uint8_t, 3>{255, 20, 30}));
}

TEST(PlyReader, SkipsAsciiElementsBeforeTheVerticesAndListsInVertices) {
  const PointCloud c = parse(
      "ply\nformat ascii 1.0\nelement face 2\nproperty list uchar int vertex_indices\n"
      "element vertex 2\nproperty float x\nproperty list uchar float n\nproperty float y\n"
      "property float z\nproperty int red\nend_header\n"
      "3 0 1 2\n4 0 1 2 3\n1 2 9 9 2 3 7\n4 0 5 6 -1\n");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.absolute(0), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(c.absolute(1), Eigen::Vector3d(4, 5, 6));
  EXPECT_FALSE(c.hasColor());  // red alone, and not uchar: no colour
}

TEST(PlyReader, ZeroVerticesIsAnEmptyCloud) {
  const PointCloud c = parse(
      "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n");
  EXPECT_TRUE(c.empty());
}

TEST(PlyReader, ParsesAMillionBinaryPoints) {
  constexpr std::size_t n = 1'000'000;
  std::string file =
      "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(n) +
      "\nproperty float x\nproperty float y\nproperty float z\nproperty float intensity\n"
      "end_header\n";
  Body b;
  b.bytes.reserve(n * 16);
  for (std::size_t i = 0; i < n; ++i)
    b.put(static_cast<float>(i % 1000) * 0.01f)
        .put(static_cast<float>(i / 1000) * 0.01f)
        .put(-1.0f)
        .put(static_cast<float>(i % 256));
  const PointCloud c = parse(file + b.bytes);
  ASSERT_EQ(c.size(), n);
  // Origin is the first point rounded, (0, 0, -1); floats relative to it come back exactly.
  EXPECT_EQ(c.origin, Eigen::Vector3d(0, 0, -1));
  const double last = static_cast<double>(999.0f * 0.01f);
  EXPECT_EQ(c.absolute(n - 1), Eigen::Vector3d(last, last, -1.0));
  EXPECT_EQ(c.intensity[n - 1], static_cast<float>((n - 1) % 256));
}

TEST(PlyReader, ReadsTheRealLidarScan) {
  const auto path = test::realData("lidar-pair/source.ply");
  const std::string file = test::readFile(path);
  const PointCloud c = readPointCloud(path);
  EXPECT_EQ(headerVertexCount(file), 69792u);
  EXPECT_EQ(c.size(), headerVertexCount(file));
  ASSERT_TRUE(c.hasIntensity());  // "property float scalar_intensity"
  EXPECT_EQ(c.intensity.size(), c.size());
  const Bounds3d b = bounds(c);
  const Eigen::Vector3d extent = b.max - b.min;
  EXPECT_NEAR(extent.x(), 42.24, 0.05);
  EXPECT_NEAR(extent.y(), 58.51, 0.05);
  EXPECT_NEAR(extent.z(), 12.19, 0.05);
  float max_i = 0;
  for (float v : c.intensity)
    max_i = std::max(max_i, v);
  EXPECT_EQ(max_i, 187.0f);
}

TEST(PlyReader, ReadsTheRealAsciiBunnyScan) {
  const auto path = test::realData("bunny-scans/bun000.ply");
  const std::string file = test::readFile(path);
  const PointCloud c = readPointCloud(path);  // CRLF, obj_info, a range_grid element after
  EXPECT_EQ(headerVertexCount(file), 40256u);
  EXPECT_EQ(c.size(), headerVertexCount(file));
  for (std::size_t i = 0; i < c.size(); ++i)
    ASSERT_TRUE(c.absolute(i).allFinite()) << i;
  const Bounds3d b = bounds(c);
  const Eigen::Vector3d extent = b.max - b.min;
  EXPECT_GT(extent.maxCoeff(), 0.12);
  EXPECT_LT(extent.maxCoeff(), 0.18);
  EXPECT_EQ(c.absolute(0), Eigen::Vector3d(-0.06325f, 0.0359793f, 0.0420873f).cast<double>());
}

// ---- errors ----------------------------------------------------------------------------------

const std::string kXyzHeader = "property float x\nproperty float y\nproperty float z\nend_header\n";

std::string binaryFile(std::uint64_t declared, std::size_t present) {
  std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                  std::to_string(declared) + "\n" + kXyzHeader;
  Body b;
  for (std::size_t i = 0; i < present; ++i)
    b.put(1.0f).put(2.0f).put(3.0f);
  return s + b.bytes;
}

struct BadPly {
  std::string bytes;
  std::string message;  // expected substring of "t.ply: LOCATION: PROBLEM"
};

void PrintTo(const BadPly& b, std::ostream* os) {
  *os << b.message;
}

class PlyErrors : public ::testing::TestWithParam<BadPly> {};

TEST_P(PlyErrors, NameTheProblemAndWhere) {
  const std::string what = errorOf(GetParam().bytes);
  EXPECT_NE(what.find("t.ply: "), std::string::npos) << what;
  EXPECT_NE(what.find(GetParam().message), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, PlyErrors,
    ::testing::Values(
        BadPly{"plx\nformat ascii 1.0\n", "byte 0: does not start with \"ply\""},
        BadPly{"", "does not start with \"ply\""},
        BadPly{"ply\nelement vertex 1\n" + kXyzHeader, "line 2: missing format line"},
        BadPly{"ply\nelement vertex 0\nend_header\n", "line 2: missing format line"},
        BadPly{"ply\ncomment x\nend_header\n", "line 3: missing format line"},
        BadPly{"ply\nformat binary_middle_endian 1.0\n",
               "line 2: unknown format \"binary_middle_endian\""},
        BadPly{"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n",
               "line 4: missing end_header"},
        BadPly{"ply\nformat ascii 1.0\nelement face 0\nend_header\n", "line 4: no vertex element"},
        BadPly{"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
               "end_header\n1 2\n",
               "missing property \"z\" in element vertex"},
        BadPly{"ply\nformat ascii 1.0\nelement vertex 1\nproperty flaot x\n",
               "line 4: unknown property type \"flaot\""},
        BadPly{"ply\nformat ascii 1.0\nelement vertex -3\n",
               "line 3: element count \"-3\" is not a non-negative integer"},
        BadPly{"ply\nformat ascii 1.0\nelement vertex 2\n" + kXyzHeader + "1 2 3\n1 abc 3\n",
               "line 9: non-numeric value \"abc\" for \"y\""},
        BadPly{"ply\nformat ascii 1.0\nelement vertex 2\n" + kXyzHeader + "1 2 3\n\n1 2\n",
               "line 10: too few values for vertex 1 (missing \"z\")"},
        BadPly{"ply\nformat ascii 1.0\nelement vertex 1\n" + kXyzHeader + "1 2 3 4\n",
               "line 8: more values than the header declares"},
        BadPly{"ply\nformat ascii 1.0\nelement vertex 2\n" + kXyzHeader + "1 2 3\n\n\n\n\n\n\n",
               "line 14: file ends after 1 of 2 declared vertices"},
        BadPly{"ply\nformat ascii 1.0\nelement vertex 2\n" + kXyzHeader + "1 2 3\n1 nan 3\n",
               "line 9: non-finite coordinate in vertex 1"},
        BadPly{"ply\nformat ascii 1.0\nelement vertex 1\nproperty float intensity\n" + kXyzHeader +
                   "nan 1 2 3\n",
               "line 9: non-finite intensity (or too large for a float) in vertex 0"},
        BadPly{"ply\nformat ascii 1.0\nelement vertex 1\n" + kXyzHeader + "inf 2 3\n",
               "line 8: non-finite coordinate in vertex 0"},
        BadPly{"ply\nformat ascii 1.0\nelement vertex 4000000000\n" + kXyzHeader + "1 2 3\n",
               "the header declares 4000000000 vertices, but the remaining 6 bytes can hold at "
               "most 1"},
        // 7 of 10 vertices: the data (116 header bytes + 84) ends where vertex 7 would start.
        BadPly{binaryFile(10, 7), "byte 200: file ends after 7 of 10 declared vertices"},
        BadPly{binaryFile(10, 7) + "xx", "byte 200: file ends after 7 of 10 declared vertices"},
        BadPly{binaryFile(4000000000, 10),
               "file ends after 10 of 4000000000 declared vertices (12 bytes per vertex"},
        BadPly{"ply\nformat binary_little_endian 1.0\nelement face 3\n"
               "property list uchar int vertex_indices\nelement vertex 0\n" +
                   kXyzHeader + std::string("\x02\0\0\0\0\x01\0\0\0\x05\0\0", 12),
               "file ends inside element \"face\" (after 1 of 3 declared)"},
        BadPly{"ply\nformat binary_little_endian 1.0\nelement vertex 2\n"
               "property list uchar float n\n" +
                   kXyzHeader + std::string(13, '\0') + std::string("\x09", 1) +
                   std::string(20, '\0'),
               "file ends inside vertex 1 of 2 declared vertices"},
        BadPly{"ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float x\nend_header\n",
               "vertex property \"x\" is a list"},
        BadPly{"ply\nformat ascii 1.0\n" + std::string(70000, '\n'),
               "header is longer than 65536 bytes without end_header"},
        BadPly{"ply\nformat ascii 1.0\ncomment " + std::string(5000, 'a') + "\nend_header\n",
               "line 3: header line is longer than 4096 bytes"},
        BadPly{"ply\nformat ascii 1.0\nvertex 3\n", "line 3: unknown header keyword \"vertex\""},
        BadPly{"ply\nformat ascii 1.0\nproperty float x\n", "line 3: property before any element"},
        BadPly{"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
               "property float z\nproperty uchar red\nproperty uchar green\n"
               "property uchar blue\nend_header\n1 2 3 4 5 300\n",
               "line 11: colour value in vertex 0 is not an integer 0..255"}));

TEST(PlyReader, RejectsBinaryNanWithTheVertexIndex) {
  std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + kXyzHeader;
  const std::size_t data = s.size();
  Body b;
  b.put(1.0f).put(2.0f).put(3.0f);
  b.put(1.0f).put(2.0f).put(3.0f);
  b.put(1.0f).put(std::numeric_limits<float>::quiet_NaN()).put(3.0f);
  EXPECT_EQ(errorOf(s + b.bytes),
            "t.ply: byte " + std::to_string(data + 24) + ": non-finite coordinate in vertex 2");
}

// ---- format dispatch -------------------------------------------------------------------------

TEST(CloudFormat, ChoosesTheReaderByExtensionIgnoringCase) {
  EXPECT_EQ(cloudFormatFromPath("a/b.ply"), CloudFormat::Ply);
  EXPECT_EQ(cloudFormatFromPath("B.PLY"), CloudFormat::Ply);
  EXPECT_EQ(cloudFormatFromPath("c.Pcd"), CloudFormat::Pcd);
  EXPECT_EQ(cloudFormatFromPath("d.xyz"), CloudFormat::Xyz);
  EXPECT_EQ(cloudFormatFromPath("d.TXT"), CloudFormat::Xyz);
  EXPECT_EQ(cloudFormatFromPath("d.csv"), CloudFormat::Xyz);
  EXPECT_EQ(cloudFormatFromPath("d.pts"), CloudFormat::Xyz);
  EXPECT_EQ(cloudFormatFromPath("e.LAS"), CloudFormat::Las);
}

TEST(CloudFormat, RefusesLazAndUnknownExtensions) {
  try {
    cloudFormatFromPath("scan.LAZ");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "scan.LAZ: LAZ (compressed LAS) is not supported; decompress it to .las first, e.g. "
              "with laszip or PDAL");
  }
  try {
    cloudFormatFromPath("scan.e57");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "scan.e57: unknown point-cloud extension \".e57\" (supported: .ply, .pcd, .xyz, "
              ".txt, .csv, .pts, .las)");
  }
  EXPECT_THROW(cloudFormatFromPath("noextension"), InputError);
}

TEST(CloudFormat, ReadPointCloudDispatchesAndReportsMissingFiles) {
  test::TempDir tmp;
  test::writeFile(tmp / "a.CSV", "x,y,z\n1,2,3\n4,5,6\n");
  const PointCloud c = readPointCloud(tmp / "a.CSV");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.absolute(1), Eigen::Vector3d(4, 5, 6));
  test::writeFile(tmp / "a.ply",
                  "ply\nformat ascii 1.0\nelement vertex 1\n" + kXyzHeader + "7 8 9\n");
  EXPECT_EQ(readPointCloud(tmp / "a.ply").absolute(0), Eigen::Vector3d(7, 8, 9));
  EXPECT_THROW(readPointCloud(tmp / "missing.ply"), InputError);
  // The name in messages is the path, so a bad frame in a campaign is easy to find.
  test::writeFile(tmp / "bad.ply", "nope");
  try {
    readPointCloud(tmp / "bad.ply");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (tmp / "bad.ply").string());
  }
}

}  // namespace
}  // namespace sw
