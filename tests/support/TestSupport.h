#pragma once
// Helpers shared by the tests: temporary directories and small file utilities.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace sw::test {

// A fresh directory under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

void writeFile(const std::filesystem::path& path, const std::string& bytes);
std::string readFile(const std::filesystem::path& path);
std::span<const std::byte> asBytes(const std::string& s);

// The real scans (../shared/data/real); see its README.
std::filesystem::path realData(const std::string& relative);

// Runs a command line, capturing stdout and stderr separately. Returns the exit status.
struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};
CommandResult runCommand(const std::string& command_line);

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace sw::test
