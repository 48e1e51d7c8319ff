#include "detail/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace rq::detail {

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  const size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  if (base.empty()) throw std::runtime_error("cannot write '" + path + "': not a file name");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw std::runtime_error("cannot write '" + path + "': it is a folder");
  std::string pattern = folder + "." + base + ".XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd < 0) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  temp_ = buf.data();
  const mode_t mask = ::umask(0);  // mkstemp makes 0600; a new file gets 0666 & ~umask
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp_.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(err));
  }
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
}

void AtomicFile::fail(const char* what) {
  const int err = errno;
  throw std::runtime_error("cannot write '" + path_ + "': " + (err ? std::strerror(err) : what));
}

void AtomicFile::write(const void* data, size_t n) {
  if (n == 0) return;
  errno = 0;
  if (std::fwrite(data, 1, n, file_) != n) fail("short write (disk full?)");
}

void AtomicFile::commit() {
  errno = 0;
  if (std::fflush(file_) != 0 || std::ferror(file_)) fail("write failed (disk full?)");
  FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) fail("close failed (disk full?)");
  if (::rename(temp_.c_str(), path_.c_str()) != 0) fail("rename failed");
  committed_ = true;
}

}  // namespace rq::detail
