#pragma once
// Error types shared by every part of core.
//
// InputError is "the data is bad": it names the file and where in it the problem is, and the CLI
// turns it into exit status 2. UsageError is a bad command line (also 2). Anything else that
// escapes is a failure while running (exit status 1).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sw {

// Where in a file a problem was found. Text formats give a line, binary formats a byte offset,
// structured formats (JSON) a key path such as "frames[3].T_world_sensor".
struct InputLocation {
  std::optional<std::uint64_t> line;
  std::optional<std::uint64_t> byte_offset;
  std::string key;

  static InputLocation atLine(std::uint64_t l) { return {l, std::nullopt, {}}; }
  static InputLocation atByte(std::uint64_t b) { return {std::nullopt, b, {}}; }
  static InputLocation atKey(std::string k) { return {std::nullopt, std::nullopt, std::move(k)}; }
  std::string describe() const;  // "line 12", "byte 1034", "frames[3]" or ""
};

class InputError : public std::runtime_error {
 public:
  // Message reads "FILE: LOCATION: PROBLEM", the way compilers report.
  InputError(std::string file, InputLocation where, std::string problem);
  InputError(std::string file, std::string problem);

  const std::string& file() const { return file_; }
  const InputLocation& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  InputLocation where_;
  std::string problem_;
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown by long operations when their Progress reports a cancel request.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

// Quotes a token from a file for a message: cut after 40 bytes, unprintable bytes as '?'.
std::string quotedToken(std::string_view token);

// The display name used for a path in messages.
std::string displayName(const std::filesystem::path& p);

}  // namespace sw
