#include "common/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace mmc {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what + (errno ? std::string(": ") + std::strerror(errno) : ""));
}

}  // namespace

AtomicFile::AtomicFile(std::string path, std::ios::openmode mode)
    : path_(std::move(path)), temp_(path_ + ".tmp") {
  errno = 0;
  out_.open(temp_, mode | std::ios::out | (mode & std::ios::app ? std::ios::openmode{} : std::ios::trunc));
  if (!out_) Fail(path_, "cannot open for writing");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::remove(temp_.c_str());
}

std::uint64_t AtomicFile::Flush() {
  errno = 0;
  out_.flush();
  if (!out_) Fail(path_, "write failed");
  return static_cast<std::uint64_t>(out_.tellp());
}

void AtomicFile::Commit() {
  Flush();
  out_.close();
  errno = 0;
  // the data on disk before the name points at it: a crash cannot leave an empty PATH
  const int fd = ::open(temp_.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) ::close(fd);
    Fail(path_, "cannot sync");
  }
  ::close(fd);
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) Fail(path_, "cannot rename into place");
  committed_ = true;
}

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  AtomicFile f(path, std::ios::binary);
  f.stream().write(contents.data(), static_cast<std::streamsize>(contents.size()));
  f.Commit();
}

}  // namespace mmc
