#include "reliquary/point_index.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "detail/point_search.h"
#include "detail/timed_batches.h"

namespace rq {

namespace {

// Spreads the low 10 bits of v to every third bit.
inline uint32_t spread_bits(uint32_t v) {
  v &= 0x3ff;
  v = (v | (v << 16)) & 0x030000ff;
  v = (v | (v << 8)) & 0x0300f00f;
  v = (v | (v << 4)) & 0x030c30c3;
  v = (v | (v << 2)) & 0x09249249;
  return v;
}

// Morton order of the rows of P (30-bit codes over the bounding box): near points, near slots.
std::vector<int32_t> morton_order(const Eigen::Ref<const RowMatX3f>& P) {
  const Eigen::Index n = P.rows();
  std::vector<int32_t> order(n);
  if (n == 0) return order;
  const Eigen::Vector3f lo = P.colwise().minCoeff(), hi = P.colwise().maxCoeff();
  const float extent = std::max((hi - lo).maxCoeff(), 1e-30f);
  const float scale = 1023.f / extent;
  std::vector<uint64_t> keys(n);
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 1 << 14), [&](const auto& r) {
    for (Eigen::Index i = r.begin(); i < r.end(); ++i) {
      uint32_t c = 0;
      for (int d = 0; d < 3; ++d) c |= spread_bits(uint32_t((P(i, d) - lo[d]) * scale)) << d;
      keys[i] = (uint64_t(c) << 32) | uint64_t(uint32_t(i));
    }
  });
  tbb::parallel_sort(keys.begin(), keys.end());
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 1 << 16), [&](const auto& r) {
    for (Eigen::Index i = r.begin(); i < r.end(); ++i) order[i] = int32_t(uint32_t(keys[i]));
  });
  return order;
}

void check_k(int k, Eigen::Index n) {
  if (k < 1) throw std::invalid_argument("k: expected at least 1, got " + std::to_string(k));
  if (k > n)
    throw std::invalid_argument("k: " + std::to_string(k) + " neighbours asked but the index holds only " +
                                std::to_string(n) + " points");
}

// Runs body(i) for i in [0, m) in parallel batches, reporting progress between batches.
template <class Body>
void batched(Eigen::Index m, const ProgressCallback& progress, Body&& body) {
  detail::TimedBatches batches(m);  // ~0.1 s each: cancel lands whatever k costs
  for (Eigen::Index start = 0, end; start < m; start = end) {
    end = batches.next(start);
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(start, end, 1), [&](const auto& r) {
      for (Eigen::Index i = r.begin(); i < r.end(); ++i) body(i);
    });
    report_progress(progress, float(end) / float(m));
  }
}

}  // namespace

void require_finite_rows(const Eigen::Ref<const RowMatX3f>& P, const char* what) {
  if (P.allFinite()) return;
  Eigen::Index first = -1, count = 0;
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    if (!P.row(i).allFinite()) {
      if (first < 0) first = i;
      ++count;
    }
  throw std::invalid_argument(std::string(what) + ": row " + std::to_string(first) +
                              " is not finite (NaN or inf); " + std::to_string(count) +
                              " such rows, drop them first");
}

PointIndex::PointIndex(const Eigen::Ref<const RowMatX3f>& P, const PointIndexOptions& options) {
  require_finite_rows(P, "positions");
  if (P.rows() > Eigen::Index(INT32_MAX))
    throw std::invalid_argument("positions: at most 2^31 - 1 points, got " + std::to_string(P.rows()));
  order_ = morton_order(P);
  const Eigen::Index n = P.rows();
  points_.resize(3 * std::size_t(n));
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 1 << 14), [&](const auto& r) {
    for (Eigen::Index j = r.begin(); j < r.end(); ++j)
      for (int d = 0; d < 3; ++d) points_[3 * j + d] = P(order_[j], d);
  });
  backend_ = options.backend == PointIndexBackend::automatic ? PointIndexBackend::nanoflann : options.backend;
  search_ = backend_ == PointIndexBackend::embree ? detail::make_embree_search(points_.data(), n)
                                                  : detail::make_nanoflann_search(points_.data(), n);
}

PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

int PointIndex::knn(const Eigen::Vector3f& q, int k, int32_t* indices, float* distances) const {
  check_k(k, size());
  if (!q.allFinite()) throw std::invalid_argument("query: not finite (NaN or inf)");
  static_assert(sizeof(uint32_t) == sizeof(int32_t));
  auto* slots = reinterpret_cast<uint32_t*>(indices);
  const int found = search_->knn(q.data(), k, slots, distances);
  for (int j = 0; j < found; ++j) {
    indices[j] = order_[slots[j]];
    distances[j] = std::sqrt(distances[j]);
  }
  return found;
}

KnnResult PointIndex::knn(const Eigen::Ref<const RowMatX3f>& Q, int k, const ProgressCallback& progress) const {
  check_k(k, size());
  require_finite_rows(Q, "queries");
  const Eigen::Index m = Q.rows();
  KnnResult out;
  out.indices.resize(m, k);
  out.distances.resize(m, k);
  // Answer queries in Morton order: consecutive queries then walk the same tree branches.
  const std::vector<int32_t> qorder = m > 4096 ? morton_order(Q) : std::vector<int32_t>();
  batched(m, progress, [&](Eigen::Index j) {
    const Eigen::Index i = qorder.empty() ? j : qorder[j];
    const Eigen::Vector3f q = Q.row(i).transpose();
    int32_t* idx = out.indices.row(i).data();
    float* dist = out.distances.row(i).data();
    auto* slots = reinterpret_cast<uint32_t*>(idx);
    search_->knn(q.data(), k, slots, dist);
    for (int c = 0; c < k; ++c) {
      idx[c] = order_[slots[c]];
      dist[c] = std::sqrt(dist[c]);
    }
  });
  return out;
}

Neighbours PointIndex::radius_search(const Eigen::Vector3f& q, float r) const {
  if (!(r >= 0.f) || !std::isfinite(r)) throw std::invalid_argument("radius: expected a finite r >= 0, got " + std::to_string(r));
  if (!q.allFinite()) throw std::invalid_argument("query: not finite (NaN or inf)");
  std::vector<std::pair<uint32_t, float>> found;
  search_->radius(q.data(), r * r, found);
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.second < b.second || (a.second == b.second && a.first < b.first);
  });
  Neighbours out;
  out.indices.reserve(found.size());
  out.distances.reserve(found.size());
  for (const auto& [slot, d2] : found) {
    out.indices.push_back(order_[slot]);
    out.distances.push_back(std::sqrt(d2));
  }
  return out;
}

NearestResult PointIndex::nearest(const Eigen::Ref<const RowMatX3f>& Q, const ProgressCallback& progress) const {
  if (size() == 0 && Q.rows() > 0) throw std::invalid_argument("nearest: the index is empty");
  KnnResult r = Q.rows() ? knn(Q, 1, progress) : KnnResult{RowMatXi(0, 1), RowMatXf(0, 1)};
  NearestResult out;
  out.indices = Eigen::Map<VecXi>(r.indices.data(), Q.rows());
  out.distances = Eigen::Map<VecXf>(r.distances.data(), Q.rows());
  return out;
}

}  // namespace rq
