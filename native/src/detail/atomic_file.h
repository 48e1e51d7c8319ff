// Atomic file writes: the bytes go to a temporary file in the destination's folder, renamed onto
// the destination only when complete (a reader never sees half a file, an interrupted or failed
// write leaves the old file, and writing onto the file being read is safe once it has been read).
#pragma once
#include <cstdio>
#include <string>

namespace rq::detail {

class AtomicFile {
 public:
  // Creates "<folder>/.<name>.XXXXXX.tmp" beside `path`; throws std::runtime_error naming `path`.
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  FILE* file() const { return file_; }
  // fwrite of all n bytes, or std::runtime_error ("cannot write 'path': <errno text>").
  void write(const void* data, size_t n);
  // Flushes, closes and renames onto the destination (permissions as a new file by umask).
  void commit();
  const std::string& temporary_path() const { return temp_; }

 private:
  [[noreturn]] void fail(const char* what);
  std::string path_, temp_;
  FILE* file_ = nullptr;
  bool committed_ = false;
};

}  // namespace rq::detail
