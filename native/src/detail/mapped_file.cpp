#include "detail/mapped_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace rq::detail {

namespace {

// SIGBUS guard: touching a mapped page past the end of a file that shrank after it was mapped
// raises SIGBUS. The handler maps a zero page over the faulting page of a registered mapping
// (the parse then sees zeros and ends), marks it changed, and the reader throws a clean error.
// Faults anywhere else go to the previous handler (or the default action).
struct GuardedRange {
  std::atomic<uintptr_t> begin{0}, end{0};
  std::atomic<int> faulted{0};
};
constexpr int kGuardSlots = 64;
GuardedRange g_ranges[kGuardSlots];
struct sigaction g_previous {};
uintptr_t g_page = 4096;
std::once_flag g_installed;

void on_sigbus(int sig, siginfo_t* info, void* context) {
  const uintptr_t a = reinterpret_cast<uintptr_t>(info->si_addr);
  for (GuardedRange& r : g_ranges) {
    const uintptr_t b = r.begin.load(std::memory_order_acquire), e = r.end.load(std::memory_order_acquire);
    if (b != 0 && a >= b && a < e) {
      void* page = reinterpret_cast<void*>(a & ~(g_page - 1));
      if (::mmap(page, g_page, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0) != MAP_FAILED) {
        r.faulted.store(1, std::memory_order_release);
        return;  // the access is retried on the zero page
      }
    }
  }
  if (g_previous.sa_flags & SA_SIGINFO) {
    if (g_previous.sa_sigaction) return g_previous.sa_sigaction(sig, info, context);
  } else if (g_previous.sa_handler != SIG_DFL && g_previous.sa_handler != SIG_IGN) {
    return g_previous.sa_handler(sig);
  }
  ::signal(SIGBUS, SIG_DFL);  // not ours: the fault repeats with the default action
}

void install_guard() {
  g_page = uintptr_t(::sysconf(_SC_PAGESIZE));
  struct sigaction sa {};
  sa.sa_sigaction = on_sigbus;
  sa.sa_flags = SA_SIGINFO | SA_NODEFER | SA_ONSTACK;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGBUS, &sa, &g_previous);
}

int guard(const char* data, size_t size) {
  std::call_once(g_installed, install_guard);
  for (int s = 0; s < kGuardSlots; ++s) {
    uintptr_t expected = 0;
    if (g_ranges[s].begin.compare_exchange_strong(expected, 1)) {  // claimed (1: not yet a range)
      g_ranges[s].faulted.store(0);
      g_ranges[s].end.store(reinterpret_cast<uintptr_t>(data) + size);
      g_ranges[s].begin.store(reinterpret_cast<uintptr_t>(data), std::memory_order_release);
      return s;
    }
  }
  return -1;  // more than kGuardSlots files mapped at once: this one unguarded
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "not a regular file";
}

}  // namespace

MappedFile::MappedFile(const std::string& path, bool whole) : path_(path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused below).
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open '" + path + "': " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    throw std::runtime_error("cannot read '" + path + "': " + std::strerror(err));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error("cannot read '" + path + "': " + kind_of(st.st_mode) +
                             ", expected a regular file");
  }
  size_ = static_cast<size_t>(st.st_size);
  if (size_ > 0) {
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
      ::close(fd);
      throw std::runtime_error("cannot map '" + path + "': " + std::strerror(errno));
    }
    if (whole) {
      ::madvise(p, size_, MADV_WILLNEED);  // advice values are not flags: one at a time
    } else {
      ::madvise(p, size_, MADV_RANDOM);
    }
    data_ = static_cast<const char*>(p);
    slot_ = guard(data_, size_);
  }
  fd_ = fd;
}

bool MappedFile::changed() const {
  if (slot_ >= 0 && g_ranges[slot_].faulted.load(std::memory_order_acquire)) return true;
  struct stat st {};
  return ::fstat(fd_, &st) != 0 || static_cast<size_t>(st.st_size) != size_;
}

void MappedFile::throw_if_changed() const {
  if (!changed()) return;
  struct stat st {};
  const long long now = ::fstat(fd_, &st) == 0 ? (long long)st.st_size : -1;
  throw std::runtime_error("cannot read '" + path_ + "': the file changed while it was read (" +
                           std::to_string(size_) + " bytes when opened, " +
                           (now >= 0 ? std::to_string(now) + " now" : std::string("unknown now")) + ")");
}

void release_pages(const char* begin, const char* end) {
  const uintptr_t page = uintptr_t(sysconf(_SC_PAGESIZE));
  const uintptr_t from = (uintptr_t(begin) + page - 1) & ~(page - 1);
  const uintptr_t to = uintptr_t(end) & ~(page - 1);
  if (to > from) madvise(reinterpret_cast<void*>(from), to - from, MADV_DONTNEED);
}

MappedFile::~MappedFile() {
  if (data_) ::munmap(const_cast<char*>(data_), size_);
  if (slot_ >= 0) {  // after munmap: a late fault is no longer ours
    g_ranges[slot_].end.store(0);
    g_ranges[slot_].begin.store(0, std::memory_order_release);
  }
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace rq::detail
