#pragma once
// Bounds-checked reading of binary data. Every read checks the remaining length first and throws
// InputError naming the file and the byte offset, so a truncated or lying file cannot make a
// reader run off the end of its buffer.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>

#include "core/util/Error.h"

namespace sw {

class ByteCursor {
 public:
  ByteCursor(std::span<const std::byte> bytes, std::string name)
      : bytes_(bytes), name_(std::move(name)) {}

  std::size_t offset() const { return offset_; }
  std::size_t size() const { return bytes_.size(); }
  std::size_t remaining() const { return bytes_.size() - offset_; }
  const std::string& name() const { return name_; }
  std::span<const std::byte> all() const { return bytes_; }

  void seek(std::size_t offset, const char* what) {
    if (offset > bytes_.size())
      fail(offset, std::string(what) + " lies beyond the end of the file (" +
                       std::to_string(bytes_.size()) + " bytes)");
    offset_ = offset;
  }

  void skip(std::size_t n, const char* what) {
    need(n, what);
    offset_ += n;
  }

  // Throws unless n more bytes are there.
  void need(std::size_t n, const char* what) const {
    if (n > remaining())
      fail(offset_, std::string("file ends inside ") + what + " (needs " + std::to_string(n) +
                        " bytes, " + std::to_string(remaining()) + " left)");
  }

  std::span<const std::byte> take(std::size_t n, const char* what) {
    need(n, what);
    auto s = bytes_.subspan(offset_, n);
    offset_ += n;
    return s;
  }

  // Reads a trivially copyable value stored little-endian (or big-endian when asked).
  template <typename T>
  T read(const char* what, std::endian order = std::endian::little) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    if (order != std::endian::native) v = byteswapValue(v);
    return v;
  }

  [[noreturn]] void fail(std::size_t at, const std::string& problem) const {
    throw InputError(name_, InputLocation::atByte(at), problem);
  }
  [[noreturn]] void fail(const std::string& problem) const { fail(offset_, problem); }

  template <typename T>
  static T byteswapValue(T v) {
    std::byte raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    std::memcpy(&v, raw, sizeof(T));
    return v;
  }

 private:
  std::span<const std::byte> bytes_;
  std::string name_;
  std::size_t offset_ = 0;
};

// Loads a little-endian value from a place the caller has already bounds-checked (hot loops over
// records whose total size was checked once).
template <typename T>
T loadLittle(const std::byte* p) {
  static_assert(std::is_trivially_copyable_v<T>);
  T v;
  std::memcpy(&v, p, sizeof(T));
  if constexpr (std::endian::native != std::endian::little) v = ByteCursor::byteswapValue(v);
  return v;
}

}  // namespace sw
