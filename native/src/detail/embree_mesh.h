// Embree scene over one triangle mesh (private to the library; see reliquary/mesh_index.h).
#pragma once
#include <embree3/rtcore.h>

#include <vector>

#include "reliquary/types.h"

namespace rq::detail {

// The process-wide Embree device (created on first use, thread-safe).
RTCDevice embree_device();

// Closest point to p on triangle (a, b, c), in double; returns the point and writes the
// barycentric weights of a, b, c. Handles degenerate triangles.
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                          Eigen::Vector3d& bary);

class EmbreeMesh {
 public:
  EmbreeMesh(const float* V, size_t nv, const int32_t* F, size_t nf);
  ~EmbreeMesh();
  EmbreeMesh(const EmbreeMesh&) = delete;
  EmbreeMesh& operator=(const EmbreeMesh&) = delete;

  RTCScene scene() const { return scene_; }
  size_t num_vertices() const { return nv_; }
  size_t num_triangles() const { return nf_; }
  Eigen::Vector3d vertex(size_t i) const {
    return {vertices_[3 * i], vertices_[3 * i + 1], vertices_[3 * i + 2]};
  }
  const uint32_t* triangle(size_t t) const { return &indices_[3 * t]; }
  bool packets16() const { return packets16_; }

 private:
  std::vector<float> vertices_;    // 3 * nv + 1 (Embree reads 16 bytes at the last vertex)
  std::vector<uint32_t> indices_;  // 3 * nf
  size_t nv_ = 0, nf_ = 0;
  RTCScene scene_ = nullptr;
  bool packets16_ = false;
};

}  // namespace rq::detail
