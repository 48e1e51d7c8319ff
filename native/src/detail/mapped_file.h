// Read-only memory map of a whole file (no copy of the bytes into our memory). Only regular files
// (a FIFO or device is refused at once, never waited on). A file truncated while mapped does not
// kill the process with SIGBUS: the missing pages read as zeros and changed() turns true.
#pragma once
#include <string>

namespace rq::detail {

class MappedFile {
 public:
  // throws std::runtime_error naming the file. `whole` = the whole file will be read (the
  // kernel reads ahead); false for a few scattered pages (E57 info: header and XML only).
  explicit MappedFile(const std::string& path, bool whole = true);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  const char* data() const { return data_; }
  size_t size() const { return size_; }
  int descriptor() const { return fd_; }  // kept open while mapped (for pread)
  // True when the file shrank or grew since it was mapped (what was read may be zeros).
  bool changed() const;
  // std::runtime_error "cannot read 'path': the file changed while it was read (...)" if changed().
  void throw_if_changed() const;

 private:
  const char* data_ = nullptr;
  size_t size_ = 0;
  int fd_ = -1;
  int slot_ = -1;  // SIGBUS guard slot
  std::string path_;
};

// Hands the whole pages inside [begin, end) back to the kernel. Only for read-only file
// mappings: a dropped page is read again (from the page cache or the file) if touched later.
void release_pages(const char* begin, const char* end);

}  // namespace rq::detail
