// Read-only memory map of a whole file (no copy of the bytes into our memory).
#pragma once
#include <string>

namespace rq::detail {

class MappedFile {
 public:
  explicit MappedFile(const std::string& path);  // throws std::runtime_error naming the file
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  const char* data() const { return data_; }
  size_t size() const { return size_; }

 private:
  const char* data_ = nullptr;
  size_t size_ = 0;
};

// Hands the whole pages inside [begin, end) back to the kernel. Only for read-only file
// mappings: a dropped page is read again (from the page cache or the file) if touched later.
void release_pages(const char* begin, const char* end);

}  // namespace rq::detail
