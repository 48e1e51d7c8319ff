#include "reliquary/poisson_disk.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <string>

#include "detail/huge_pages.h"
#include "detail/point_grid.h"

namespace rq {

namespace {

using detail::KeyIndex;

// Cells are grouped in tiles of 8^3; keys are tile-major (tile index << 9 | cell in tile), so a
// tile's cells and points are contiguous and a tile's work stays in cache.
constexpr int kTileBits = 3;
constexpr int kTile = 1 << kTileBits;

struct TileGrid {
  int64_t dims[3];   // cells per axis
  int64_t tiles[3];  // tiles per axis
  uint64_t key(int64_t i, int64_t j, int64_t k) const {
    const uint64_t t = uint64_t(i >> kTileBits) +
                       uint64_t(tiles[0]) * (uint64_t(j >> kTileBits) + uint64_t(tiles[1]) * uint64_t(k >> kTileBits));
    return t << (3 * kTileBits) | uint64_t(i & (kTile - 1)) | uint64_t(j & (kTile - 1)) << kTileBits |
           uint64_t(k & (kTile - 1)) << (2 * kTileBits);
  }
  void cell(uint64_t key, int64_t& i, int64_t& j, int64_t& k) const {
    const uint64_t t = key >> (3 * kTileBits);
    const int64_t ti = int64_t(t % uint64_t(tiles[0])), rest = int64_t(t / uint64_t(tiles[0]));
    const int64_t tj = rest % tiles[1], tk = rest / tiles[1];
    i = (ti << kTileBits) | int64_t(key & (kTile - 1));
    j = (tj << kTileBits) | int64_t((key >> kTileBits) & (kTile - 1));
    k = (tk << kTileBits) | int64_t((key >> (2 * kTileBits)) & (kTile - 1));
  }
};

// One pass at radius r: sorted indices of the samples. `progress(f)` gets the fraction of
// points decided (accepted or removed).
std::vector<int64_t> sample_at_radius(const Eigen::Ref<const RowMatX3f>& P, double r, uint64_t seed,
                                      const std::function<void(float)>& progress) {
  const detail::GridFrame g = detail::make_grid_frame(P, r, "radius", "poisson_disk_sample");
  const size_t n = size_t(P.rows());
  if (n >= (size_t(1) << 32)) throw std::invalid_argument("poisson_disk_sample: fewer than 2^32 points, please");
  TileGrid tg;
  for (int a = 0; a < 3; ++a) {
    tg.dims[a] = g.dims[a];
    tg.tiles[a] = (g.dims[a] + kTile - 1) / kTile;
  }
  const double tiles_total = double(tg.tiles[0]) * double(tg.tiles[1]) * double(tg.tiles[2]);
  if (!(tiles_total < std::ldexp(1.0, 63 - 3 * kTileBits)))
    throw std::invalid_argument("poisson_disk_sample: radius " + std::to_string(r) +
                                " is too small for the cloud's extent: the grid would overflow");
  int key_bits = 3 * kTileBits;
  while (key_bits < 64 && std::ldexp(1.0, key_bits - 3 * kTileBits) < tiles_total) ++key_bits;
  const double inv = 1.0 / r;
  std::vector<KeyIndex> sorted;
  detail::resize_huge(sorted, n);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1 << 15), [&](const tbb::blocked_range<size_t>& rg) {
    for (size_t i = rg.begin(); i != rg.end(); ++i) {
      sorted[i].key = tg.key(detail::cell_index(P(i, 0), inv) - g.lo[0], detail::cell_index(P(i, 1), inv) - g.lo[1],
                             detail::cell_index(P(i, 2), inv) - g.lo[2]);
      sorted[i].index = uint32_t(i);
    }
  });
  detail::radix_sort(sorted, key_bits);
  const std::vector<size_t> starts = detail::run_starts(sorted);
  const size_t cells = starts.size() - 1;
  std::vector<uint64_t> cell_keys(cells);
  tbb::parallel_for(size_t(0), cells, [&](size_t c) {
    cell_keys[c] = sorted[starts[c]].key;
    // Random order inside each cell, seeded by (seed, cell): independent of the thread count.
    const size_t b = starts[c], e = starts[c + 1];
    if (e - b < 2) return;
    detail::SplitMix64 rng(seed ^ (sorted[b].key * 0xd1b54a32d192ed03ull));
    rng.next();
    detail::shuffle(&sorted[b], e - b, rng);
  });
  // Tiles: runs of cells with the same tile index.
  std::vector<size_t> tile_first;  // cells [tile_first[t], tile_first[t + 1])
  std::vector<uint64_t> tile_keys;
  for (size_t c = 0; c < cells; ++c)
    if (c == 0 || (cell_keys[c] >> (3 * kTileBits)) != (cell_keys[c - 1] >> (3 * kTileBits))) {
      tile_first.push_back(c);
      tile_keys.push_back(cell_keys[c] >> (3 * kTileBits));
    }
  tile_first.push_back(cells);
  const size_t tiles = tile_keys.size();
  detail::CellTable tile_table;
  tile_table.build(tile_keys);
  // Positions in cell order, so neighbour scans read contiguous memory.
  std::vector<float> xyz;
  detail::resize_huge(xyz, 3 * n);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1 << 15), [&](const tbb::blocked_range<size_t>& rg) {
    for (size_t s = rg.begin(); s != rg.end(); ++s)
      for (int a = 0; a < 3; ++a) xyz[3 * s + a] = P(sorted[s].index, a);
  });
  // Cell id of a cell key: its tile by hash, then binary search among the tile's cells.
  const auto find_cell = [&](uint64_t key) -> int64_t {
    const int64_t t = tile_table.find(key >> (3 * kTileBits));
    if (t < 0) return -1;
    const uint64_t* b = cell_keys.data() + tile_first[t];
    const uint64_t* e = cell_keys.data() + tile_first[t + 1];
    const uint64_t* it = std::lower_bound(b, e, key);
    return it != e && *it == key ? int64_t(it - cell_keys.data()) : -1;
  };

  const double r2 = r * r;
  std::vector<uint8_t> removed;
  detail::resize_huge(removed, n);
  std::vector<size_t> cursor(starts.begin(), starts.end() - 1);
  std::vector<uint32_t> tile_order(tiles);
  std::iota(tile_order.begin(), tile_order.end(), 0u);
  detail::SplitMix64 rng(seed);
  detail::shuffle(tile_order.data(), tiles, rng);
  std::vector<int64_t> samples;
  std::vector<uint32_t> active;
  size_t decided = 0, since_report = 0;
  for (uint32_t t : tile_order) {
    active.resize(tile_first[t + 1] - tile_first[t]);
    std::iota(active.begin(), active.end(), uint32_t(tile_first[t]));
    while (!active.empty()) {
      // One candidate per cell per round, the tile's cells in a fresh random order each round.
      detail::shuffle(active.data(), active.size(), rng);
      size_t kept = 0;
      for (size_t a = 0; a < active.size(); ++a) {
        const uint32_t c = active[a];
        const size_t end = starts[c + 1];
        size_t s = cursor[c];
        while (s < end && removed[s]) ++s;
        if (s == end) continue;
        removed[s] = 1;
        ++decided;
        samples.push_back(sorted[s].index);
        const double px = xyz[3 * s], py = xyz[3 * s + 1], pz = xyz[3 * s + 2];
        int64_t ci, cj, ck;
        tg.cell(cell_keys[c], ci, cj, ck);
        for (int64_t k = std::max<int64_t>(0, ck - 1); k <= std::min(tg.dims[2] - 1, ck + 1); ++k)
          for (int64_t j = std::max<int64_t>(0, cj - 1); j <= std::min(tg.dims[1] - 1, cj + 1); ++j)
            for (int64_t i = std::max<int64_t>(0, ci - 1); i <= std::min(tg.dims[0] - 1, ci + 1); ++i) {
              const int64_t id = (i == ci && j == cj && k == ck) ? int64_t(c) : find_cell(tg.key(i, j, k));
              if (id < 0) continue;
              for (size_t q = starts[id], qe = starts[id + 1]; q < qe; ++q) {
                if (removed[q]) continue;
                const double dx = double(xyz[3 * q]) - px, dy = double(xyz[3 * q + 1]) - py,
                             dz = double(xyz[3 * q + 2]) - pz;
                if (dx * dx + dy * dy + dz * dz < r2) {
                  removed[q] = 1;
                  ++decided;
                }
              }
            }
        cursor[c] = s + 1;
        if (s + 1 < end) active[kept++] = c;
        if (++since_report == (1u << 14)) {
          since_report = 0;
          progress(float(double(decided) / double(n)));
        }
      }
      active.resize(kept);
    }
  }
  std::sort(samples.begin(), samples.end());
  return samples;
}

}  // namespace

PoissonDiskResult poisson_disk_sample(const Eigen::Ref<const RowMatX3f>& P, const PoissonDiskOptions& o,
    const ProgressCallback& progress) {
  const int64_t n = P.rows();
  const bool by_radius = o.radius != 0, by_count = o.target_count != 0;
  if (by_radius == by_count)
    throw std::invalid_argument("poisson_disk_sample: give exactly one of radius and target_count");
  if (n == 0) throw std::invalid_argument("poisson_disk_sample: expected at least 1 point, got an empty cloud");
  if (by_radius && (!(o.radius > 0) || !std::isfinite(o.radius)))
    throw std::invalid_argument("poisson_disk_sample: radius must be a positive finite number, got " +
                                std::to_string(o.radius));
  if (by_count && (o.target_count < 0 || o.target_count > n))
    throw std::invalid_argument("poisson_disk_sample: target_count must be in 1.." + std::to_string(n) +
                                " (the number of points), got " + std::to_string(o.target_count));
  if (by_count && !(o.count_tolerance >= 0))
    throw std::invalid_argument("poisson_disk_sample: count_tolerance must be >= 0");

  PoissonDiskResult result;
  report_progress(progress, 0.f);
  if (by_radius) {
    result.radius = o.radius;
    result.indices = sample_at_radius(P, o.radius, o.seed, [&](float f) { report_progress(progress, f); });
    report_progress(progress, 1.f);
    return result;
  }
  // Validates positions (finite) and gives the extent for the initial radius.
  const detail::GridFrame g = detail::make_grid_frame(P, 1.0, "radius", "poisson_disk_sample");
  if (o.target_count == n) {
    result.indices.resize(n);
    std::iota(result.indices.begin(), result.indices.end(), int64_t(0));
    result.radius = 0;
    result.iterations = 0;
    report_progress(progress, 1.f);
    return result;
  }
  (void)g;
  const Eigen::Array3f lo_p = P.colwise().minCoeff().array(), hi_p = P.colwise().maxCoeff().array();
  const double extent = double((hi_p - lo_p).maxCoeff());
  const double magnitude = double(std::max(lo_p.abs().maxCoeff(), hi_p.abs().maxCoeff()));
  // Radii below extent / 10^6 would need up to 10^18 grid cells; the magnitude term keeps
  // floor(p / r) representable.
  const double r_min = std::max({extent * 1e-6, magnitude * 1e-15, 1e-15});
  const double target = double(o.target_count);
  // First guess: samples on a surface of area ~ extent^2 at density 1 / r^2.
  double r = std::max(r_min, (extent > 0 ? extent : 1.0) / std::sqrt(target));
  double lo = 0, hi = 0;                 // bracket: count(lo) > target > count(hi)
  double prev_r = 0, prev_count = 0;
  double best_err = INFINITY;
  for (int it = 0; it < std::max(1, o.max_iterations); ++it) {
    std::vector<int64_t> s = sample_at_radius(P, r, o.seed, [&](float f) {
      report_progress(progress, float(1.0 - std::pow(0.5, it + double(f))));
    });
    const double count = double(s.size());
    const double err = std::fabs(count - target);
    result.iterations = it + 1;
    if (err < best_err) {
      best_err = err;
      result.indices = std::move(s);
      result.radius = r;
    }
    if (err <= o.count_tolerance * target) break;
    if (count > target) lo = std::max(lo, r);
    else hi = hi == 0 ? r : std::min(hi, r);
    // Safeguarded secant in log-log: count ~ r^-k, k from the last two passes (2 at first).
    double k = 2;
    if (prev_r > 0 && prev_count > 0 && count > 0 && prev_r != r && prev_count != count)
      k = std::clamp(-std::log(count / prev_count) / std::log(r / prev_r), 0.5, 4.0);
    prev_r = r;
    prev_count = count;
    double next = r * std::pow(std::max(count, 1.0) / target, 1.0 / k);
    if (lo > 0 && hi > 0 && !(next > lo && next < hi)) next = std::sqrt(lo * hi);
    if (lo > 0 && hi == 0 && next <= lo) next = lo * 2;
    if (hi > 0 && lo == 0 && next >= hi) next = hi / 2;
    next = std::max(next, r_min);
    if (next == r || (lo > 0 && hi > 0 && hi / lo < 1 + 1e-12)) break;  // no radius does better
    r = next;
  }
  report_progress(progress, 1.f);
  return result;
}

}  // namespace rq
