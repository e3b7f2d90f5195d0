#pragma once
// LZF decompression (the liblzf format that PCL uses for PCD "binary_compressed" data).
//
// The stream is a sequence of chunks, each introduced by a control byte c:
//   c < 32:  a literal run; the next c + 1 bytes are copied to the output.
//   c >= 32: a back reference of length (c >> 5) + 2 bytes, where a length field of 7 is
//            extended by the next byte (7 + that byte + 2, at most 264); the distance back from
//            the current output position is ((c & 31) << 8 | next byte) + 1 (1 to 8192).
// A back reference may overlap the bytes it produces (a run). Three input bytes produce at most
// 264 output bytes, so no valid stream expands by more than kLzfMaxExpansion.

#include <cstddef>
#include <span>
#include <string>

namespace sw {

inline constexpr std::size_t kLzfMaxExpansion = 88;

// Decompresses `in` into exactly out.size() bytes. Throws InputError naming `file_name` and the
// file byte offset (in_offset + position in `in`) of the first bad chunk: a back reference
// before the start of the output, a chunk that runs past the end of the input, more output than
// out.size() or less.
void lzfDecompress(std::span<const std::byte> in, std::span<std::byte> out,
                   const std::string& file_name, std::size_t in_offset);

}  // namespace sw
