// `shaftwatch info VOLUME.swvol`: a volume file is described with its parameters, extent and
// depth range (exit 0); a damaged one is refused in one line naming the file (exit 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <functional>

#include "core/tsd/VolumeFile.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

using test::runCommand;

std::string info(const std::filesystem::path& p) {
  return std::string(SHAFTWATCH_EXE) + " info --quiet " + p.string();
}

// Two blocks with one observed voxel each, at UTM-like coordinates 100 m below the collar:
// voxel (0, 0, 0) at the origin and voxel (15, 7, -16) at origin + 0.05 * (15, 7, -16).
TsdVolume smallVolume() {
  VolumeConfig c;
  c.voxel_size_m = 0.05;
  c.truncation_m = 0.15;
  c.free_space_m = 0.25;
  c.max_weight = 20;
  TsdVolume v(c, Eigen::Vector3d(4'500'000.0, 5'700'000.0, -100.0));
  const VoxelIndex a{0, 0, 0}, b{15, 7, -16};
  v.block(v.allocate(blockOf(a)))[static_cast<std::size_t>(offsetInBlock(a))] = Voxel{1000, 3};
  v.block(v.allocate(blockOf(b)))[static_cast<std::size_t>(offsetInBlock(b))] = Voxel{-2000, 20};
  return v;
}

void expectLine(const std::string& out, const std::string& line) {
  EXPECT_NE(out.find(line + "\n"), std::string::npos) << "missing \"" << line << "\" in\n" << out;
}

TEST(InfoVolume, DescribesAVolume) {
  test::TempDir tmp;
  VolumeInfo meta;
  meta.source = "campaigns/shaft2-may";
  saveVolume(tmp / "ref.swvol", smallVolume(), meta);
  const auto r = runCommand(info(tmp / "ref.swvol"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  expectLine(r.out, "volume " + (tmp / "ref.swvol").string());
  expectLine(r.out, "  voxel size         0.05 m");
  expectLine(r.out, "  truncation         0.15 m (3.0 voxels)");
  expectLine(r.out, "  free-space band    0.25 m in front of the surface");
  expectLine(r.out, "  max weight         20");
  expectLine(r.out, "  colour             no");
  expectLine(r.out, "  origin             4500000.000 5700000.000 -100.000 m (world)");
  expectLine(r.out, "  blocks             2 of 8^3 voxels");
  expectLine(r.out, "  observed voxels    2 (0.2 % of the blocks' voxels)");
  // One chunk of 1024 blocks (2 MB) and the smallest hash table.
  expectLine(r.out, "  memory             2.1 MB");
  expectLine(r.out, "  file size          " +
                        std::to_string(std::filesystem::file_size(tmp / "ref.swvol")) + " bytes");
  expectLine(r.out,
             "  extent (world)     x 4500000.000 .. 4500000.750, y 5700000.000 .. 5700000.350, "
             "z -100.800 .. -100.000 m (0.75 x 0.35 x 0.80 m)");
  expectLine(r.out, "  depth              100.00 .. 100.80 m below the collar");
  expectLine(r.out, "  source             campaigns/shaft2-may");
  expectLine(r.out, "  usable");
  EXPECT_EQ(r.err, "");
}

TEST(InfoVolume, RecognisedByItsMagicWhateverTheExtension) {
  test::TempDir tmp;
  saveVolume(tmp / "ref.bin", smallVolume());
  const auto r = runCommand(info(tmp / "ref.bin"));
  EXPECT_EQ(r.status, 0) << r.err;
  expectLine(r.out, "volume " + (tmp / "ref.bin").string());
}

TEST(InfoVolume, AVolumeWithoutObservationsIsNotUsable) {
  test::TempDir tmp;
  saveVolume(tmp / "empty.swvol", TsdVolume(VolumeConfig{}));
  const auto r = runCommand(info(tmp / "empty.swvol"));
  EXPECT_EQ(r.status, 2);
  expectLine(r.out, "  blocks             0 of 8^3 voxels");
  expectLine(r.out, "  extent (world)     none");
  expectLine(r.out, "  problem: the volume holds no observed voxel");
  expectLine(r.out, "  NOT usable");
}

struct Damage {
  const char* file;
  std::function<void(std::string&)> damage;
  const char* problem;
};

void PrintTo(const Damage& d, std::ostream* os) {
  *os << d.file;
}

class InfoVolumeDamage : public ::testing::TestWithParam<Damage> {};

TEST_P(InfoVolumeDamage, OneLineNamingTheFile) {
  test::TempDir tmp;
  const auto path = tmp / GetParam().file;
  saveVolume(path, smallVolume());
  std::string bytes = test::readFile(path);
  GetParam().damage(bytes);
  test::writeFile(path, bytes);
  const auto r = runCommand(info(path));
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("shaftwatch info: error: " + path.string() + ": "), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(GetParam().problem), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Volumes, InfoVolumeDamage,
    ::testing::Values(
        Damage{"cut.swvol", [](std::string& b) { b.resize(b.size() - 1000); },
               "truncated: expected "},
        Damage{"flip.swvol", [](std::string& b) { b[b.size() - 500] ^= 0x04; },
               "checksum mismatch: the file is damaged"},
        Damage{"magic.swvol", [](std::string& b) { b[0] = 'X'; },
               "byte 0: not a ShaftWatch volume file"},
        Damage{"newer.swvol", [](std::string& b) { b[8] = 7; },
               "byte 8: written by a newer ShaftWatch (format version 7; this build reads up "
               "to 2)"}),
    [](const ::testing::TestParamInfo<Damage>& i) {
      std::string n = i.param.file;
      return n.substr(0, n.find('.'));
    });

}  // namespace
}  // namespace sw
