// Read-only memory map of a whole file (no copy of the bytes into our memory).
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

 private:
  const char* data_ = nullptr;
  size_t size_ = 0;
  int fd_ = -1;
};

// Hands the whole pages inside [begin, end) back to the kernel. Only for read-only file
// mappings: a dropped page is read again (from the page cache or the file) if touched later.
void release_pages(const char* begin, const char* end);

}  // namespace rq::detail
