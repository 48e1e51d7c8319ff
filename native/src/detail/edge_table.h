// Edge -> faces of a triangle mesh by one sort of its 3F face edges (no hashing and no
// allocation per edge, which dominated hole finding on half-million-face models): lookups are
// binary searches. Shared by hole finding and closing (mesh_holes.cpp).
#pragma once
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "reliquary/types.h"

namespace rq::detail {

class EdgeTable {
 public:
  static uint64_t key(int32_t a, int32_t b) {
    if (a > b) std::swap(a, b);
    return (uint64_t(uint32_t(a)) << 32) | uint32_t(b);
  }
  static int32_t first(uint64_t k) { return int32_t(k >> 32); }
  static int32_t second(uint64_t k) { return int32_t(k & 0xffffffffu); }

  // F  #F by 3 faces (indices validated by the caller)
  explicit EdgeTable(const Eigen::Ref<const RowMatX3i>& F) {
    std::vector<std::pair<uint64_t, int32_t>> e(size_t(F.rows()) * 3);
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) e[size_t(f) * 3 + size_t(k)] = {key(F(f, k), F(f, (k + 1) % 3)), int32_t(f)};
    std::sort(e.begin(), e.end());
    keys_.resize(e.size());
    faces_.resize(e.size());
    for (size_t i = 0; i < e.size(); ++i) { keys_[i] = e[i].first; faces_[i] = e[i].second; }
  }
  // the faces holding edge (a, b), as a [begin, end) range
  std::pair<const int32_t*, const int32_t*> faces(int32_t a, int32_t b) const {
    const uint64_t k = key(a, b);
    auto lo = std::lower_bound(keys_.begin(), keys_.end(), k);
    auto hi = std::upper_bound(lo, keys_.end(), k);
    return {faces_.data() + (lo - keys_.begin()), faces_.data() + (hi - keys_.begin())};
  }
  int count(int32_t a, int32_t b) const {
    auto r = faces(a, b);
    return int(r.second - r.first);
  }
  // every distinct edge once with its face count: fn(key, count)
  template <class Fn>
  void each_edge(Fn&& fn) const {
    for (size_t i = 0; i < keys_.size();) {
      size_t j = i + 1;
      while (j < keys_.size() && keys_[j] == keys_[i]) ++j;
      fn(keys_[i], int(j - i));
      i = j;
    }
  }

 private:
  std::vector<uint64_t> keys_;
  std::vector<int32_t> faces_;
};

}  // namespace rq::detail
