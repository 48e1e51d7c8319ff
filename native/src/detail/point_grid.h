// Uniform grids over point clouds: integer cell keys, a parallel stable radix sort by key and
// an open-addressing cell table. Shared by voxel_downsample and poisson_disk.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reliquary/types.h"

namespace rq::detail {

// The cells of side `cell` that a cloud occupies: cell (i, j, k) holds p when
// floor(p / cell) = (i, j, k); key = (i - lo_i) + dims_i * ((j - lo_j) + dims_j * (k - lo_k)).
struct GridFrame {
  double cell = 1;
  int64_t lo[3] = {0, 0, 0};
  int64_t dims[3] = {1, 1, 1};
  int key_bits = 0;  // bits needed by the largest key

  uint64_t key(int64_t i, int64_t j, int64_t k) const {
    return uint64_t(i - lo[0]) + uint64_t(dims[0]) * (uint64_t(j - lo[1]) + uint64_t(dims[1]) * uint64_t(k - lo[2]));
  }
};

inline int64_t cell_index(float x, double inv_cell) { return int64_t(std::floor(double(x) * inv_cell)); }

// Bounds the cloud (parallel) and builds the frame. Throws std::invalid_argument naming
// `what` (e.g. "voxel_size") when the cell is not positive/finite, a position is not finite, or
// the grid would need more than 2^62 cells.
GridFrame make_grid_frame(const Eigen::Ref<const RowMatX3f>& P, double cell, const char* what,
                          const char* function);

struct KeyIndex {
  uint64_t key;
  uint32_t index;
};

// Cell key of every point, sorted by key (stable: equal keys keep index order). Parallel.
std::vector<KeyIndex> sorted_cell_keys(const Eigen::Ref<const RowMatX3f>& P, const GridFrame& g);

// Stable parallel LSD radix sort by key over the low `key_bits` bits.
void radix_sort(std::vector<KeyIndex>& a, int key_bits);

// Starts of the runs of equal keys in a sorted array, plus a final a.size().
std::vector<size_t> run_starts(const std::vector<KeyIndex>& a);

// key -> id, open addressing (linear probing).
class CellTable {
 public:
  void build(const std::vector<uint64_t>& unique_keys);  // keys[id] -> id
  int64_t find(uint64_t key) const {  // -1 when absent
    size_t h = hash(key) & mask_;
    while (true) {
      const uint64_t k = keys_[h];
      if (k == key + 1) return ids_[h];
      if (k == 0) return -1;
      h = (h + 1) & mask_;
    }
  }

 private:
  static uint64_t hash(uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  }
  std::vector<uint64_t> keys_;  // key + 1, 0 = empty
  std::vector<uint32_t> ids_;
  size_t mask_ = 0;
};

// splitmix64: a small, portable, seedable generator (std distributions differ by library).
struct SplitMix64 {
  uint64_t state;
  explicit SplitMix64(uint64_t seed) : state(seed) {}
  uint64_t next() {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  uint64_t below(uint64_t n) { return uint64_t((unsigned __int128)next() * n >> 64); }
};

template <class T>
void shuffle(T* first, size_t n, SplitMix64& rng) {
  for (size_t i = n; i > 1; --i) std::swap(first[i - 1], first[rng.below(i)]);
}

}  // namespace rq::detail
