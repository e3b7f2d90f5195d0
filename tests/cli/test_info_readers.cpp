// Every reader of outside data, through `shaftwatch info`: a good file is described (exit 0),
// a malformed one is refused with one message naming the file and the place (exit 2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/io/PointCloudIO.h"
#include "core/io/Tiff3D.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

using test::runCommand;

std::string info(const std::filesystem::path& p) {
  return std::string(SHAFTWATCH_EXE) + " info --quiet " + p.string();
}

// A LAS 1.2 file, point format 0, written byte by byte (the reader's own tests cover every
// format; this one only proves the command line reaches the reader).
std::string lasFile(std::uint32_t declared, const std::vector<std::array<std::int32_t, 3>>& pts,
                    const char* signature = "LASF") {
  std::string h(227, '\0');
  auto put = [&](std::size_t at, const auto& v) { std::memcpy(h.data() + at, &v, sizeof v); };
  std::memcpy(h.data(), signature, 4);
  h[24] = 1;
  h[25] = 2;
  put(94, std::uint16_t{227});
  put(96, std::uint32_t{227});
  h[104] = 0;
  put(105, std::uint16_t{20});
  put(107, declared);
  for (int k = 0; k < 3; ++k)
    put(131 + 8 * k, 0.001);
  put(155, 654000.0);
  put(163, 5712000.0);
  put(171, 0.0);
  for (const auto& p : pts) {
    std::string rec(20, '\0');
    std::memcpy(rec.data(), p.data(), 12);
    const std::uint16_t intensity = 100;
    std::memcpy(rec.data() + 12, &intensity, 2);
    h += rec;
  }
  return h;
}

struct ReaderCase {
  const char* file;
  std::string bytes;
  int status;
  const char* expected;  // in stdout for status 0, in stderr otherwise
};

void PrintTo(const ReaderCase& c, std::ostream* os) {
  *os << c.file;
}

class InfoReaders : public ::testing::TestWithParam<ReaderCase> {};

TEST_P(InfoReaders, DescribeOrRefuse) {
  const ReaderCase& c = GetParam();
  test::TempDir tmp;
  test::writeFile(tmp / c.file, c.bytes);
  const auto r = runCommand(info(tmp / c.file));
  EXPECT_EQ(r.status, c.status) << r.out << r.err;
  const std::string& text = c.status == 0 ? r.out : r.err;
  EXPECT_NE(text.find(c.expected), std::string::npos) << text;
  if (c.status != 0) {
    // One message, naming the file.
    EXPECT_NE(r.err.find((tmp / c.file).string() + ": "), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

const std::string kPlyHeader =
    "ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\n"
    "property float y\nproperty float z\nend_header\n";

INSTANTIATE_TEST_SUITE_P(
    Formats, InfoReaders,
    ::testing::Values(
        ReaderCase{"good.ply",
                   "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                   "property float y\nproperty float z\nend_header\n1 2 3\n4 5 6\n",
                   0, "points             2"},
        ReaderCase{"short.ply", kPlyHeader + std::string(20, '\0'), 2,
                   "byte 128: file ends after 1 of 10 declared vertices"},
        ReaderCase{"magic.ply", "plx\n", 2, "byte 0: does not start with \"ply\""},
        ReaderCase{"good.xyz", "x y z\n1 2 3\n4 5 6\n7 8 9\n", 0, "points             3"},
        ReaderCase{"bad.xyz", "1 2 3\n4 five 6\n", 2,
                   "line 2: non-numeric field \"five\" in column 2"},
        ReaderCase{"nan.xyz", "1 2 3\n4 nan 6\n", 2, "line 2: "},
        ReaderCase{"good.pcd",
                   "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\n"
                   "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n",
                   0, "points             2"},
        ReaderCase{"short.pcd",
                   "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\n"
                   "HEIGHT 1\nPOINTS 3\nDATA binary\n" +
                       std::string(10, '\0'),
                   2, "byte 96: truncated data: the header declares 3 points of 12 bytes"},
        ReaderCase{"good.las", lasFile(2, {{321123, 345678, -812001}, {1, 2, 3}}), 0,
                   "points             2"},
        ReaderCase{"short.las", lasFile(5, {{321123, 345678, -812001}}), 2,
                   "byte 227: truncated point data: the header declares 5 points"},
        ReaderCase{"sig.las", lasFile(1, {{1, 2, 3}}, "LASX"), 2,
                   "byte 0: not a LAS file: the signature is 'LASX'"},
        ReaderCase{"huge.las", lasFile(4'000'000'000u, {{1, 2, 3}}), 2, "byte 227: "},
        ReaderCase{"x.laz", "LASF", 2, "LAZ (compressed LAS) is not supported"},
        ReaderCase{"scan.e57", "x", 2, "unknown point-cloud extension \".e57\""},
        ReaderCase{"garbage.tif", "II*\0garbage", 2, "garbage.tif: "}),
    [](const ::testing::TestParamInfo<ReaderCase>& i) {
      std::string n = i.param.file;
      std::replace(n.begin(), n.end(), '.', '_');
      return n;
    });

TEST(InfoReaders, LasKeepsMillimetresAtMineGridCoordinates) {
  test::TempDir tmp;
  test::writeFile(tmp / "utm.las", lasFile(1, {{321123, 345678, -812001}}));
  const auto r = runCommand(info(tmp / "utm.las"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("x 654321.123 .. 654321.123, y 5712345.678 .. 5712345.678, z -812.001"),
            std::string::npos)
      << r.out;
}

Tiff3DFrame smallRig() {
  Tiff3DFrame f;
  for (int k = 0; k < 8; ++k) {
    Tiff3DCamera cam;
    cam.index = k;
    cam.intrinsics = {16, 12, 20.0, 20.0, 7.5, 5.5};
    cam.T_rig_camera.linear() =
        Eigen::AngleAxisd(k * M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    cam.depth_m.assign(16 * 12, 2.5f);
    cam.depth_m[0] = 0.0f;  // no measurement
    f.cameras.push_back(cam);
  }
  return f;
}

TEST(InfoReaders, Tiff3DFrameIsDescribed) {
  test::TempDir tmp;
  writeTiff3D(tmp / "rig.tif", smallRig());
  const auto r = runCommand(info(tmp / "rig.tif"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("cameras            8"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("camera 7: 16x12, fx 20.0 fy 20.0 cx 7.5 cy 5.5"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("191 depth pixels (99.5 %), z 2.50 .. 2.50 m"), std::string::npos) << r.out;
}

TEST(InfoReaders, TruncatedTiff3DIsRefused) {
  test::TempDir tmp;
  writeTiff3D(tmp / "rig.tif", smallRig());
  const std::string bytes = test::readFile(tmp / "rig.tif");
  test::writeFile(tmp / "cut.tif", bytes.substr(0, bytes.size() / 2));
  const auto r = runCommand(info(tmp / "cut.tif"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.err.find((tmp / "cut.tif").string() + ": "), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sw
