#pragma once
// Whole-file reading into memory and atomic writing.
//
// Readers parse from a byte span, so the same code serves files, fuzzers and tests. Writers never
// leave a half-written file under the final name: they write "NAME.tmp-PID", flush, fsync and
// rename over the target, so a killed process leaves either the old file or the new one.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace sw {

// The bytes of a file, memory-mapped read-only. Throws InputError naming the file when it cannot
// be opened (missing, a directory, unreadable).
class MappedFile {
 public:
  explicit MappedFile(const std::filesystem::path& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::span<const std::byte> bytes() const { return {data_, size_}; }
  std::string_view text() const { return {reinterpret_cast<const char*>(data_), size_}; }
  const std::filesystem::path& path() const { return path_; }

  // Gives back the memory of the bytes [begin, end) that were read (whole pages inside the
  // range only): they leave the process's resident set, and a later read fetches them from the
  // file again. A reader of a large file calls it behind itself, so that the file's pages do not
  // add up to the file's size on top of what it builds from them.
  void release(std::size_t begin, std::size_t end) const;
  // Maps the bytes [begin, end) in at once, before a reader walks through them, rather than one
  // page fault at a time (a hint: without it the pages fault in as they are read).
  void prefetch(std::size_t begin, std::size_t end) const;

 private:
  std::filesystem::path path_;
  const std::byte* data_ = nullptr;
  std::size_t size_ = 0;
};

// The extension of `path` in lower case, with its dot (".ply"); "" when there is none.
std::string lowercaseExtension(const std::filesystem::path& path);

// Writes through `write` into a temporary beside `path`, then renames it into place. If `write`
// throws, the temporary is removed and the exception propagates; the old file is untouched.
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

// Convenience for small text files.
void writeTextAtomically(const std::filesystem::path& path, const std::string& text);

// A directory that is built under a temporary sibling name and renamed into place by commit().
// Until then the final name shows either nothing or the previous complete output, never a
// half-written one. An existing directory at the final name is replaced only when it is empty or
// holds `marker` (a file that proves it is an earlier output of the same command, e.g.
// "campaign.json"); anything else is refused with UsageError "DIR exists and is not `what`;
// choose another --out", so no user data is lost. The check is made again at commit().
class StagedDirectory {
 public:
  StagedDirectory(std::filesystem::path final_path, std::string marker, std::string what);
  ~StagedDirectory();  // removes the staging directory unless committed
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& finalPath() const { return final_; }
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  std::string marker_;
  std::string what_;
  bool committed_ = false;

  void checkReplaceable() const;
};

}  // namespace sw
