#include "core/util/FileIO.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/util/Error.h"

namespace sw {
namespace fs = std::filesystem;

MappedFile::MappedFile(const fs::path& path) : path_(path) {
  const std::string name = displayName(path);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(name, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(name, "not a regular file");
  }
  size_ = static_cast<std::size_t>(st.st_size);
  if (size_ > 0) {
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
      ::close(fd);
      throw InputError(name, std::string("cannot map: ") + std::strerror(errno));
    }
    data_ = static_cast<const std::byte*>(p);
  }
  ::close(fd);
}

void MappedFile::release(std::size_t begin, std::size_t end) const {
  const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  end = std::min(end, size_);
  const std::size_t first = (begin + page - 1) / page * page;
  const std::size_t last = end == size_ ? end : end / page * page;
  if (data_ == nullptr || first >= last) return;
  // A private read-only mapping that was never written: the pages drop and refault from the file.
  // Advice only: failure leaves the pages resident, which is what happened before.
  (void)::madvise(const_cast<std::byte*>(data_) + first, last - first, MADV_DONTNEED);
}

void MappedFile::prefetch(std::size_t begin, std::size_t end) const {
#ifdef MADV_POPULATE_READ
  const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  end = std::min(end, size_);
  const std::size_t first = begin / page * page;
  if (data_ == nullptr || first >= end) return;
  (void)::madvise(const_cast<std::byte*>(data_) + first, end - first, MADV_POPULATE_READ);
#else
  (void)begin, (void)end;
#endif
}

MappedFile::~MappedFile() {
  if (data_ != nullptr) ::munmap(const_cast<std::byte*>(data_), size_);
}

std::string lowercaseExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return ext;
}

void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  const fs::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error(displayName(path) + ": cannot create " + tmp.string());
      write(out);
      out.flush();
      if (!out) throw std::runtime_error(displayName(path) + ": write failed (disk full?)");
    }
    // fsync so that a crash after the rename cannot expose an empty file.
    const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
      ::fsync(fd);
      ::close(fd);
    }
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

void writeTextAtomically(const fs::path& path, const std::string& text) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

StagedDirectory::StagedDirectory(fs::path final_path, std::string marker, std::string what)
    : final_(std::move(final_path).lexically_normal()),
      marker_(std::move(marker)),
      what_(std::move(what)) {
  if (!final_.has_filename()) final_ = final_.parent_path();  // "out/" -> "out"
  if (final_.empty() || final_ == ".") throw UsageError("--out needs a directory name");
  checkReplaceable();
  const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  fs::create_directories(parent);
  // Built by appending: GCC 12 at -O3 reports a false -Wrestrict for "." + std::string&&.
  std::string staging_name = ".";
  staging_name += final_.filename().string();
  staging_name += ".partial-";
  staging_name += std::to_string(::getpid());
  staging_ = parent / staging_name;
  std::error_code ec;
  fs::remove_all(staging_, ec);  // left by a killed run with the same pid
  fs::create_directory(staging_);
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedDirectory::checkReplaceable() const {
  if (!fs::exists(final_)) return;
  if (fs::is_directory(final_) && (fs::is_empty(final_) || fs::exists(final_ / marker_))) return;
  throw UsageError(displayName(final_) + " exists and is not " + what_ + "; choose another --out");
}

void StagedDirectory::commit() {
  checkReplaceable();  // something may have appeared there while we worked
  if (fs::exists(final_)) {
    // Move the old output aside first so that the final name never holds a mixture.
    const fs::path old = staging_.string() + ".old";
    std::error_code ec;
    fs::remove_all(old, ec);
    fs::rename(final_, old);
    fs::rename(staging_, final_);
    fs::remove_all(old, ec);
  } else {
    fs::rename(staging_, final_);
  }
  committed_ = true;
}

}  // namespace sw
