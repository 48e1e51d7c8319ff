// Spatial index over a point cloud: k nearest neighbours, radius search, nearest point.
//
// The index keeps its own copy of the points, reordered along a Morton curve so that
// neighbouring points sit together in memory (and batch queries are answered in that order).
// Two engines sit behind the same interface (src/detail/): a nanoflann k-d tree and an Embree
// BVH with point-query callbacks; docs/benchmarks.md says which is faster and so the default.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "reliquary/types.h"

namespace rq {

namespace detail {
class PointSearch;
}

// Row-major #Q by k matrices: numpy's layout.
using RowMatXi = Eigen::Matrix<int32_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

enum class PointIndexBackend {
  automatic,  // the faster engine for kNN (nanoflann, see docs/benchmarks.md)
  nanoflann,  // k-d tree, leaves of at most 10 points
  embree,     // Embree BVH over zero-size boxes, rtcPointQuery with a kNN callback
};

struct PointIndexOptions {
  PointIndexBackend backend = PointIndexBackend::automatic;
};

// Neighbours of one query, sorted by ascending distance.
struct Neighbours {
  std::vector<int32_t> indices;  // into the indexed points
  std::vector<float> distances;  // Euclidean (not squared)
};

// k nearest neighbours of #Q queries.
//   indices    #Q by k int32, row i sorted by ascending distance
//   distances  #Q by k float32, Euclidean (not squared)
struct KnnResult {
  RowMatXi indices;
  RowMatXf distances;
};

// Nearest indexed point of each of #Q queries.
//   indices    #Q int32
//   distances  #Q float32, Euclidean
struct NearestResult {
  VecXi indices;
  VecXf distances;
};

// An immutable index over P (#P by 3 float32). Thread-safe for concurrent queries.
//
// Self-matches: a query that is itself an indexed point finds that point at distance 0, so
// knn(P, k) returns the point itself in column 0 (unless an exact duplicate of it is listed
// first: ties are in no guaranteed order). Use k + 1 and drop column 0 for "other" points.
//
// Errors (std::invalid_argument): a non-finite row in P or in a query (the message names the
// row), k < 1, k greater than the number of indexed points, nearest() on an empty index.
class PointIndex {
 public:
  explicit PointIndex(const Eigen::Ref<const RowMatX3f>& P, const PointIndexOptions& options = {});
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;

  Eigen::Index size() const { return static_cast<Eigen::Index>(order_.size()); }
  PointIndexBackend backend() const { return backend_; }

  // One query: writes min(k, size()) neighbours sorted ascending; returns how many.
  // `indices`/`distances` must hold k entries. Distances are Euclidean.
  int knn(const Eigen::Vector3f& q, int k, int32_t* indices, float* distances) const;

  // Q  #Q by 3 queries, answered in parallel (TBB); progress between batches.
  KnnResult knn(const Eigen::Ref<const RowMatX3f>& Q, int k, const ProgressCallback& progress = {}) const;

  // All indexed points p with |p - q| <= r, sorted by ascending distance. r >= 0.
  Neighbours radius_search(const Eigen::Vector3f& q, float r) const;

  // Nearest indexed point of each query (k = 1).
  NearestResult nearest(const Eigen::Ref<const RowMatX3f>& Q, const ProgressCallback& progress = {}) const;

  // For algorithms that run over all points in the index's memory order (cache-friendly):
  // order()[j] is the original index of the j-th point in that order.
  const std::vector<int32_t>& order() const { return order_; }

 private:
  std::vector<float> points_;    // 3 * size(), in Morton order
  std::vector<int32_t> order_;   // Morton slot -> original index
  std::unique_ptr<detail::PointSearch> search_;
  PointIndexBackend backend_;
};

// Throws std::invalid_argument naming the first non-finite row of `P`, called `what`.
void require_finite_rows(const Eigen::Ref<const RowMatX3f>& P, const char* what);

}  // namespace rq
