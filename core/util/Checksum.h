#pragma once
// CRC-32C (Castagnoli), the integrity check of our binary files (docs/volume-format.md).
//
// Parameters, as in iSCSI, ext4 and Btrfs: reflected polynomial 0x82F63B78, initial value and
// final xor 0xFFFFFFFF. The check value of the ASCII bytes "123456789" is 0xE3069283. It detects
// every error burst up to 32 bits long, so any single damaged byte.

#include <cstddef>
#include <cstdint>
#include <span>

namespace sw {

// CRC-32C of `data`, continuing from `crc`, the value returned for the bytes before (0 to start):
// crc32c(b, crc32c(a)) == crc32c(a followed by b). Uses the SSE4.2 crc32 instruction when the
// CPU has it (several GB/s), slicing-by-8 tables otherwise (above 1 GB/s).
std::uint32_t crc32c(std::span<const std::byte> data, std::uint32_t crc = 0);

// The table-driven path alone, so that tests can check the two paths against each other.
std::uint32_t crc32cPortable(std::span<const std::byte> data, std::uint32_t crc = 0);

}  // namespace sw
