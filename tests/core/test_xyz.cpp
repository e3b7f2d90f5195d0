// XYZ / CSV / PTS text reader (core/io/XyzReader.cpp).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "core/io/PointCloudIO.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

PointCloud parse(const std::string& text, const CloudReadOptions& options = {}) {
  return parseXyz(test::asBytes(text), "t.xyz", options);
}

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

using Rgb = std::array<std::uint8_t, 3>;

TEST(XyzReader, ReadsWhitespaceSeparatedPoints) {
  const PointCloud c = parse("1.5 2.5 3.5\n  -4\t5e-1   +6  \n");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.origin, Eigen::Vector3d(2, 3, 4));  // the first point rounded (half away from 0)
  EXPECT_EQ(c.absolute(0), Eigen::Vector3d(1.5, 2.5, 3.5));
  EXPECT_EQ(c.absolute(1), Eigen::Vector3d(-4, 0.5, 6));
  EXPECT_FALSE(c.hasIntensity());
  EXPECT_FALSE(c.hasColor());
}

TEST(XyzReader, ReadsCommaAndSemicolonSeparatedWithHeaderCommentsCrlfAndNoFinalNewline) {
  const PointCloud a = parse("# exported\r\n// by hand\r\nx,y,z\r\n\r\n1, 2 ,3\r\n4,5,6");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a.absolute(0), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(a.absolute(1), Eigen::Vector3d(4, 5, 6));

  const PointCloud b = parse("X;Y;Z;Intensity\n1.25;2;3;100\n4;5;6;0.5\n");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b.absolute(0), Eigen::Vector3d(1.25, 2, 3));
  ASSERT_TRUE(b.hasIntensity());
  EXPECT_EQ(b.intensity[0], 100.0f);
  EXPECT_EQ(b.intensity[1], 0.5f);

  const PointCloud bom = parse("\xEF\xBB\xBFx y z\n1 2 3\n");  // Excel's UTF-8 byte order mark
  ASSERT_EQ(bom.size(), 1u);

  const PointCloud trailing = parse("1,2,3,\n4,5,6,\n");  // a trailing separator adds nothing
  ASSERT_EQ(trailing.size(), 2u);
  EXPECT_FALSE(trailing.hasIntensity());
}

TEST(XyzReader, HeaderNamesChooseTheColumns) {
  const PointCloud c = parse("id,Z,X,Y,red,green,blue\n7,3,1,2,10,20,30\n");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.absolute(0), Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(c.hasIntensity());
  ASSERT_TRUE(c.hasColor());
  EXPECT_EQ(c.rgb[0], (Rgb{10, 20, 30}));
}

TEST(XyzReader, FourthColumnIsIntensity) {
  const PointCloud c = parse("1 2 3 0.25\n4 5 6 1000\n");
  ASSERT_EQ(c.intensity.size(), 2u);
  EXPECT_EQ(c.intensity[0], 0.25f);
  EXPECT_EQ(c.intensity[1], 1000.0f);
  EXPECT_FALSE(c.hasColor());
}

TEST(XyzReader, SixOrSevenColumnsOfByteValuesAreColour) {
  const PointCloud six = parse("1 2 3 255 0 12\n4 5 6 1 2 3\n");
  ASSERT_EQ(six.rgb.size(), 2u);
  EXPECT_EQ(six.rgb[0], (Rgb{255, 0, 12}));
  EXPECT_EQ(six.rgb[1], (Rgb{1, 2, 3}));
  EXPECT_FALSE(six.hasIntensity());

  // Leica PTS: a point count, then x y z intensity r g b.
  const PointCloud pts = parse("2\n1 2 3 -1200 10 20 30\n4 5 6 37 40 50 60\n");
  ASSERT_EQ(pts.size(), 2u);
  ASSERT_EQ(pts.intensity.size(), 2u);
  EXPECT_EQ(pts.intensity[0], -1200.0f);
  ASSERT_EQ(pts.rgb.size(), 2u);
  EXPECT_EQ(pts.rgb[1], (Rgb{40, 50, 60}));
}

TEST(XyzReader, SixColumnsOfNormalsAreNotColour) {
  // The second line's 0.5 shows these are not colours, although the first line's could be.
  const PointCloud c = parse("1 2 3 0 0 1\n4 5 6 0.5 0.5 0.7071\n");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_FALSE(c.hasColor());
  EXPECT_FALSE(c.hasIntensity());
}

TEST(XyzReader, KeepsMillimetresAtUtmCoordinates) {
  const PointCloud c = parse("654321.1234 5712345.6789 -812.0005\n654333.5 5712340.25 -811\n");
  EXPECT_EQ(c.origin, Eigen::Vector3d(654321, 5712346, -812));
  EXPECT_LT(
      (c.absolute(0) - Eigen::Vector3d(654321.1234, 5712345.6789, -812.0005)).cwiseAbs().maxCoeff(),
      0.5e-3);
  CloudReadOptions options;
  options.origin = Eigen::Vector3d(654000, 5712000, -800);
  const PointCloud d = parse("654321.1234 5712345.6789 -812.0005\n", options);
  EXPECT_EQ(d.origin, *options.origin);
  EXPECT_LT((d.absolute(0) - Eigen::Vector3d(654321.1234, 5712345.6789, -812.0005)).norm(), 0.5e-3);
}

TEST(XyzReader, RoundTripsThroughWriteXyzAtFullPrecision) {
  PointCloud cloud;
  cloud.origin = Eigen::Vector3d(654321, 5712345, -812);
  for (int i = 0; i < 20; ++i)
    cloud.points.emplace_back(0.001f * static_cast<float>(i), -1.5f, static_cast<float>(i));
  test::TempDir tmp;
  writeXyz(tmp / "c.xyz", cloud);
  CloudReadOptions options;
  options.origin = cloud.origin;
  const PointCloud back = readPointCloud(tmp / "c.xyz", options);
  ASSERT_EQ(back.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    EXPECT_EQ(back.points[i], cloud.points[i]) << i;
}

TEST(XyzReader, EmptyOrCommentOnlyInputIsAnEmptyCloud) {
  EXPECT_TRUE(parse("").empty());
  EXPECT_TRUE(parse("# nothing\n\n  \r\n").empty());
  EXPECT_TRUE(parse("x y z\n").empty());
}

TEST(XyzReader, ParsesTwoMillionLinesQuickly) {
  std::string text;
  text.reserve(2'000'000 * 40);
  char line[96];
  for (int i = 0; i < 2'000'000; ++i) {
    const int n = std::snprintf(line, sizeof line, "%.4f,%.4f,%.4f,%d\r\n", 1000.0 + i * 1e-3,
                                -2000.0 + (i % 977) * 1e-2, -812.5 - i * 1e-4, i % 4096);
    text.append(line, static_cast<std::size_t>(n));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const PointCloud c = parse(text);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(c.size(), 2'000'000u);
  EXPECT_EQ(c.intensity[4097], 1.0f);
  EXPECT_LT((c.absolute(1'999'999) -
             Eigen::Vector3d(2999.999, -2000.0 + (1'999'999 % 977) * 1e-2, -812.5 - 199.9999))
                .norm(),
            1e-4);
  // About 80 MB: a few seconds even in a debug build (no string per line, no locale).
  EXPECT_LT(seconds, 20.0) << text.size() << " bytes";
}

struct BadXyz {
  std::string text;
  std::string message;  // expected substring of "t.xyz: line N: PROBLEM"
};

void PrintTo(const BadXyz& b, std::ostream* os) {
  *os << b.message;
}

class XyzErrors : public ::testing::TestWithParam<BadXyz> {};

TEST_P(XyzErrors, NameTheProblemAndTheLine) {
  const std::string what = errorOf(GetParam().text);
  EXPECT_NE(what.find("t.xyz: "), std::string::npos) << what;
  EXPECT_NE(what.find(GetParam().message), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, XyzErrors,
    ::testing::Values(
        BadXyz{"1 2 3\n# c\n4 5\n", "line 3: too few columns: 2 (x, y and z are needed)"},
        BadXyz{"1 2 3\n4 5 six\n", "line 2: non-numeric field \"six\" in column 3"},
        BadXyz{"1,2,3\n4,,6\n", "line 2: non-numeric field \"\" in column 2"},
        BadXyz{"1 2 3\n\n4 nan 6\n", "line 3: non-finite coordinate"},
        BadXyz{"1 2 3\r\ninf 5 6\r\n", "line 2: non-finite coordinate"},
        BadXyz{"1 2 -infinity\n", "line 1: non-finite coordinate"},
        BadXyz{"1 2 3 4\n5 6 7\n",
               "line 2: inconsistent column count: 3 columns, but line 1 has 4"},
        BadXyz{"x,y,z,i\n1,2,3\n",
               "line 2: inconsistent column count: 3 columns, but the header has 4"},
        BadXyz{"1 2 3\nx y z\n", "line 2: non-numeric field \"x\" in column 1"},
        BadXyz{"# c\nx,y,z\nx,y,z\n", "line 3: non-numeric field \"x\""},
        BadXyz{"1;5;2,5;3\n",
               "line 1: non-numeric field \"2,5\" in column 3 (decimal commas are "
               "not supported)"},
        BadXyz{"1 2 3 nan\n", "line 1: non-finite intensity"},
        BadXyz{"1 2 1e400\n", "line 1: non-numeric field \"1e400\""},
        BadXyz{"x y z red green blue\n1 2 3 4 5 256\n",
               "line 2: colour value \"256\" is not an integer 0..255"},
        BadXyz{"3\n1 2 3\n4 5 6\n", "the point-count line says 3 points, but 2 follow"},
        BadXyz{"1 2\n", "line 1: too few columns: 2"},
        BadXyz{"x\n", "line 1: header line names only 1 columns"},
        BadXyz{std::string("1 2 3\n\x01\x02\x03\x04", 10), "line 2: too few columns: 1"}));

TEST(XyzReader, RefusesLinesWithAbsurdlyManyColumns) {
  std::string line;
  for (int i = 0; i < 100; ++i)
    line += "1 ";
  EXPECT_NE(errorOf("1 2 3\n" + line + "\n").find("line 2: more than 64 columns"),
            std::string::npos);
}

}  // namespace
}  // namespace sw
