// Engines behind rq::PointIndex: nanoflann's k-d tree and Embree's BVH with point queries.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace rq::detail {

// Searches a fixed array of 3-float points (not owned; it must outlive the engine).
class PointSearch {
 public:
  virtual ~PointSearch() = default;
  // Up to k nearest points to q, sorted by ascending squared distance; returns how many.
  virtual int knn(const float* q, int k, uint32_t* indices, float* squared_distances) const = 0;
  // All points with squared distance <= r2, unsorted (index, squared distance).
  virtual void radius(const float* q, float r2, std::vector<std::pair<uint32_t, float>>& out) const = 0;
};

std::unique_ptr<PointSearch> make_nanoflann_search(const float* points, std::size_t n);
std::unique_ptr<PointSearch> make_embree_search(const float* points, std::size_t n);

}  // namespace rq::detail
