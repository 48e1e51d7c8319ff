// Transparent huge pages for large buffers (a hint; no effect where unsupported).
//
// First-touch page faults dominate streaming passes over fresh output buffers on virtual
// machines (measured ~16 us per 4 KiB fault on the shared test VM: 240 MB of labels cost more
// than the segmentation itself). With THP in "madvise" mode, asking for huge pages before the
// first touch cuts the faults 512-fold; numpy does the same for its large arrays.
#pragma once
#include <cstddef>
#include <vector>

namespace rq::detail {

// Advises huge pages for the 2 MiB-aligned interior of [p, p + bytes). Call before first touch.
void advise_huge_pages(void* p, size_t bytes);

// A vector of n default-initialised-then-written elements with huge pages advised first.
template <class T>
void resize_huge(std::vector<T>& v, size_t n) {
  v.clear();
  v.shrink_to_fit();
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
  v.resize(n);
}

}  // namespace rq::detail
