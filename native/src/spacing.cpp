#include "reliquary/spacing.h"

#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "detail/point_grid.h"
#include "detail/timed_batches.h"
#include "reliquary/point_index.h"

namespace rq {

namespace {

void check_counts(int k, Eigen::Index n) {
  if (k < 1) throw std::invalid_argument("k: expected at least 1, got " + std::to_string(k));
  if (n <= k)
    throw std::invalid_argument("positions: " + std::to_string(k) + " neighbours per point need at least " +
                                std::to_string(k + 1) + " points, got " + std::to_string(n));
}

// Mean distance of each point to its k nearest others (column 0, the point itself, dropped;
// with exact duplicates column 0 is a twin at distance 0 instead: the same distances).
VecXf mean_neighbour_distances(const PointIndex& index, const Eigen::Ref<const RowMatX3f>& P, int k,
                               const ProgressCallback& progress) {
  const Eigen::Index n = P.rows();
  VecXf mean(n);
  detail::TimedBatches batches(n);  // ~0.1 s each: cancel lands whatever k costs
  for (Eigen::Index start = 0, end; start < n; start = end) {
    end = batches.next(start);
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(start, end, 1), [&](const auto& r) {
      std::vector<int32_t> idx(k + 1);
      std::vector<float> dist(k + 1);
      for (Eigen::Index j = r.begin(); j < r.end(); ++j) {
        // Walk the index's memory order: neighbouring queries touch the same tree nodes.
        const Eigen::Index i = index.order()[j];
        index.knn(P.row(i).transpose(), k + 1, idx.data(), dist.data());
        double s = 0;
        for (int c = 1; c <= k; ++c) s += dist[c];
        mean[i] = float(s / k);
      }
    });
    report_progress(progress, float(end) / float(n));
  }
  return mean;
}

// The queried rows: all, or `max_queries` evenly strided ones.
Eigen::Index query_count(Eigen::Index n, long long max_queries) {
  return max_queries == 0 ? n : Eigen::Index(std::min<long long>(n, max_queries));
}
inline Eigen::Index query_row(Eigen::Index q, Eigen::Index queries, Eigen::Index n) {
  return Eigen::Index((__int128)q * n / queries);
}

// The k smallest distances seen (ascending), for one query.
struct Nearest {
  int k, count = 0;
  double d[64];
  explicit Nearest(int k_) : k(k_) {}
  void offer(double x) {
    if (count == k && x >= d[k - 1]) return;
    int s = count < k ? count++ : k - 1;
    while (s > 0 && d[s - 1] > x) {
      d[s] = d[s - 1];
      --s;
    }
    d[s] = x;
  }
  double mean() const {
    double t = 0;
    for (int c = 0; c < k; ++c) t += d[c];
    return t / k;
  }
};

// Mean distance of row i to its k nearest others by the index (with `distinct`, points within
// `tiny` of it are skipped); false when there are fewer than k.
bool indexed_mean(const PointIndex& index, const Eigen::Ref<const RowMatX3f>& P, Eigen::Index i, int k,
                  bool distinct, double tiny, double& out) {
  const Eigen::Index n = index.size();
  int m = int(std::min<Eigen::Index>(n, k + 1));
  std::vector<int32_t> idx;
  std::vector<float> dist;
  while (true) {
    idx.resize(m);
    dist.resize(m);
    const int got = index.knn(P.row(i).transpose(), m, idx.data(), dist.data());
    // Without `distinct`: drop the point itself, or column 0 (a twin at distance 0) when ties
    // pushed it out, as the all-points path does.
    int self = 0;
    while (self < got && idx[self] != int32_t(i)) ++self;
    if (self == got) self = 0;
    Nearest best(k);
    for (int c = 0; c < got; ++c)
      if (distinct ? double(dist[c]) > tiny : c != self) best.offer(dist[c]);
    if (best.count == k) {
      out = best.mean();
      return true;
    }
    if (m == n) return false;
    m = int(std::min<Eigen::Index>(n, 2 * Eigen::Index(m)));
  }
}

void check_sampled(const SpacingOptions& o) {
  if (o.k > 64) throw std::invalid_argument("k: expected at most 64 with max_queries or ignore_duplicates, got " +
                                            std::to_string(o.k));
  if (o.max_queries < 0)
    throw std::invalid_argument("max_queries: expected >= 0 (0 = all points), got " + std::to_string(o.max_queries));
}

// The robust mean of the per-point distances (negative = left out): values above
// kFarFactor x their median are far outliers and do not count. One point 1 km off must not
// turn a 5 mm spacing into metres.
constexpr double kFarFactor = 10.0;

double finish(std::vector<double> d) {
  d.erase(std::remove_if(d.begin(), d.end(), [](double x) { return !(x >= 0); }), d.end());
  if (d.empty()) throw std::invalid_argument("mean_spacing: no point has " + std::string("distinct neighbours"));
  std::vector<double> sorted = d;
  auto mid = sorted.begin() + sorted.size() / 2;
  std::nth_element(sorted.begin(), mid, sorted.end());
  const double limit = kFarFactor * *mid;
  double sum = 0;
  long long count = 0;
  for (double x : d)
    if (x <= limit) {
      sum += x;
      ++count;
    }
  return count ? sum / double(count) : *mid;
}

double diagonal(const Eigen::Ref<const RowMatX3f>& P, Eigen::Array3d& lo, Eigen::Array3d& hi) {
  using B = std::pair<Eigen::Array3d, Eigen::Array3d>;
  const B b = tbb::parallel_reduce(
      tbb::blocked_range<Eigen::Index>(0, P.rows(), 1 << 15),
      B(Eigen::Array3d::Constant(1e300), Eigen::Array3d::Constant(-1e300)),
      [&](const tbb::blocked_range<Eigen::Index>& r, B acc) {
        for (Eigen::Index i = r.begin(); i < r.end(); ++i) {
          const Eigen::Array3d p = P.row(i).transpose().cast<double>().array();
          acc.first = acc.first.min(p);
          acc.second = acc.second.max(p);
        }
        return acc;
      },
      [](const B& x, const B& y) { return B(x.first.min(y.first), x.second.max(y.second)); });
  lo = b.first;
  hi = b.second;
  return (hi - lo).matrix().norm();
}

// Subsampled or duplicate-free spacing without a search tree: only the cells (of about the
// volume per point) around the queries are filled; a query whose k-th neighbour may lie beyond
// its 27 cells asks a PointIndex instead (built only then).
double sparse_mean_spacing(const Eigen::Ref<const RowMatX3f>& P, const SpacingOptions& o,
                           const ProgressCallback& progress) {
  const Eigen::Index n = P.rows();
  const int k = o.k;
  const Eigen::Index queries = query_count(n, o.max_queries);
  Eigen::Array3d lo, hi;
  const double diag = diagonal(P, lo, hi);
  if (!(diag > 0)) {
    if (o.ignore_duplicates) throw std::invalid_argument("mean_spacing: all points coincide");
    return 0.0;
  }
  const double tiny = diag * 1e-9;
  // Cell size from the volume per point, thin extents clamped (flat or linear clouds).
  const Eigen::Array3d ext = (hi - lo).max(diag * 1e-3);
  const double cell = std::max(std::cbrt(ext.prod() / double(n)), diag * 2e-6);
  const double inv = 1.0 / cell;
  int64_t dims[3];
  for (int a = 0; a < 3; ++a) dims[a] = int64_t(std::floor((hi[a] - lo[a]) * inv)) + 3;  // +-1 margin
  auto coord = [&](const Eigen::Vector3f& p, int a) { return int64_t(std::floor((double(p[a]) - lo[a]) * inv)) + 1; };
  auto key = [&](int64_t x, int64_t y, int64_t z) { return uint64_t(x + dims[0] * (y + dims[1] * z)); };

  std::vector<uint64_t> want(size_t(queries) * 27);
  tbb::parallel_for(Eigen::Index(0), queries, [&](Eigen::Index q) {
    const Eigen::Vector3f p = P.row(query_row(q, queries, n)).transpose();
    const int64_t x = coord(p, 0), y = coord(p, 1), z = coord(p, 2);
    int s = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) want[size_t(q) * 27 + s++] = key(x + dx, y + dy, z + dz);
  });
  tbb::parallel_sort(want.begin(), want.end());
  want.erase(std::unique(want.begin(), want.end()), want.end());
  detail::CellTable table;
  table.build(want);
  const size_t cells = want.size();
  std::vector<int32_t> cell_of(n);
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 1 << 14), [&](const auto& r) {
    for (Eigen::Index i = r.begin(); i < r.end(); ++i) {
      const Eigen::Vector3f p = P.row(i).transpose();
      cell_of[i] = int32_t(table.find(key(coord(p, 0), coord(p, 1), coord(p, 2))));
    }
  });
  std::vector<int64_t> start(cells + 1, 0);
  for (Eigen::Index i = 0; i < n; ++i)
    if (cell_of[i] >= 0) ++start[size_t(cell_of[i]) + 1];
  for (size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  std::vector<int32_t> members(static_cast<size_t>(start[cells]));
  {
    std::vector<int64_t> fill(start.begin(), start.end() - 1);
    for (Eigen::Index i = 0; i < n; ++i)
      if (cell_of[i] >= 0) members[size_t(fill[size_t(cell_of[i])]++)] = int32_t(i);
  }
  std::vector<double> mean(queries, -1.0);
  std::vector<uint8_t> unresolved(queries, 0);
  const double tiny2 = tiny * tiny;
  tbb::parallel_for(Eigen::Index(0), queries, [&](Eigen::Index q) {
    const Eigen::Index i = query_row(q, queries, n);
    const Eigen::Vector3d pi = P.row(i).transpose().cast<double>();
    const int64_t x = coord(P.row(i).transpose(), 0), y = coord(P.row(i).transpose(), 1),
                  z = coord(P.row(i).transpose(), 2);
    Nearest best(k);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int64_t c = table.find(key(x + dx, y + dy, z + dz));
          for (int64_t t = start[c]; t < start[c + 1]; ++t) {
            const int32_t j = members[size_t(t)];
            if (j == i) continue;
            const double d2 = (P.row(j).transpose().cast<double>() - pi).squaredNorm();
            if (o.ignore_duplicates && d2 <= tiny2) continue;
            best.offer(d2);
          }
        }
    // Exact when the k-th is within one cell: every point that near lies in the 27 cells.
    if (best.count == k && best.d[k - 1] <= cell * cell) {
      double t = 0;
      for (int c = 0; c < k; ++c) t += std::sqrt(best.d[c]);
      mean[q] = t / k;
    } else {
      unresolved[q] = 1;
    }
  });
  report_progress(progress, 0.5f);
  std::unique_ptr<PointIndex> index;
  for (Eigen::Index q = 0; q < queries; ++q)
    if (unresolved[q] && !index) index = std::make_unique<PointIndex>(P);
  if (index)
    tbb::parallel_for(Eigen::Index(0), queries, [&](Eigen::Index q) {
      double m;
      if (unresolved[q] && indexed_mean(*index, P, query_row(q, queries, n), k, o.ignore_duplicates, tiny, m))
        mean[q] = m;
    });
  report_progress(progress, 1.f);
  return finish(mean);
}

}  // namespace

float mean_spacing(const PointIndex& index, const Eigen::Ref<const RowMatX3f>& P, const SpacingOptions& options,
                   const ProgressCallback& progress) {
  check_counts(options.k, P.rows());
  if (index.size() != P.rows())
    throw std::invalid_argument("mean_spacing: the index holds " + std::to_string(index.size()) +
                                " points but P has " + std::to_string(P.rows()));
  if (options.max_queries != 0 || options.ignore_duplicates) {
    check_sampled(options);
    const Eigen::Index n = P.rows(), queries = query_count(n, options.max_queries);
    Eigen::Array3d lo, hi;
    const double tiny = diagonal(P, lo, hi) * 1e-9;
    std::vector<double> mean(queries, -1.0);
    tbb::parallel_for(Eigen::Index(0), queries, [&](Eigen::Index q) {
      double m;
      if (indexed_mean(index, P, query_row(q, queries, n), options.k, options.ignore_duplicates, tiny, m)) mean[q] = m;
    });
    report_progress(progress, 1.f);
    return float(finish(mean));
  }
  const VecXf d = mean_neighbour_distances(index, P, options.k, progress);
  return float(finish(std::vector<double>(d.data(), d.data() + d.size())));
}

float mean_spacing(const Eigen::Ref<const RowMatX3f>& P, const SpacingOptions& options,
                   const ProgressCallback& progress) {
  check_counts(options.k, P.rows());
  if (options.max_queries != 0 || options.ignore_duplicates) {
    check_sampled(options);
    require_finite_rows(P, "positions");
    return float(sparse_mean_spacing(P, options, progress));
  }
  PointIndex index(P);
  return mean_spacing(index, P, options, progress);
}

std::vector<uint8_t> statistical_outlier_mask(const Eigen::Ref<const RowMatX3f>& P, const OutlierOptions& options,
                                              const ProgressCallback& progress) {
  check_counts(options.k, P.rows());
  if (!(options.std_ratio >= 0.f) || !std::isfinite(options.std_ratio))
    throw std::invalid_argument("std_ratio: expected a finite value >= 0, got " + std::to_string(options.std_ratio));
  PointIndex index(P);
  const VecXf d = mean_neighbour_distances(index, P, options.k, progress);
  const Eigen::Index n = P.rows();
  const Eigen::VectorXd dd = d.cast<double>();
  const double mu = dd.mean();
  const double sigma = n > 1 ? std::sqrt((dd.array() - mu).square().sum() / double(n - 1)) : 0.0;
  const double threshold = mu + double(options.std_ratio) * sigma;
  std::vector<uint8_t> keep(n);
  for (Eigen::Index i = 0; i < n; ++i) keep[i] = double(d[i]) <= threshold ? 1 : 0;
  return keep;
}

}  // namespace rq
