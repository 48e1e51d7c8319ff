#include "detail/point_grid.h"

#include "detail/huge_pages.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rq::detail {

namespace {
struct Bounds {
  Eigen::Array3f lo = Eigen::Array3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Array3f hi = Eigen::Array3f::Constant(-std::numeric_limits<float>::infinity());
  Eigen::Index bad = -1;  // first non-finite row
};
}  // namespace

GridFrame make_grid_frame(const Eigen::Ref<const RowMatX3f>& P, double cell, const char* what,
                          const char* function) {
  if (!(cell > 0) || !std::isfinite(cell))
    throw std::invalid_argument(std::string(function) + ": " + what +
                                " must be a positive finite number, got " + std::to_string(cell));
  const Eigen::Index n = P.rows();
  Bounds b = tbb::parallel_reduce(
      tbb::blocked_range<Eigen::Index>(0, n, 1 << 16), Bounds(),
      [&](const tbb::blocked_range<Eigen::Index>& r, Bounds acc) {
        for (Eigen::Index i = r.begin(); i != r.end(); ++i) {
          const Eigen::Array3f p = P.row(i).array();
          if (!p.isFinite().all()) {
            if (acc.bad < 0 || i < acc.bad) acc.bad = i;
            continue;
          }
          acc.lo = acc.lo.min(p);
          acc.hi = acc.hi.max(p);
        }
        return acc;
      },
      [](Bounds a, const Bounds& c) {
        a.lo = a.lo.min(c.lo);
        a.hi = a.hi.max(c.hi);
        if (c.bad >= 0 && (a.bad < 0 || c.bad < a.bad)) a.bad = c.bad;
        return a;
      });
  if (b.bad >= 0)
    throw std::invalid_argument(std::string(function) + ": positions: point " +
                                std::to_string(b.bad) + " is not finite");
  GridFrame g;
  g.cell = cell;
  if (n == 0) return g;
  const double inv = 1.0 / cell;
  double cells = 1;
  for (int a = 0; a < 3; ++a) {
    const double lo = std::floor(double(b.lo[a]) * inv), hi = std::floor(double(b.hi[a]) * inv);
    const double d = hi - lo + 1;
    cells *= d;
    if (!(std::fabs(lo) < 4e18 && std::fabs(hi) < 4e18) || !(cells < 4.6e18)) {
      const double extent = double(b.hi.maxCoeff()) - double(b.lo.minCoeff());
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "%s: %s %g is too small for the cloud's extent (%g m): the grid would "
                    "need more than 2^62 cells",
                    function, what, cell, extent);
      throw std::invalid_argument(buf);
    }
    g.lo[a] = int64_t(lo);
    g.dims[a] = int64_t(d);
  }
  const uint64_t max_key = uint64_t(g.dims[0]) * uint64_t(g.dims[1]) * uint64_t(g.dims[2]) - 1;
  g.key_bits = 0;
  while (g.key_bits < 64 && (max_key >> g.key_bits) != 0) ++g.key_bits;
  return g;
}

std::vector<KeyIndex> sorted_cell_keys(const Eigen::Ref<const RowMatX3f>& P, const GridFrame& g) {
  const Eigen::Index n = P.rows();
  if (uint64_t(n) >= (uint64_t(1) << 32))
    throw std::invalid_argument("point grids handle fewer than 2^32 points");
  std::vector<KeyIndex> a;
  resize_huge(a, size_t(n));
  const double inv = 1.0 / g.cell;
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 1 << 15),
                    [&](const tbb::blocked_range<Eigen::Index>& r) {
                      for (Eigen::Index i = r.begin(); i != r.end(); ++i) {
                        a[i].key = g.key(cell_index(P(i, 0), inv), cell_index(P(i, 1), inv),
                                         cell_index(P(i, 2), inv));
                        a[i].index = uint32_t(i);
                      }
                    });
  radix_sort(a, g.key_bits);
  return a;
}

void radix_sort(std::vector<KeyIndex>& a, int key_bits) {
  constexpr int kBits = 11;
  constexpr size_t kDigits = size_t(1) << kBits;
  const size_t n = a.size();
  if (n < 2 || key_bits <= 0) return;
  // Fixed chunking (not the scheduler's) keeps the scatter stable and the result repeatable.
  const size_t chunks = std::max<size_t>(1, std::min<size_t>(64, n / (1 << 16)));
  std::vector<KeyIndex> tmp;
  resize_huge(tmp, n);
  std::vector<size_t> hist(chunks * kDigits);
  for (int shift = 0; shift < key_bits; shift += kBits) {
    std::fill(hist.begin(), hist.end(), 0);
    tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
      size_t* h = &hist[c * kDigits];
      const size_t b = n * c / chunks, e = n * (c + 1) / chunks;
      for (size_t i = b; i < e; ++i) ++h[(a[i].key >> shift) & (kDigits - 1)];
    });
    // All keys share this digit: nothing moves.
    bool trivial = false;
    for (size_t d = 0; d < kDigits && !trivial; ++d) {
      size_t total = 0;
      for (size_t c = 0; c < chunks; ++c) total += hist[c * kDigits + d];
      if (total == n) trivial = true;
      if (total) break;
    }
    if (trivial) continue;
    size_t running = 0;
    for (size_t d = 0; d < kDigits; ++d)
      for (size_t c = 0; c < chunks; ++c) {
        const size_t count = hist[c * kDigits + d];
        hist[c * kDigits + d] = running;
        running += count;
      }
    tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
      size_t* h = &hist[c * kDigits];
      const size_t b = n * c / chunks, e = n * (c + 1) / chunks;
      for (size_t i = b; i < e; ++i) tmp[h[(a[i].key >> shift) & (kDigits - 1)]++] = a[i];
    });
    a.swap(tmp);
  }
}

std::vector<size_t> run_starts(const std::vector<KeyIndex>& a) {
  std::vector<size_t> starts;
  starts.reserve(a.size() / 4 + 2);
  for (size_t i = 0; i < a.size(); ++i)
    if (i == 0 || a[i].key != a[i - 1].key) starts.push_back(i);
  starts.push_back(a.size());
  return starts;
}

void CellTable::build(const std::vector<uint64_t>& unique_keys) {
  const size_t cells = unique_keys.size();
  size_t size = 16;
  while (size < 2 * cells) size <<= 1;
  keys_.assign(size, 0);
  ids_.assign(size, 0);
  mask_ = size - 1;
  for (size_t c = 0; c < cells; ++c) {
    const uint64_t key = unique_keys[c];
    size_t h = hash(key) & mask_;
    while (keys_[h] != 0) h = (h + 1) & mask_;
    keys_[h] = key + 1;
    ids_[h] = uint32_t(c);
  }
}

}  // namespace rq::detail
