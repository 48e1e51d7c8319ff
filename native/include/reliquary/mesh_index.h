// A spatial index over a triangle mesh: closest points on the surface and ray casts.
//
// Backed by Embree (BVH, rtcPointQuery and rtcIntersect1/16) and TBB for the parallel batches;
// both stay in src/detail. Used by the TLS simulator, the evaluator (distances between meshes)
// and the registration steps of hole filling (closest points, paper section 3.4).
#pragma once
#include <limits>
#include <memory>

#include <Eigen/Geometry>

#include "reliquary/types.h"

namespace rq {

namespace detail {
class EmbreeMesh;
}

// Closest points on the surface, one per query.
//   points        #Q by 3 closest surface points
//   distances     #Q Euclidean distances (inf when no triangle lies within max_distance,
//                 or the query is not finite)
//   triangles     #Q triangle ids (-1 when none)
//   barycentrics  #Q by 3 weights (w0, w1, w2): point = w0 V(F(t,0)) + w1 V(F(t,1)) + w2 V(F(t,2))
struct ClosestPoints {
  RowMatX3f points;
  VecXf distances;
  VecXi triangles;
  RowMatX3f barycentrics;
};

// First hits of rays, one per ray.
//   distances     #R ray parameter t of the hit (inf for a miss); with unit directions, metres
//   triangles     #R triangle ids (-1 for a miss)
//   barycentrics  #R by 3 weights as in ClosestPoints (zero for a miss)
struct RayHits {
  VecXf distances;
  VecXi triangles;
  RowMatX3f barycentrics;
};

struct ClosestPointOptions {
  float max_distance = std::numeric_limits<float>::infinity();  // metres; farther = no result
  bool parallel = true;                                          // TBB over the queries
};

struct RayCastOptions {
  float t_min = 0.f;                                        // ignore hits nearer than this
  float t_max = std::numeric_limits<float>::infinity();     // ignore hits farther than this
  bool parallel = true;                                     // TBB over the rays
};

// Spatial index over a triangle mesh.
//   V  #V by 3 vertex positions (finite)
//   F  #F by 3 vertex indices in [0, #V)
// Degenerate triangles are allowed (never hit by rays, still found by closest-point queries).
// An empty mesh is allowed: every query misses. Thread-safe for concurrent queries.
class MeshIndex {
 public:
  MeshIndex(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F);
  ~MeshIndex();
  MeshIndex(MeshIndex&&) noexcept;
  MeshIndex& operator=(MeshIndex&&) noexcept;
  MeshIndex(const MeshIndex&) = delete;
  MeshIndex& operator=(const MeshIndex&) = delete;

  Eigen::Index num_vertices() const;
  Eigen::Index num_triangles() const;

  // Closest point on the surface to each query point.  Q  #Q by 3.
  ClosestPoints closest_points(const Eigen::Ref<const RowMatX3f>& Q, const ClosestPointOptions& options = {},
                               const ProgressCallback& progress = {}) const;

  // Casts one ray per row.  O  #R by 3 origins, D  #R by 3 directions (need not be unit; a zero
  // or non-finite ray misses). Hits with t in [t_min, t_max] count.
  RayHits ray_cast(const Eigen::Ref<const RowMatX3f>& O, const Eigen::Ref<const RowMatX3f>& D,
                   const RayCastOptions& options = {}, const ProgressCallback& progress = {}) const;

  // Single queries (no allocation; for callers running their own parallel loops).
  struct Closest {
    Eigen::Vector3f point = Eigen::Vector3f::Zero();
    float distance = std::numeric_limits<float>::infinity();
    int32_t triangle = -1;
    Eigen::Vector3f barycentric = Eigen::Vector3f::Zero();
  };
  Closest closest_point(const Eigen::Vector3f& q,
                        float max_distance = std::numeric_limits<float>::infinity()) const;

  struct Hit {
    float distance = std::numeric_limits<float>::infinity();
    int32_t triangle = -1;
    Eigen::Vector3f barycentric = Eigen::Vector3f::Zero();
  };
  Hit first_hit(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float t_min = 0.f,
                float t_max = std::numeric_limits<float>::infinity()) const;

  // Casts `n` rays from contiguous xyz arrays into the output arrays, serially, in packets of 16
  // (fast for coherent rays such as one scan line). bary may be null.
  void ray_cast_packet(const float* origins, const float* directions, size_t n, float t_min,
                       float t_max, float* distances, int32_t* triangles, float* bary) const;

 private:
  std::unique_ptr<detail::EmbreeMesh> impl_;
};

}  // namespace rq
