#include "core/io/Lzf.h"

#include <cstdint>
#include <cstring>

#include "core/util/Error.h"

namespace sw {

void lzfDecompress(std::span<const std::byte> in, std::span<std::byte> out,
                   const std::string& file_name, std::size_t in_offset) {
  const auto fail = [&](std::size_t at, const std::string& problem) {
    throw InputError(file_name, InputLocation::atByte(in_offset + at), "LZF data: " + problem);
  };
  std::size_t ip = 0;  // input position
  std::size_t op = 0;  // output position
  while (ip < in.size()) {
    const std::size_t chunk = ip;
    const auto ctrl = static_cast<std::uint8_t>(in[ip++]);
    if (ctrl < 32) {
      const std::size_t run = std::size_t{ctrl} + 1;
      if (run > in.size() - ip) fail(chunk, "literal run runs past the end of the data");
      if (run > out.size() - op) fail(chunk, "output exceeds the declared uncompressed size");
      std::memcpy(out.data() + op, in.data() + ip, run);
      ip += run;
      op += run;
      continue;
    }
    std::size_t len = ctrl >> 5;
    if (len == 7) {
      if (ip >= in.size()) fail(chunk, "back reference runs past the end of the data");
      len += static_cast<std::uint8_t>(in[ip++]);
    }
    if (ip >= in.size()) fail(chunk, "back reference runs past the end of the data");
    const std::size_t distance =
        ((std::size_t{ctrl} & 31u) << 8 | static_cast<std::uint8_t>(in[ip++])) + 1;
    len += 2;
    if (distance > op) fail(chunk, "back reference points before the start of the output");
    if (len > out.size() - op) fail(chunk, "output exceeds the declared uncompressed size");
    // Byte by byte: the source may overlap the bytes being written (a repeated pattern).
    std::byte* dst = out.data() + op;
    const std::byte* src = dst - distance;
    for (std::size_t k = 0; k < len; ++k)
      dst[k] = src[k];
    op += len;
  }
  if (op != out.size())
    fail(in.size(), "decompresses to " + std::to_string(op) + " bytes, the header declares " +
                        std::to_string(out.size()));
}

}  // namespace sw
