// Files that appear whole or not at all. An AtomicFile writes to PATH.tmp in the same
// folder; Commit() flushes it, syncs it to disk and renames it over PATH, which POSIX
// makes atomic within a file system. A reader, or a process killed at any instant, finds
// the old complete PATH or the new complete one, never a part; at worst a PATH.tmp is
// left beside it.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>

namespace mmc {

class AtomicFile {
 public:
  // Opens PATH.tmp, empty, or as it is with std::ios::app (a resumed log); throws
  // std::runtime_error naming PATH if it cannot.
  explicit AtomicFile(std::string path, std::ios::openmode mode = std::ios::out);
  // Without a Commit, removes the temporary: PATH keeps what it had.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  // Writes buffered data through to the temporary (not yet PATH); throws on failure.
  // Returns the temporary's size, bytes.
  std::uint64_t Flush();
  // Flushes, syncs and renames over PATH; throws std::runtime_error naming PATH on failure.
  void Commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, temp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `contents` to `path` atomically.
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace mmc
