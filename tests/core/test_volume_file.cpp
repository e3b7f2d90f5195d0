// The volume file (docs/volume-format.md): exact round trips, the documented layout, and every
// kind of damage refused with a message naming the file and the place.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include "core/tsd/VolumeFile.h"
#include "core/util/Checksum.h"
#include "core/util/Error.h"
#include "core/util/FileIO.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kName = "test.swvol";

// ---- building volumes and files --------------------------------------------------------------

// Random but valid voxels (tsd_q in [-32767, 32767], weight in [0, max_weight]) in the given
// blocks, allocated in the given order.
TsdVolume makeVolume(const VolumeConfig& config, const std::vector<BlockIndex>& blocks,
                     unsigned seed = 1, const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
  TsdVolume v(config, origin);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> tsd(-32767, 32767);
  std::uniform_int_distribution<int> weight(0, config.max_weight);
  std::uniform_int_distribution<int> byte(0, 255);
  for (const BlockIndex& b : blocks) {
    const std::uint32_t slot = v.allocate(b);
    for (Voxel& x : v.block(slot)) {
      x.weight = static_cast<std::uint16_t>(weight(rng));
      x.tsd_q = x.weight == 0 ? std::int16_t{0} : static_cast<std::int16_t>(tsd(rng));
    }
    if (ColorBlock* c = v.color(slot))
      for (auto& rgb : *c)
        for (auto& ch : rgb)
          ch = static_cast<std::uint8_t>(byte(rng));
  }
  return v;
}

std::vector<BlockIndex> someBlocks(int n) {
  std::vector<BlockIndex> b;
  for (int i = 0; i < n; ++i)
    b.push_back({i % 7 - 3, (i / 7) % 5 - 2, i / 35 - 1});
  return b;
}

std::string bytesOf(const TsdVolume& v, const VolumeInfo& info = {}) {
  std::ostringstream out;
  writeVolume(out, v, info);
  return out.str();
}

LoadedVolume parse(const std::string& file) {
  return parseVolume(test::asBytes(file), kName);
}

template <typename T>
T get(const std::string& s, std::size_t at) {
  T v;
  std::memcpy(&v, s.data() + at, sizeof v);
  return v;
}
template <typename T>
void put(std::string& s, std::size_t at, T v) {
  std::memcpy(s.data() + at, &v, sizeof v);
}

std::uint32_t headerLength(const std::string& file) {
  return get<std::uint32_t>(file, 12);
}
std::size_t blocksStart(const std::string& file) {
  return 16 + headerLength(file);
}

// Recomputes the CRC-32C over everything before it, as a writer would.
void patchChecksum(std::string& file) {
  const std::uint32_t crc = crc32c(test::asBytes(file).first(file.size() - 4));
  put(file, file.size() - 4, crc);
}

// The same file with its JSON header edited (lengths and checksum fixed up).
std::string editHeader(const std::string& file, const std::function<void(json&)>& edit) {
  json h = json::parse(file.substr(16, headerLength(file)));
  edit(h);
  const std::string text = h.dump(1);
  std::string out = file.substr(0, 12);
  out.resize(16);
  put(out, 12, static_cast<std::uint32_t>(text.size()));
  out += text + file.substr(blocksStart(file));
  patchChecksum(out);
  return out;
}

// Expects parse to fail with `problem` in the message, which starts with the file name.
void expectRefused(const std::string& file, const std::string& problem) {
  try {
    (void)parse(file);
    ADD_FAILURE() << "accepted, expected: " << problem;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(std::string(kName) + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << what;
  }
}

VolumeConfig plain() {
  VolumeConfig c;
  c.voxel_size_m = 0.02;
  c.truncation_m = 0.06;
  c.free_space_m = 0.1;
  c.max_weight = 32;
  return c;
}

VolumeConfig coloured() {
  VolumeConfig c = plain();
  c.color = true;
  return c;
}

// ---- CRC-32C ---------------------------------------------------------------------------------

TEST(Checksum, Crc32cKnownValues) {
  EXPECT_EQ(crc32c(test::asBytes("123456789")), 0xE3069283u);
  EXPECT_EQ(crc32c({}), 0u);
  // RFC 3720 (iSCSI), appendix B.4.
  EXPECT_EQ(crc32c(test::asBytes(std::string(32, '\0'))), 0x8A9136AAu);
  EXPECT_EQ(crc32c(test::asBytes(std::string(32, '\xff'))), 0x62A8AB43u);
  std::string inc(32, '\0');
  for (int i = 0; i < 32; ++i)
    inc[static_cast<std::size_t>(i)] = static_cast<char>(i);
  EXPECT_EQ(crc32c(test::asBytes(inc)), 0x46DD794Eu);
  EXPECT_EQ(crc32cPortable(test::asBytes(inc)), 0x46DD794Eu);
}

TEST(Checksum, PathsAgreeAndContinue) {
  std::mt19937 rng(7);
  std::string data(10'000, '\0');
  for (char& c : data)
    c = static_cast<char>(rng());
  const auto all = test::asBytes(data);
  // Every length near the 8-byte steps and every start alignment.
  for (std::size_t start = 0; start < 9; ++start)
    for (std::size_t n : {0, 1, 7, 8, 9, 15, 16, 17, 63, 64, 1000, 9000}) {
      const auto part = all.subspan(start, n);
      ASSERT_EQ(crc32c(part), crc32cPortable(part)) << start << " " << n;
    }
  for (std::size_t cut : {0, 1, 5, 8, 4097, 10'000})
    EXPECT_EQ(crc32c(all.subspan(cut), crc32c(all.first(cut))), crc32c(all)) << cut;
}

// ---- round trips -----------------------------------------------------------------------------

TEST(VolumeFile, RoundTripIsBitExact) {
  const TsdVolume v = makeVolume(plain(), someBlocks(40));
  VolumeInfo info;
  info.source = "campaigns/shaft2-may";
  info.created_by = "shaftwatch test";
  const std::string file = bytesOf(v, info);
  const LoadedVolume loaded = parse(file);
  EXPECT_TRUE(loaded.volume.identical(v));
  EXPECT_EQ(loaded.volume.blockCount(), 40u);
  EXPECT_EQ(loaded.volume.config().color, false);
  EXPECT_EQ(loaded.info.source, "campaigns/shaft2-may");
  EXPECT_EQ(loaded.info.created_by, "shaftwatch test");
  EXPECT_EQ(bytesOf(loaded.volume, loaded.info), file);
  // 12-byte index + 512 voxels of 4 bytes per block, 16-byte preamble, 12-byte trailer.
  EXPECT_EQ(file.size(), 16u + headerLength(file) + 40u * 2060u + 12u);
}

TEST(VolumeFile, RoundTripWithColour) {
  const TsdVolume v = makeVolume(coloured(), someBlocks(12), 3);
  const std::string file = bytesOf(v);
  const LoadedVolume loaded = parse(file);
  ASSERT_TRUE(loaded.volume.config().color);
  EXPECT_TRUE(loaded.volume.identical(v));
  const std::uint32_t s = loaded.volume.findSlot({-3, -2, -1});
  ASSERT_NE(s, TsdVolume::kNoSlot);
  EXPECT_EQ(*loaded.volume.color(s), *v.color(v.findSlot({-3, -2, -1})));
  EXPECT_EQ(bytesOf(loaded.volume, loaded.info), file);
  EXPECT_EQ(file.size(), 16u + headerLength(file) + 12u * (2060u + 1536u) + 12u);
  // Default created_by names this build.
  EXPECT_EQ(loaded.info.created_by, std::string("shaftwatch ") + SHAFTWATCH_VERSION);
}

TEST(VolumeFile, EmptyVolume) {
  const TsdVolume v(plain());
  const std::string file = bytesOf(v);
  EXPECT_EQ(file.size(), 16u + headerLength(file) + 12u);
  const LoadedVolume loaded = parse(file);
  EXPECT_EQ(loaded.volume.blockCount(), 0u);
  EXPECT_TRUE(loaded.volume.identical(v));
  EXPECT_EQ(bytesOf(loaded.volume, loaded.info), file);
}

TEST(VolumeFile, NegativeAndExtremeBlockIndices) {
  const std::vector<BlockIndex> blocks = {{-1, -1, -1},
                                          {-kBlockIndexLimit, 0, 5},
                                          {kBlockIndexLimit - 1, -kBlockIndexLimit, -3},
                                          {0, kBlockIndexLimit - 1, kBlockIndexLimit - 1}};
  const TsdVolume v = makeVolume(plain(), blocks);
  const LoadedVolume loaded = parse(bytesOf(v));
  EXPECT_TRUE(loaded.volume.identical(v));
  for (const BlockIndex& b : blocks)
    EXPECT_NE(loaded.volume.findSlot(b), TsdVolume::kNoSlot);
  EXPECT_EQ(loaded.volume.voxel({-1, -1, -1}), v.voxel({-1, -1, -1}));
}

TEST(VolumeFile, UtmOriginKeptExactly) {
  const Eigen::Vector3d hint(4'500'123.4567, 5'712'345.6789, -812.3456);
  const TsdVolume v = makeVolume(plain(), someBlocks(3), 5, hint);
  const LoadedVolume loaded = parse(bytesOf(v));
  const Eigen::Vector3d& a = v.origin();
  const Eigen::Vector3d& b = loaded.volume.origin();
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * 3), 0)
      << a.transpose() << " vs " << b.transpose();
  EXPECT_NEAR(b.x(), 4'500'123.46, 1e-6);  // on the 2 cm lattice
  EXPECT_TRUE(loaded.volume.identical(v));
}

TEST(VolumeFile, SameContentGivesSameBytes) {
  std::vector<BlockIndex> blocks = someBlocks(30);
  const TsdVolume a = makeVolume(plain(), blocks, 9);
  // The same voxels, the blocks allocated in reverse order.
  TsdVolume b(plain());
  for (auto it = blocks.rbegin(); it != blocks.rend(); ++it)
    b.block(b.allocate(*it)) = a.block(a.findSlot(*it));
  ASSERT_TRUE(a.identical(b));
  EXPECT_EQ(bytesOf(a), bytesOf(b));
  // One voxel differs: the bytes differ.
  b.block(b.findSlot(blocks[4]))[100].weight ^= 1;
  EXPECT_NE(bytesOf(a), bytesOf(b));
}

TEST(VolumeFile, LayoutIsTheDocumentedOne) {
  const TsdVolume v =
      makeVolume(plain(), {{2, 0, 0}, {-1, 3, 0}, {0, 0, -1}}, 4, Eigen::Vector3d(1, 2, -3));
  const std::string file = bytesOf(v);
  EXPECT_EQ(file.substr(0, 8), "SWTSDVOL");
  EXPECT_EQ(get<std::uint32_t>(file, 8), 1u);
  EXPECT_EQ(blocksStart(file) % 8, 0u);  // the header is padded
  const json h = json::parse(file.substr(16, headerLength(file)));
  EXPECT_EQ(h["format"], "shaftwatch-volume");
  EXPECT_EQ(h["version"], 1);
  EXPECT_EQ(h["voxel_size_m"], 0.02);
  EXPECT_EQ(h["truncation_m"], 0.06);
  EXPECT_EQ(h["free_space_m"], 0.1);
  EXPECT_EQ(h["max_weight"], 32);
  EXPECT_EQ(h["color"], false);
  EXPECT_EQ(h["origin"], json::array({1.0, 2.0, -3.0}));
  EXPECT_EQ(h["block_side"], 8);
  EXPECT_EQ(h["block_count"], 3);
  EXPECT_TRUE(h["conventions"]["tsd"].is_string());
  EXPECT_EQ(file.substr(16, 64).find("\"format\": \"shaftwatch-volume\""), 4u);  // first key
  // Blocks ascending by (bz, by, bx): (0,0,-1), (2,0,0), (-1,3,0).
  const std::size_t at = blocksStart(file);
  EXPECT_EQ(get<std::int32_t>(file, at + 8), -1);
  EXPECT_EQ(get<std::int32_t>(file, at + 2060), 2);
  EXPECT_EQ(get<std::int32_t>(file, at + 2 * 2060), -1);
  EXPECT_EQ(get<std::int32_t>(file, at + 2 * 2060 + 4), 3);
  // Voxel 9 of block (2, 0, 0) is (i, j, k) = (17, 1, 0): x fastest.
  const Voxel x = v.voxel({17, 1, 0});
  EXPECT_EQ(get<std::int16_t>(file, at + 2060 + 12 + 4 * 9), x.tsd_q);
  EXPECT_EQ(get<std::uint16_t>(file, at + 2060 + 12 + 4 * 9 + 2), x.weight);
  // Trailer: the block count again, then the CRC-32C of every byte before the CRC.
  EXPECT_EQ(get<std::uint64_t>(file, file.size() - 12), 3u);
  EXPECT_EQ(get<std::uint32_t>(file, file.size() - 4),
            crc32c(test::asBytes(file).first(file.size() - 4)));
}

TEST(VolumeFile, ExtraKeysAreKept) {
  VolumeInfo info;
  info.extra["campaign"] = {{"name", "May survey"}, {"frames", 412}};
  info.extra["note"] = "reference";
  const TsdVolume v = makeVolume(plain(), someBlocks(2));
  const std::string file = bytesOf(v, info);
  const LoadedVolume loaded = parse(file);
  EXPECT_EQ(loaded.info.extra, info.extra);
  EXPECT_FALSE(loaded.info.extra.contains("conventions"));
  EXPECT_EQ(bytesOf(loaded.volume, loaded.info), file);
  // A key of the format itself cannot be smuggled in through extra.
  info.extra["block_count"] = 7;
  EXPECT_THROW(bytesOf(v, info), std::invalid_argument);
}

TEST(VolumeFile, ReaderAcceptsAnyBlockOrderAndUnpaddedHeader) {
  const TsdVolume v = makeVolume(plain(), someBlocks(3));
  std::string file = bytesOf(v);
  // Swap records 0 and 2 and rewrite the header compactly (no padding, other key order).
  const std::size_t at = blocksStart(file);
  std::string r0 = file.substr(at, 2060), r2 = file.substr(at + 2 * 2060, 2060);
  file.replace(at, 2060, r2);
  file.replace(at + 2 * 2060, 2060, r0);
  file = editHeader(file, [](json&) {});
  EXPECT_NE(blocksStart(file) % 8, 0u);
  EXPECT_TRUE(parse(file).volume.identical(v));
}

// ---- damage ----------------------------------------------------------------------------------

class VolumeFileDamage : public ::testing::Test {
 protected:
  const TsdVolume volume_ = makeVolume(plain(), {{0, 0, 0}, {1, 0, 0}, {-1, 2, 3}});
  const std::string good_ = bytesOf(volume_);
  std::size_t record(int i) const {
    return blocksStart(good_) + 2060 * static_cast<std::size_t>(i);
  }
};

TEST_F(VolumeFileDamage, BadMagic) {
  std::string f = good_;
  f[3] = 'X';
  expectRefused(f, "byte 0: not a ShaftWatch volume file");
  expectRefused("ply\nformat ascii 1.0\n", "byte 0: not a ShaftWatch volume file");
  expectRefused("", "byte 0: truncated: expected at least 28 bytes, file has 0");
}

TEST_F(VolumeFileDamage, UnsupportedVersion) {
  std::string f = good_;
  put<std::uint32_t>(f, 8, 3);
  expectRefused(
      f, "byte 8: written by a newer ShaftWatch (format version 3; this build reads up to 2)");
  // A version 1 file whose preamble says 2: the header disagrees.
  put<std::uint32_t>(f, 8, 2);
  expectRefused(f, "version: must be 2, the format version in the binary preamble, not 1");
  put<std::uint32_t>(f, 8, 0);
  expectRefused(f, "byte 8: unsupported format version 0");
}

TEST_F(VolumeFileDamage, HeaderLengthBeyondTheFile) {
  std::string f = good_;
  put<std::uint32_t>(f, 12, 4'000'000'000u);
  expectRefused(f,
                "byte 12: truncated: expected at least 4000000028 bytes for the "
                "4000000000-byte header and the trailer, file has " +
                    std::to_string(f.size()));
}

TEST_F(VolumeFileDamage, MalformedJson) {
  std::string f = good_;
  const std::size_t brace = f.find('}', 16);
  f[brace - 1] = '#';
  try {
    (void)parse(f);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("header: not valid JSON: parse error"), std::string::npos)
        << e.what();
    ASSERT_TRUE(e.where().byte_offset.has_value());
    EXPECT_GE(*e.where().byte_offset, 16u);  // counted from the start of the file
    EXPECT_LT(*e.where().byte_offset, blocksStart(f));
  }
  expectRefused(editHeader(good_,
                           [](json& h) {
                             h = json::array({1, 2});
                           }),
                "byte 16: the header must be a JSON object, not array");
  // Nesting is bounded (writing JSON recurses).
  json deep = 1;
  for (int i = 0; i < 40; ++i)
    deep = json::array({deep});
  expectRefused(editHeader(good_, [&](json& h) { h["deep"] = deep; }),
                "byte 16: the header nests deeper than 32 levels");
  json fine = 1;
  for (int i = 0; i < 30; ++i)
    fine = json::array({fine});
  EXPECT_EQ(parse(editHeader(good_, [&](json& h) { h["deep"] = fine; })).info.extra["deep"], fine);
}

TEST_F(VolumeFileDamage, MissingOrWrongTypedKeys) {
  for (const char* key : {"format", "version", "voxel_size_m", "truncation_m", "free_space_m",
                          "max_weight", "color", "origin", "block_side", "block_count"})
    expectRefused(editHeader(good_, [&](json& h) { h.erase(key); }),
                  std::string(key) + ": missing key \"" + key + "\"");
  auto with = [&](const char* key, json value) {
    return editHeader(good_, [&](json& h) { h[key] = value; });
  };
  expectRefused(with("format", "shaftwatch-campaign"),
                "format: must be \"shaftwatch-volume\", not \"shaftwatch-campaign\"");
  expectRefused(with("version", 2), "version: must be 1, the format version in the binary");
  expectRefused(with("voxel_size_m", "0.02"), "voxel_size_m: must be a number, not string");
  expectRefused(with("color", "yes"), "color: must be true or false, not \"yes\"");
  expectRefused(with("max_weight", 32.5), "max_weight: must be an integer");
  expectRefused(with("origin", json::array({1, 2})), "origin: must be an array of 3 numbers");
  expectRefused(with("origin", json::array({1, "2", 3})), "origin[1]: must be a number");
  expectRefused(with("block_side", 16),
                "block_side: must be 8 (voxels along a block edge), not 16");
  expectRefused(with("block_count", -3), "block_count: must be a non-negative integer");
  expectRefused(with("block_count", 3.0), "block_count: must be a non-negative integer");
  expectRefused(with("source", 5), "source: must be a string, not number");
}

TEST_F(VolumeFileDamage, OutOfRangeParameters) {
  auto with = [&](const char* key, json value) {
    return editHeader(good_, [&](json& h) { h[key] = value; });
  };
  expectRefused(with("voxel_size_m", -0.02), "voxel_size_m: voxel size must be between");
  expectRefused(with("voxel_size_m", 20), "voxel_size_m: voxel size must be between");
  expectRefused(with("truncation_m", 0.01), "truncation_m: truncation must be at least one voxel");
  expectRefused(with("free_space_m", 0.03),
                "free_space_m: free-space band must be at least the truncation");
  expectRefused(with("max_weight", 0), "max_weight: maximum weight must be between 1 and 65535");
  expectRefused(with("max_weight", 70000),
                "max_weight: maximum weight must be between 1 and 65535, got 70000");
  expectRefused(with("max_weight", -5),
                "max_weight: maximum weight must be between 1 and 65535, got -5");
  expectRefused(with("origin", json::array({0.013, 0, 0})),
                "origin: must be a whole multiple of voxel_size_m");
  expectRefused(with("origin", json::array({1e308, 0, 0})),
                "origin: must be a whole multiple of voxel_size_m");
  // Weights above the declared cap are in the blocks, and the cap is checked there.
  expectRefused(with("max_weight", 5), "weight ");
}

TEST_F(VolumeFileDamage, BlockCountInconsistentWithFileSize) {
  const std::size_t size = good_.size();
  const std::size_t fixed = 16 + headerLength(good_) + 12;
  // editHeader rewrites the header, so recompute the sizes from its output.
  std::string more = editHeader(good_, [](json& h) { h["block_count"] = 1000; });
  expectRefused(more, "truncated: expected " +
                          std::to_string(more.size() - 3 * 2060 + 1000 * 2060) +
                          " bytes, file has " + std::to_string(more.size()));
  std::string fewer = editHeader(good_, [](json& h) { h["block_count"] = 1; });
  expectRefused(fewer, "expected " + std::to_string(fewer.size() - 2 * 2060) +
                           " bytes for 1 blocks, file has " + std::to_string(fewer.size()) +
                           " (data after the trailer)");
  expectRefused(editHeader(good_, [](json& h) { h["block_count"] = 1ull << 62; }),
                "block_count: 4611686018427387904 blocks cannot fit in any file");
  // The trailer repeats the count.
  std::string f = good_;
  put<std::uint64_t>(f, size - 12, 2);
  patchChecksum(f);
  expectRefused(f, "byte " + std::to_string(size - 12) +
                       ": the trailer's block count 2 differs from the header's block_count 3");
  EXPECT_EQ(fixed + 3 * 2060, size);
}

TEST_F(VolumeFileDamage, DuplicateBlockIndex) {
  std::string f = good_;
  f.replace(record(2), 12, good_.substr(record(0), 12));
  patchChecksum(f);
  // Records are sorted: (0,0,0), (1,0,0), then (-1,2,3), now a second (0,0,0).
  expectRefused(f, "byte " + std::to_string(record(2)) + ": duplicate block index (0, 0, 0)");
}

TEST_F(VolumeFileDamage, BlockIndexOutsideTheLimit) {
  std::string f = good_;
  put<std::int32_t>(f, record(1) + 4, kBlockIndexLimit);
  patchChecksum(f);
  expectRefused(f, "byte " + std::to_string(record(1)) +
                       ": block index (1, 1048576, 0) outside the volume's range (each "
                       "coordinate from -1048576 to 1048575)");
  put<std::int32_t>(f, record(1) + 4, -kBlockIndexLimit - 1);
  patchChecksum(f);
  expectRefused(f, "block index (1, -1048577, 0) outside the volume's range");
}

TEST_F(VolumeFileDamage, TsdOutsideTheQuantisedRange) {
  std::string f = good_;
  const std::size_t at = record(1) + 12 + 4 * 77;
  put<std::int16_t>(f, at, -32768);
  patchChecksum(f);
  expectRefused(f, "byte " + std::to_string(at) +
                       ": block (1, 0, 0), voxel 77: tsd_q -32768 is outside [-32767, 32767]");
}

TEST_F(VolumeFileDamage, WeightAboveTheMaximum) {
  std::string f = good_;
  const std::size_t at = record(2) + 12 + 4 * 511 + 2;
  put<std::uint16_t>(f, at, 33);
  patchChecksum(f);
  expectRefused(f, "byte " + std::to_string(at) +
                       ": block (-1, 2, 3), voxel 511: weight 33 exceeds max_weight 32");
  put<std::uint16_t>(f, at, 32);  // the cap itself is fine
  patchChecksum(f);
  EXPECT_NO_THROW(parse(f));
}

TEST_F(VolumeFileDamage, ChecksumMismatch) {
  std::string f = good_;
  f[record(1) + 100] ^= 0x10;
  expectRefused(
      f, "byte " + std::to_string(f.size() - 4) + ": checksum mismatch: the file is damaged");
  // Damage that also looks like a bad voxel is reported as damage.
  f = good_;
  put<std::int16_t>(f, record(0) + 12, -32768);
  expectRefused(f, "checksum mismatch: the file is damaged");
}

TEST_F(VolumeFileDamage, Truncated) {
  expectRefused(good_.substr(0, good_.size() - 1),
                "truncated: expected " + std::to_string(good_.size()) + " bytes, file has " +
                    std::to_string(good_.size() - 1));
}

TEST_F(VolumeFileDamage, EverySingleByteFlipIsRejected) {
  // The CRC covers every byte before it, so no single damaged byte can pass, not even one in
  // the JSON whitespace.
  const std::string small = bytesOf(makeVolume(coloured(), {{0, 0, 0}}));
  ASSERT_LT(small.size(), 5000u);
  std::size_t rejected = 0;
  for (const unsigned char mask : {0x01, 0x80, 0xff}) {
    for (std::size_t i = 0; i < small.size(); ++i) {
      std::string f = small;
      f[i] = static_cast<char>(static_cast<unsigned char>(f[i]) ^ mask);
      try {
        (void)parse(f);
        ADD_FAILURE() << "flip " << int{mask} << " at byte " << i << " accepted";
      } catch (const InputError&) {
        ++rejected;
      }
    }
  }
  EXPECT_EQ(rejected, 3 * small.size());
}

TEST_F(VolumeFileDamage, FlipsBehindAValidChecksumNeverCrash) {
  // With the CRC patched, damage reaches the structural and voxel checks. It may be accepted
  // only between the preamble and the trailer, where some changes leave a valid file: JSON
  // text, voxel payload, colour, or a block index that moves a block.
  const std::string small = bytesOf(makeVolume(coloured(), {{0, 0, 0}, {0, 0, 1}}));
  std::size_t rejected = 0, accepted = 0;
  for (const unsigned char mask : {0x01, 0x80, 0xff}) {
    for (std::size_t i = 0; i + 4 < small.size(); ++i) {
      std::string f = small;
      f[i] = static_cast<char>(static_cast<unsigned char>(f[i]) ^ mask);
      patchChecksum(f);
      try {
        (void)parse(f);
        ++accepted;
        EXPECT_TRUE(i >= 16 && i < small.size() - 12) << "flip " << int{mask} << " at byte " << i;
      } catch (const InputError&) {
        ++rejected;
      }
    }
  }
  // Every flip in the preamble and in the trailer's count is refused.
  EXPECT_GE(rejected, 3u * (16 + 8));
  EXPECT_GT(accepted, 0u);
}

TEST_F(VolumeFileDamage, EveryTruncationIsRejected) {
  const std::string small = bytesOf(makeVolume(plain(), {{0, 0, 0}, {3, 3, 3}}));
  for (std::size_t cut = 0; cut < small.size(); ++cut) {
    try {
      (void)parse(small.substr(0, cut));
      ADD_FAILURE() << "cut at " << cut << " accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      ASSERT_NE(what.find("truncated: expected "), std::string::npos) << cut << ": " << what;
      ASSERT_NE(what.find("file has " + std::to_string(cut)), std::string::npos) << what;
    }
  }
}

// ---- files on disk ---------------------------------------------------------------------------

// Asks to cancel once `after` updates have been seen; records the stages.
class CancelAfter : public Progress {
 public:
  explicit CancelAfter(int after) : after_(after) {}
  void update(std::string_view stage, double fraction) override {
    ++updates_;
    last_stage_ = stage;
    last_fraction_ = fraction;
  }
  bool isCancelRequested() const override { return after_ >= 0 && updates_ >= after_; }
  int updates_ = 0;
  std::string last_stage_;
  double last_fraction_ = -1;

 private:
  int after_;
};

TEST(VolumeFileOnDisk, SaveAndLoad) {
  test::TempDir tmp;
  const TsdVolume v = makeVolume(coloured(), someBlocks(2500), 2);
  VolumeInfo info;
  info.source = "sim/reference";
  CancelAfter progress(-1);
  saveVolume(tmp / "ref.swvol", v, info, progress);
  EXPECT_EQ(progress.last_stage_, "writing volume");
  EXPECT_EQ(progress.last_fraction_, 1.0);
  EXPECT_EQ(test::readFile(tmp / "ref.swvol"), bytesOf(v, info));
  CancelAfter reading(-1);
  const LoadedVolume loaded = loadVolume(tmp / "ref.swvol", reading);
  EXPECT_TRUE(loaded.volume.identical(v));
  EXPECT_EQ(loaded.info.source, "sim/reference");
  EXPECT_EQ(reading.last_stage_, "reading volume");
  EXPECT_EQ(reading.last_fraction_, 1.0);
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path()), fs::directory_iterator()), 1);
}

TEST(VolumeFileOnDisk, MessagesNameTheFile) {
  test::TempDir tmp;
  std::string f = bytesOf(makeVolume(plain(), someBlocks(2)));
  f.resize(f.size() - 100);
  test::writeFile(tmp / "cut.swvol", f);
  try {
    (void)loadVolume(tmp / "cut.swvol");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (tmp / "cut.swvol").string());
    EXPECT_NE(std::string(e.what()).find((tmp / "cut.swvol").string() + ": byte " +
                                         std::to_string(f.size()) + ": truncated: expected " +
                                         std::to_string(f.size() + 100)),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(loadVolume(tmp / "missing.swvol"), InputError);
}

TEST(VolumeFileOnDisk, FailedSaveKeepsThePreviousFile) {
  test::TempDir tmp;
  const fs::path path = tmp / "v.swvol";
  const TsdVolume good = makeVolume(plain(), someBlocks(5));
  saveVolume(path, good);
  const std::string before = test::readFile(path);

  // Cancelled in the middle of a 3000-block write (checked every 1024 blocks).
  const TsdVolume big = makeVolume(plain(), someBlocks(3000), 8);
  CancelAfter cancel(2);
  EXPECT_THROW(saveVolume(path, big, {}, cancel), Cancelled);
  EXPECT_GE(cancel.updates_, 2);
  // Metadata that cannot be written.
  VolumeInfo bad;
  bad.extra["origin"] = "elsewhere";
  EXPECT_THROW(saveVolume(path, big, bad), std::invalid_argument);
  bad.extra = json::array();
  EXPECT_THROW(saveVolume(path, big, bad), std::invalid_argument);
  // A directory that cannot hold the file.
  test::writeFile(tmp / "plain-file", "x");
  EXPECT_ANY_THROW(saveVolume(tmp / "plain-file" / "v.swvol", big));

  EXPECT_EQ(test::readFile(path), before);
  EXPECT_TRUE(loadVolume(path).volume.identical(good));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(tmp.path()))
    names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"plain-file", "v.swvol"}));  // no temporaries left
}

// The process's resident memory that maps files (RssFile, /proc/self/status), in bytes.
std::size_t residentFileBytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("RssFile:", 0) == 0) return std::stoull(line.substr(8)) * 1024;
  return 0;
}

// Records the largest RssFile seen at the reader's progress reports.
class ResidentFilePeak : public Progress {
 public:
  void update(std::string_view, double) override { peak = std::max(peak, residentFileBytes()); }
  std::size_t peak = 0;
};

TEST(VolumeFileOnDisk, LoadingGivesTheFilesPagesBackAsItReads) {
  // 100k blocks of 2060 bytes: a 206 MB file, three times the 64 MB the reader keeps at most.
  test::TempDir tmp;
  TsdVolume v(plain());
  for (int i = 0; i < 100000; ++i) {
    VoxelBlock& block = v.block(v.allocate({i % 50, (i / 50) % 40, i / 2000}));
    for (std::size_t k = 0; k < block.size(); ++k)
      block[k] = Voxel{static_cast<std::int16_t>(static_cast<int>(k) - i % 300), 3};
  }
  saveVolume(tmp / "big.swvol", v);
  const std::size_t file_bytes = fs::file_size(tmp / "big.swvol");
  ASSERT_GT(file_bytes, 190u << 20);
  const std::size_t before = residentFileBytes();
  ResidentFilePeak progress;
  const LoadedVolume loaded = loadVolume(tmp / "big.swvol", progress);
  EXPECT_TRUE(loaded.volume.identical(v));
  ASSERT_GT(progress.peak, 0u) << "no RssFile in /proc/self/status";
  // Before, the whole file stayed mapped in: the peak grew by the file's 206 MB.
  EXPECT_LT(progress.peak, before + (100u << 20)) << "file " << file_bytes << " bytes";
}

TEST(MappedFile, ReleasedAndPrefetchedBytesReadTheSame) {
  test::TempDir tmp;
  std::string bytes(3 * 4096 + 100, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<char>(i * 7 + i / 4096);
  test::writeFile(tmp / "f.bin", bytes);
  const MappedFile file(tmp / "f.bin");
  ASSERT_EQ(file.text(), bytes);
  file.release(0, bytes.size());
  EXPECT_EQ(file.text(), bytes);
  file.release(5, 4096 + 7);  // no whole page inside: nothing to give back
  file.release(bytes.size(), 0);
  file.release(0, bytes.size() * 2);
  EXPECT_EQ(file.text(), bytes);
  file.prefetch(100, 2 * 4096 + 1);
  file.prefetch(bytes.size(), bytes.size() + 4096);
  file.prefetch(0, bytes.size() * 2);
  EXPECT_EQ(file.text(), bytes);
}

TEST(VolumeFileOnDisk, FailingStreamThrows) {
  std::ostringstream out;
  out.setstate(std::ios::badbit);
  EXPECT_THROW(writeVolume(out, makeVolume(plain(), someBlocks(2))), std::runtime_error);
}

TEST(VolumeFileOnDisk, LooksLikeVolumeFile) {
  test::TempDir tmp;
  saveVolume(tmp / "a.bin", TsdVolume(plain()));
  EXPECT_TRUE(looksLikeVolumeFile(tmp / "a.bin"));
  test::writeFile(tmp / "b.swvol", "SWTSDVO");
  EXPECT_FALSE(looksLikeVolumeFile(tmp / "b.swvol"));
  test::writeFile(tmp / "c.ply", "ply\nformat ascii 1.0\n");
  EXPECT_FALSE(looksLikeVolumeFile(tmp / "c.ply"));
  test::writeFile(tmp / "d.swvol", "");
  EXPECT_FALSE(looksLikeVolumeFile(tmp / "d.swvol"));
  EXPECT_FALSE(looksLikeVolumeFile(tmp.path()));
  EXPECT_FALSE(looksLikeVolumeFile(tmp / "missing"));
}

}  // namespace
}  // namespace sw

namespace sw {
namespace {

// Format version 2: the free-space cells seen through (FreeSpace.h) travel with the volume.
TEST(VolumeFileFreeSpace, RoundTripsAsVersion2) {
  TsdVolume v = makeVolume(plain(), {{0, 0, 0}});
  v.freeSpace().brick({-1, 0, 2})[7] = FreeCell{3, 5};
  v.freeSpace().brick({4, -2, 0})[511] = FreeCell{255, 255};
  const std::string file = bytesOf(v);
  std::uint32_t version = 0;
  std::memcpy(&version, file.data() + 8, 4);
  EXPECT_EQ(version, 2u);
  const LoadedVolume back = parse(file);
  EXPECT_TRUE(back.volume.identical(v));
  EXPECT_EQ(back.volume.freeSpace().brickCount(), 2u);
  EXPECT_EQ(back.volume.freeSpace().cell({-8 + 7, 0, 16}), (FreeCell{3, 5}));
  EXPECT_TRUE(back.volume.freeSpace().seenFree(VoxelIndex{4 * (32 + 7), 4 * (-16 + 7), 4 * 7}));
  // Without free space the file is version 1, as before.
  std::memcpy(&version, bytesOf(makeVolume(plain(), {{0, 0, 0}})).data() + 8, 4);
  EXPECT_EQ(version, 1u);
}

TEST(VolumeFileFreeSpace, RefusesACellSeenThroughMoreOftenThanSeen) {
  TsdVolume v = makeVolume(plain(), {});
  v.freeSpace().brick({0, 0, 0})[3] = FreeCell{2, 1};
  try {
    parse(bytesOf(v));
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(test::contains(e.what(),
                               "free-space brick (0, 0, 0), cell 3: seen through in "
                               "more frames (2) than seen (1)"))
        << e.what();
  }
}

}  // namespace
}  // namespace sw
