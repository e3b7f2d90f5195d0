#include "core/util/Checksum.h"

#include <array>
#include <cstring>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <nmmintrin.h>
#define SHAFTWATCH_CRC32C_SSE42 1
#endif

namespace sw {
namespace {

constexpr std::uint32_t kPolynomial = 0x82F63B78u;  // 0x1EDC6F41 bit-reversed

// kTables[0] is the classic byte-at-a-time table. kTables[k][b] is the CRC of byte b followed by
// k zero bytes, which lets the slicing loop fold eight bytes with eight independent lookups.
constexpr std::array<std::array<std::uint32_t, 256>, 8> makeTables() {
  std::array<std::array<std::uint32_t, 256>, 8> t{};
  for (std::uint32_t b = 0; b < 256; ++b) {
    std::uint32_t c = b;
    for (int bit = 0; bit < 8; ++bit)
      c = (c & 1u) != 0 ? (c >> 1) ^ kPolynomial : c >> 1;
    t[0][b] = c;
  }
  for (std::size_t k = 1; k < 8; ++k)
    for (std::size_t b = 0; b < 256; ++b)
      t[k][b] = (t[k - 1][b] >> 8) ^ t[0][t[k - 1][b] & 0xffu];
  return t;
}
constexpr auto kTables = makeTables();

// Four bytes as a little-endian word, whatever the host's byte order (one load on x86).
inline std::uint32_t word(const std::byte* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

// `state` is the register value (already inverted), as in both loops below.
std::uint32_t slicingBy8(const std::byte* p, std::size_t n, std::uint32_t state) {
  const auto& t = kTables;
  for (; n >= 8; n -= 8, p += 8) {
    const std::uint32_t lo = word(p) ^ state;
    const std::uint32_t hi = word(p + 4);
    state = t[7][lo & 0xffu] ^ t[6][(lo >> 8) & 0xffu] ^ t[5][(lo >> 16) & 0xffu] ^ t[4][lo >> 24] ^
            t[3][hi & 0xffu] ^ t[2][(hi >> 8) & 0xffu] ^ t[1][(hi >> 16) & 0xffu] ^ t[0][hi >> 24];
  }
  for (; n > 0; --n, ++p)
    state = (state >> 8) ^ t[0][(state ^ static_cast<std::uint32_t>(*p)) & 0xffu];
  return state;
}

#ifdef SHAFTWATCH_CRC32C_SSE42
__attribute__((target("sse4.2"))) std::uint32_t hardware(const std::byte* p, std::size_t n,
                                                         std::uint32_t state) {
  std::uint64_t s = state;
  for (; n >= 8; n -= 8, p += 8) {
    std::uint64_t v;
    std::memcpy(&v, p, 8);  // x86 is little-endian, as the CRC's byte order wants
    s = _mm_crc32_u64(s, v);
  }
  auto s32 = static_cast<std::uint32_t>(s);
  for (; n > 0; --n, ++p)
    s32 = _mm_crc32_u8(s32, static_cast<std::uint8_t>(*p));
  return s32;
}

bool cpuHasSse42() {
  static const bool has = __builtin_cpu_supports("sse4.2") != 0;
  return has;
}
#endif

}  // namespace

std::uint32_t crc32cPortable(std::span<const std::byte> data, std::uint32_t crc) {
  return ~slicingBy8(data.data(), data.size(), ~crc);
}

std::uint32_t crc32c(std::span<const std::byte> data, std::uint32_t crc) {
#ifdef SHAFTWATCH_CRC32C_SSE42
  if (cpuHasSse42()) return ~hardware(data.data(), data.size(), ~crc);
#endif
  return crc32cPortable(data, crc);
}

}  // namespace sw
