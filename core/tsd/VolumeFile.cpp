#include "core/tsd/VolumeFile.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string_view>
#include <tuple>
#include <vector>

#include "core/io/ByteCursor.h"
#include "core/util/Checksum.h"
#include "core/util/Error.h"
#include "core/util/FileIO.h"
#include "core/util/JsonReader.h"

namespace sw {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr std::array<char, 8> kMagic = {'S', 'W', 'T', 'S', 'D', 'V', 'O', 'L'};
constexpr std::size_t kPreambleBytes = 16;  // magic, u32 format version, u32 header length
constexpr std::size_t kTrailerBytes = 12;   // u64 block count, u32 CRC-32C
constexpr std::size_t kIndexBytes = 12;     // int32 bx, by, bz
constexpr std::size_t kVoxelBytes = sizeof(VoxelBlock);
constexpr std::size_t kColorBytes = sizeof(ColorBlock);
// The in-memory blocks have the file's layout, so a little-endian host copies them whole.
static_assert(kVoxelBytes == 4 * kBlockVoxels && kColorBytes == 3 * kBlockVoxels);
static_assert(offsetof(Voxel, tsd_q) == 0 && offsetof(Voxel, weight) == 2);
constexpr bool kLittleHost = std::endian::native == std::endian::little;
constexpr const char* kFormatName = "shaftwatch-volume";
constexpr std::size_t kProgressBlocks = 1024;  // blocks between progress reports
constexpr int kMinTsd = -32767;                // tsd = -1; -32768 is not a valid tsd_q
// Version 2 adds the free-space bricks (FreeSpace.h) after the blocks; a volume without free
// space is still written as version 1, byte for byte as before.
constexpr std::size_t kFreeCellBytes = sizeof(FreeCell);
constexpr std::size_t kFreeBrickBytes = kIndexBytes + kFreeCellBytes * kFreeBrickCells;
static_assert(kFreeCellBytes == 2 && offsetof(FreeCell, through) == 0 &&
              offsetof(FreeCell, seen) == 1);

// The header keys of the format; every other top-level key is VolumeInfo::extra.
constexpr std::array<std::string_view, 15> kFormatKeys = {
    "format",      "version", "voxel_size_m", "truncation_m",     "free_space_m",
    "max_weight",  "color",   "origin",       "block_side",       "block_count",
    "conventions", "source",  "created_by",   "free_cell_voxels", "free_brick_count"};

bool isFormatKey(std::string_view key) {
  return std::find(kFormatKeys.begin(), kFormatKeys.end(), key) != kFormatKeys.end();
}

std::size_t recordBytes(bool color) {
  return kIndexBytes + kVoxelBytes + (color ? kColorBytes : 0);
}

// Built by appending: GCC 12 at -O3 reports a false -Wrestrict for "(" + std::string&&.
std::string blockName(const BlockIndex& b) {
  std::string out = "(";
  out += std::to_string(b.x);
  out += ", ";
  out += std::to_string(b.y);
  out += ", ";
  out += std::to_string(b.z);
  out += ')';
  return out;
}

// ---- writing ---------------------------------------------------------------------------------

// Written for people and other programs; a reader does not interpret them.
ordered_json conventions(bool free_space) {
  ordered_json c;
  c["tsd"] =
      "tsd = clamp(signed_distance / truncation_m, -1, 1), stored as int16 tsd_q = round(tsd * "
      "32767), so tsd = tsd_q / 32767; positive in front of the surface (free space), negative "
      "behind it; -32768 never occurs";
  c["weight"] =
      "uint16 count of observations, at most max_weight; 0 = never observed, which is "
      "not free space";
  c["voxel_centre"] =
      "voxel (i, j, k) is centred at origin + voxel_size_m * (i, j, k), world frame";
  c["block"] =
      "block (bx, by, bz) holds voxels i = 8 bx .. 8 bx + 7 (likewise j, k), stored with "
      "i fastest, then j, then k";
  c["color"] =
      "when color is true, 512 x (r, g, b) uint8 follow the voxels of each block, in the "
      "same order";
  c["world"] = "metres; z up; the shaft collar at z = 0; depth below the collar = -z";
  if (free_space)
    c["free_space"] =
        "free_brick_count records follow the blocks: int32 (bx, by, bz), then 512 cells of "
        "(uint8 through, uint8 seen), x fastest; cell (cx, cy, cz) = 8 b + offset spans voxels "
        "free_cell_voxels * c .. + free_cell_voxels - 1; seen = frames that measured all its "
        "corners, through = frames in which all lay a truncation in front of the surface";
  return c;
}

// The JSON header, padded with spaces so that the block records start at a multiple of 8 bytes.
std::string headerText(const TsdVolume& volume, const VolumeInfo& info) {
  if (!info.extra.is_object())
    throw std::invalid_argument("VolumeInfo::extra must be a JSON object");
  for (const auto& item : info.extra.items())
    if (isFormatKey(item.key()))
      throw std::invalid_argument("VolumeInfo::extra must not hold the format's own key \"" +
                                  item.key() + "\"");
  const VolumeConfig& c = volume.config();
  const Eigen::Vector3d& o = volume.origin();
  ordered_json h;
  h["format"] = kFormatName;
  const bool free_space = !volume.freeSpace().empty();
  h["version"] = free_space ? 2u : 1u;
  h["voxel_size_m"] = c.voxel_size_m;
  h["truncation_m"] = c.truncation_m;
  h["free_space_m"] = c.free_space_m;
  h["max_weight"] = c.max_weight;
  h["color"] = c.color;
  // nlohmann writes the shortest decimal that parses back to the same double: bit-exact.
  h["origin"] = {o.x(), o.y(), o.z()};
  h["block_side"] = kBlockSide;
  h["block_count"] = volume.blockCount();
  if (free_space) {
    h["free_cell_voxels"] = kFreeCellVoxels;
    h["free_brick_count"] = volume.freeSpace().brickCount();
  }
  h["conventions"] = conventions(free_space);
  h["source"] = info.source;
  h["created_by"] =
      info.created_by.empty() ? std::string("shaftwatch ") + SHAFTWATCH_VERSION : info.created_by;
  for (const auto& item : info.extra.items())
    h[item.key()] = ordered_json(item.value());
  // A source path that is not UTF-8 gets U+FFFD rather than failing the save.
  std::string text = h.dump(2, ' ', false, json::error_handler_t::replace);
  text += '\n';
  while ((kPreambleBytes + text.size()) % 8 != 0)
    text += ' ';
  if (text.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("volume header above 4 GB (VolumeInfo::extra too large)");
  return text;
}

// Buffers the output, keeps the running CRC, and hands the stream large writes.
class Sink {
 public:
  explicit Sink(std::ostream& out) : out_(out) { buffer_.reserve(kCapacity); }

  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::byte*>(p);
    buffer_.insert(buffer_.end(), b, b + n);
    if (buffer_.size() >= kCapacity) flush();
  }
  template <typename T>
  void little(T v) {
    if constexpr (!kLittleHost) v = ByteCursor::byteswapValue(v);
    bytes(&v, sizeof v);
  }
  // Flushes and appends the CRC of everything written so far.
  void finish() {
    flush();
    little(crc_);
    flush();
  }

 private:
  static constexpr std::size_t kCapacity = std::size_t{256} << 10;  // large writes, little memory

  void flush() {
    crc_ = crc32c(buffer_, crc_);
    out_.write(reinterpret_cast<const char*>(buffer_.data()),
               static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
    if (!out_) throw std::runtime_error("writing the volume failed (disk full?)");
  }

  std::ostream& out_;
  std::vector<std::byte> buffer_;
  std::uint32_t crc_ = 0;
};

// ---- reading ---------------------------------------------------------------------------------

struct Header {
  VolumeConfig config;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::uint64_t block_count = 0;
  std::uint64_t free_brick_count = 0;  // version 2
  VolumeInfo info;
};

// VolumeConfig::validate names the parameter in words; the file names it by key.
std::string keyOfConfigProblem(const std::string& message) {
  constexpr std::array<std::pair<std::string_view, const char*>, 4> prefixes = {{
      {"voxel size", "voxel_size_m"},
      {"truncation", "truncation_m"},
      {"free-space", "free_space_m"},
      {"maximum weight", "max_weight"},
  }};
  for (const auto& [prefix, key] : prefixes)
    if (message.starts_with(prefix)) return key;
  return "voxel_size_m";
}

// Deeper nesting than any header of ours needs is refused: copying and writing JSON recurse, so
// a file of nested brackets could otherwise exhaust the stack when it is saved again.
constexpr int kMaxHeaderDepth = 32;

bool nestedTooDeep(const json& root) {
  std::vector<std::pair<const json*, int>> todo = {{&root, 1}};
  while (!todo.empty()) {
    const auto [node, depth] = todo.back();
    todo.pop_back();
    if (!node->is_structured()) continue;
    if (depth > kMaxHeaderDepth) return true;
    for (const json& child : *node)
      todo.emplace_back(&child, depth + 1);
  }
  return false;
}

Header parseHeader(std::string_view text, std::size_t text_offset, std::uint32_t file_version,
                   const std::string& name) {
  json h;
  try {
    h = parseJson(text, name);
  } catch (const InputError& e) {
    // parseJson counts from the start of the text; the message should count from the file's.
    const std::uint64_t at = e.where().byte_offset.value_or(1);
    throw InputError(name, InputLocation::atByte(text_offset + (at > 0 ? at - 1 : 0)),
                     "header: " + e.problem());
  }
  if (!h.is_object())
    throw InputError(name, InputLocation::atByte(text_offset),
                     std::string("the header must be a JSON object, not ") + h.type_name());
  if (nestedTooDeep(h))
    throw InputError(name, InputLocation::atByte(text_offset),
                     "the header nests deeper than " + std::to_string(kMaxHeaderDepth) + " levels");
  const JsonReader r(name);
  auto key = [&](const char* k) -> const json& { return r.member(h, k, k); };

  if (const std::string f = r.string(key("format"), "format"); f != kFormatName)
    r.fail("format", std::string("must be \"") + kFormatName + "\", not " + quotedToken(f));
  const json& version = key("version");
  if (!version.is_number_integer() || version != file_version)
    r.fail("version", "must be " + std::to_string(file_version) +
                          ", the format version in the binary preamble, not " + version.dump());

  Header out;
  VolumeConfig& c = out.config;
  c.voxel_size_m = r.number(key("voxel_size_m"), "voxel_size_m");
  c.truncation_m = r.number(key("truncation_m"), "truncation_m");
  c.free_space_m = r.number(key("free_space_m"), "free_space_m");
  const json& max_weight = key("max_weight");
  if (!max_weight.is_number_integer()) r.fail("max_weight", "must be an integer");
  // Checked before the narrowing to int; the wording is VolumeConfig::validate's.
  const bool weight_ok = max_weight.is_number_unsigned() ? max_weight.get<std::uint64_t>() <= 65535
                                                         : max_weight.get<std::int64_t>() >= 1;
  if (!weight_ok)
    r.fail("max_weight", "maximum weight must be between 1 and 65535, got " + max_weight.dump());
  c.max_weight = max_weight.get<int>();
  const json& color = key("color");
  if (!color.is_boolean()) r.fail("color", "must be true or false, not " + color.dump());
  c.color = color.get<bool>();
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    r.fail(keyOfConfigProblem(e.what()), e.what());
  }

  out.origin = r.vec3(key("origin"), "origin");
  // TsdVolume keeps its origin on the voxel lattice; refuse rather than move the data.
  const Eigen::Vector3d on_lattice =
      (out.origin / c.voxel_size_m).array().round().matrix() * c.voxel_size_m;
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(on_lattice[i] - out.origin[i]) <= 1e-6 * c.voxel_size_m))
      r.fail("origin", "must be a whole multiple of voxel_size_m in each coordinate");

  const json& side = key("block_side");
  if (!side.is_number_integer() || side != kBlockSide)
    r.fail("block_side", "must be " + std::to_string(kBlockSide) +
                             " (voxels along a block edge), not " + side.dump());
  const json& count = key("block_count");
  if (!count.is_number_unsigned()) r.fail("block_count", "must be a non-negative integer");
  out.block_count = count.get<std::uint64_t>();
  if (file_version >= 2) {
    const json& cell = key("free_cell_voxels");
    if (!cell.is_number_integer() || cell != kFreeCellVoxels)
      r.fail("free_cell_voxels", "must be " + std::to_string(kFreeCellVoxels) +
                                     " (voxels along a free-space cell edge), not " + cell.dump());
    const json& bricks = key("free_brick_count");
    if (!bricks.is_number_unsigned()) r.fail("free_brick_count", "must be a non-negative integer");
    out.free_brick_count = bricks.get<std::uint64_t>();
  } else {
    for (const char* k : {"free_cell_voxels", "free_brick_count"})
      if (h.contains(k)) r.fail(k, "is a format version 2 key, but the file is version 1");
  }

  out.info.source = r.optionalString(h, "source", "");
  out.info.created_by = r.optionalString(h, "created_by", "");
  for (const auto& item : h.items())
    if (!isFormatKey(item.key())) out.info.extra[item.key()] = item.value();
  return out;
}

// Copies the block record at byte `at` into the volume, checking it on the way.
void readBlock(std::span<const std::byte> bytes, std::size_t at, int max_weight, TsdVolume& volume,
               const std::string& name) {
  auto fail = [&](std::size_t where, const std::string& problem) {
    throw InputError(name, InputLocation::atByte(where), problem);
  };
  const std::byte* rec = bytes.data() + at;
  const BlockIndex b{loadLittle<std::int32_t>(rec), loadLittle<std::int32_t>(rec + 4),
                     loadLittle<std::int32_t>(rec + 8)};
  if (!inPackableRange(b))
    fail(at, "block index " + blockName(b) + " outside the volume's range (each " +
                 "coordinate from " + std::to_string(-kBlockIndexLimit) + " to " +
                 std::to_string(kBlockIndexLimit - 1) + ")");
  const std::size_t before = volume.blockCount();
  const std::uint32_t slot = volume.allocate(b);
  if (volume.blockCount() == before) fail(at, "duplicate block index " + blockName(b));

  const std::byte* voxels = rec + kIndexBytes;
  VoxelBlock& dst = volume.block(slot);
  if constexpr (kLittleHost) {
    std::memcpy(dst.data(), voxels, kVoxelBytes);
  } else {
    for (std::size_t i = 0; i < dst.size(); ++i)
      dst[i] = Voxel{loadLittle<std::int16_t>(voxels + 4 * i),
                     loadLittle<std::uint16_t>(voxels + 4 * i + 2)};
  }
  // One branch-free pass (it vectorises); the offending voxel is searched only on failure.
  int min_tsd = 0;
  int max_seen = 0;
  for (const Voxel& v : dst) {
    min_tsd = std::min<int>(min_tsd, v.tsd_q);
    max_seen = std::max<int>(max_seen, v.weight);
  }
  if (min_tsd < kMinTsd || max_seen > max_weight) {
    auto where = [&](std::size_t i) {
      return "block " + blockName(b) + ", voxel " + std::to_string(i) + ": ";
    };
    for (std::size_t i = 0; i < dst.size(); ++i) {
      if (dst[i].tsd_q < kMinTsd)
        fail(at + kIndexBytes + 4 * i,
             where(i) + "tsd_q " + std::to_string(dst[i].tsd_q) + " is outside [-32767, 32767]");
      if (dst[i].weight > max_weight)
        fail(at + kIndexBytes + 4 * i + 2, where(i) + "weight " + std::to_string(dst[i].weight) +
                                               " exceeds max_weight " + std::to_string(max_weight));
    }
  }
  if (ColorBlock* rgb = volume.color(slot); rgb != nullptr)
    std::memcpy(rgb->data(), voxels + kVoxelBytes, kColorBytes);
}

void readFreeBrick(std::span<const std::byte> bytes, std::size_t at, FreeSpaceMap& map,
                   const std::string& name) {
  const std::byte* rec = bytes.data() + at;
  const BlockIndex b{loadLittle<std::int32_t>(rec), loadLittle<std::int32_t>(rec + 4),
                     loadLittle<std::int32_t>(rec + 8)};
  if (!inPackableRange(b))
    throw InputError(name, InputLocation::atByte(at),
                     "free-space brick index " + blockName(b) + " outside the volume's range");
  if (map.findBrick(b) != nullptr)
    throw InputError(name, InputLocation::atByte(at),
                     "duplicate free-space brick index " + blockName(b));
  FreeBrick& brick = map.brick(b);
  const std::byte* cells = rec + kIndexBytes;
  for (std::size_t i = 0; i < brick.size(); ++i) {
    FreeCell c{static_cast<std::uint8_t>(cells[2 * i]),
               static_cast<std::uint8_t>(cells[2 * i + 1])};
    if (c.through > c.seen)
      throw InputError(name, InputLocation::atByte(at + kIndexBytes + 2 * i),
                       "free-space brick " + blockName(b) + ", cell " + std::to_string(i) +
                           ": seen through in more frames (" + std::to_string(c.through) +
                           ") than seen (" + std::to_string(c.seen) + ")");
    brick[i] = c;
  }
}

// How parse walks a large input, in windows of kWindowBytes: `ahead` is told of a window before
// it is read, `behind` when the reading is past it (MappedFile::prefetch and release, so that a
// mapped file neither faults page by page nor stays resident whole). Both may do nothing.
struct ReadWindows {
  std::function<void(std::size_t begin, std::size_t end)> ahead, behind;
};
constexpr std::size_t kWindowBytes = std::size_t{64} << 20;

// The CRC-32C of `bytes` (which start at byte `base` of the input), window by window.
std::uint32_t windowedChecksum(std::span<const std::byte> bytes, std::size_t base,
                               const ReadWindows& windows) {
  std::uint32_t crc = 0;
  for (std::size_t at = 0; at < bytes.size(); at += kWindowBytes) {
    const std::size_t n = std::min(kWindowBytes, bytes.size() - at);
    windows.ahead(base + at, base + at + n);
    crc = crc32c(bytes.subspan(at, n), crc);
    windows.behind(base + at, base + at + n);
  }
  return crc;
}

LoadedVolume parse(std::span<const std::byte> bytes, const std::string& name, Progress& progress,
                   const ReadWindows& windows) {
  const std::uint64_t size = bytes.size();
  auto fail = [&](std::uint64_t at, const std::string& problem) {
    throw InputError(name, InputLocation::atByte(at), problem);
  };
  const std::size_t magic_seen = std::min<std::size_t>(bytes.size(), kMagic.size());
  if (!std::equal(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(magic_seen),
                  reinterpret_cast<const std::byte*>(kMagic.data())))
    fail(0, "not a ShaftWatch volume file (it does not start with \"SWTSDVOL\")");
  if (size < kPreambleBytes + kTrailerBytes)
    fail(size, "truncated: expected at least " + std::to_string(kPreambleBytes + kTrailerBytes) +
                   " bytes, file has " + std::to_string(size));

  ByteCursor cur(bytes, name);
  cur.skip(kMagic.size(), "magic");
  const auto version = cur.read<std::uint32_t>("format version");
  if (version > kVolumeFormatVersion)
    fail(8, "written by a newer ShaftWatch (format version " + std::to_string(version) +
                "; this build reads up to " + std::to_string(kVolumeFormatVersion) + ")");
  if (version == 0) fail(8, "unsupported format version 0");
  const std::uint64_t header_bytes = cur.read<std::uint32_t>("header length");
  const std::uint64_t fixed_bytes = kPreambleBytes + header_bytes + kTrailerBytes;
  if (fixed_bytes > size)
    fail(12, "truncated: expected at least " + std::to_string(fixed_bytes) + " bytes for the " +
                 std::to_string(header_bytes) + "-byte header and the trailer, file has " +
                 std::to_string(size));
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()) + kPreambleBytes,
                              header_bytes);
  Header header = parseHeader(text, kPreambleBytes, version, name);

  // The declared count must match the file size exactly, before anything is allocated.
  const std::uint64_t record = recordBytes(header.config.color);
  const std::uint64_t n = header.block_count;
  const std::uint64_t m = header.free_brick_count;
  if (n > (std::numeric_limits<std::uint64_t>::max() - fixed_bytes) / record)
    throw InputError(name, InputLocation::atKey("block_count"),
                     std::to_string(n) + " blocks cannot fit in any file");
  if (m > (std::numeric_limits<std::uint64_t>::max() - fixed_bytes - n * record) / kFreeBrickBytes)
    throw InputError(name, InputLocation::atKey("free_brick_count"),
                     std::to_string(m) + " free-space bricks cannot fit in any file");
  const std::uint64_t expected = fixed_bytes + n * record + m * kFreeBrickBytes;
  if (expected > size)
    fail(size, "truncated: expected " + std::to_string(expected) + " bytes, file has " +
                   std::to_string(size));
  if (expected < size)
    fail(expected, "expected " + std::to_string(expected) + " bytes for " + std::to_string(n) +
                       " blocks" +
                       (m != 0 ? " and " + std::to_string(m) + " free-space bricks" : "") +
                       ", file has " + std::to_string(size) + " (data after the trailer)");
  cur.seek(size - kTrailerBytes, "trailer");
  const auto trailer_count = cur.read<std::uint64_t>("trailer block count");
  if (trailer_count != n)
    fail(size - kTrailerBytes, "the trailer's block count " + std::to_string(trailer_count) +
                                   " differs from the header's block_count " + std::to_string(n));
  // Checked before the blocks, so that damage is called damage rather than whatever the damaged
  // bytes look like, and nothing is allocated for a damaged file. (Hardware CRC-32C runs at
  // several GB/s: a second pass over the mapped file costs little beside the copy.)
  const auto stored_crc = cur.read<std::uint32_t>("checksum");
  if (windowedChecksum(bytes.first(size - 4), 0, windows) != stored_crc)
    fail(size - 4, "checksum mismatch: the file is damaged");

  LoadedVolume out{TsdVolume(header.config, header.origin), std::move(header.info)};
  const std::size_t blocks_at = kPreambleBytes + header_bytes;
  ProgressCounter counter(progress, "reading volume", n);
  std::size_t released = blocks_at;  // the bytes from here on have not been handed back
  windows.ahead(blocks_at, std::min<std::size_t>(size, blocks_at + kWindowBytes));
  auto passed = [&](std::size_t at) {
    if (at - released < kWindowBytes) return;
    windows.behind(released, at);
    windows.ahead(at, std::min<std::size_t>(size, at + kWindowBytes));
    released = at;
  };
  for (std::uint64_t i = 0; i < n; ++i) {
    readBlock(bytes, blocks_at + i * record, header.config.max_weight, out.volume, name);
    if ((i + 1) % kProgressBlocks == 0) {
      progress.checkCancel();
      counter.add(kProgressBlocks);
      passed(blocks_at + (i + 1) * record);
    }
  }
  counter.add(n % kProgressBlocks);
  const std::size_t bricks_at = blocks_at + n * record;
  for (std::uint64_t i = 0; i < m; ++i)
    readFreeBrick(bytes, bricks_at + i * kFreeBrickBytes, out.volume.freeSpace(), name);
  windows.behind(released, size);
  return out;
}

}  // namespace

void writeVolume(std::ostream& out, const TsdVolume& volume, const VolumeInfo& info,
                 Progress& progress) {
  const std::string header = headerText(volume, info);
  // Sorted block order: the same content always gives the same bytes, and layers are contiguous.
  std::vector<std::uint32_t> order(volume.blockCount());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const BlockIndex& p = volume.blockIndex(a);
    const BlockIndex& q = volume.blockIndex(b);
    return std::tie(p.z, p.y, p.x) < std::tie(q.z, q.y, q.x);
  });

  Sink sink(out);
  sink.bytes(kMagic.data(), kMagic.size());
  sink.little(volume.freeSpace().empty() ? std::uint32_t{1} : std::uint32_t{2});
  sink.little(static_cast<std::uint32_t>(header.size()));
  sink.bytes(header.data(), header.size());
  ProgressCounter counter(progress, "writing volume", order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::uint32_t slot = order[i];
    const BlockIndex b = volume.blockIndex(slot);
    sink.little(b.x);
    sink.little(b.y);
    sink.little(b.z);
    const VoxelBlock& voxels = volume.block(slot);
    if constexpr (kLittleHost) {
      sink.bytes(voxels.data(), kVoxelBytes);
    } else {
      for (const Voxel& v : voxels) {
        sink.little(v.tsd_q);
        sink.little(v.weight);
      }
    }
    if (const ColorBlock* rgb = volume.color(slot); rgb != nullptr)
      sink.bytes(rgb->data(), kColorBytes);
    if ((i + 1) % kProgressBlocks == 0) {
      progress.checkCancel();
      counter.add(kProgressBlocks);
    }
  }
  counter.add(order.size() % kProgressBlocks);
  const FreeSpaceMap& free_space = volume.freeSpace();
  for (const BlockIndex& b : free_space.sortedBrickIndices()) {
    sink.little(b.x);
    sink.little(b.y);
    sink.little(b.z);
    sink.bytes(free_space.findBrick(b)->data(), kFreeCellBytes * kFreeBrickCells);
  }
  sink.little(static_cast<std::uint64_t>(order.size()));
  sink.finish();
}

void saveVolume(const std::filesystem::path& path, const TsdVolume& volume, const VolumeInfo& info,
                Progress& progress) {
  (void)headerText(volume, info);  // refuse bad metadata before touching the disk
  writeFileAtomically(path, [&](std::ostream& out) { writeVolume(out, volume, info, progress); });
}

LoadedVolume loadVolume(const std::filesystem::path& path, Progress& progress) {
  const MappedFile file(path);
  // The blocks are copied out of the file: its pages are given back as the reading passes them,
  // so that loading holds the volume and a few tens of megabytes of the file, not both whole.
  const ReadWindows windows{[&](std::size_t begin, std::size_t end) { file.prefetch(begin, end); },
                            [&](std::size_t begin, std::size_t end) { file.release(begin, end); }};
  return parse(file.bytes(), displayName(path), progress, windows);
}

LoadedVolume parseVolume(std::span<const std::byte> bytes, const std::string& name) {
  const auto nothing = [](std::size_t, std::size_t) {};
  return parse(bytes, name, NullProgress::instance(), ReadWindows{nothing, nothing});
}

bool looksLikeVolumeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<char, 8> head{};
  if (!in.read(head.data(), head.size())) return false;
  return head == kMagic;
}

}  // namespace sw
