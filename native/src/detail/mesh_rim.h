// Whether a closest point lies on the boundary of a mesh (Turk & Levoy 1994, "Zippered polygon
// meshes": pairs ending on a mesh boundary are rejected, since across a hole the closest point
// is the hole's rim, not the surface that is missing). Shared by ICP and CSRBF.
#pragma once
#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "reliquary/types.h"

namespace rq::detail {

class MeshRim {
 public:
  // F  #F by 3 faces with indices < n_vertices (validated by the caller)
  MeshRim(const Eigen::Ref<const RowMatX3i>& F, Eigen::Index n_vertices) : edge_(F.rows() * 3, 0), vertex_(n_vertices, 0) {
    std::unordered_map<uint64_t, int> count;
    count.reserve(size_t(F.rows()) * 3);
    auto key = [](int a, int b) { return (uint64_t(uint32_t(std::min(a, b))) << 32) | uint32_t(std::max(a, b)); };
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) ++count[key(F(f, (k + 1) % 3), F(f, (k + 2) % 3))];
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = F(f, (k + 1) % 3), b = F(f, (k + 2) % 3);
        if (count[key(a, b)] == 1) {
          edge_[size_t(f) * 3 + k] = 1;  // the edge opposite corner k
          vertex_[a] = vertex_[b] = 1;
        }
      }
  }
  // Closest point on triangle t with barycentrics w: on a boundary edge or boundary vertex?
  bool on_rim(const Eigen::Ref<const RowMatX3i>& F, int t, const Eigen::Vector3f& w) const {
    int zeros = 0, last = -1;
    for (int k = 0; k < 3; ++k)
      if (w(k) <= 1e-6f) { ++zeros; last = k; }
    if (zeros == 0) return false;
    if (zeros == 1) return edge_[size_t(t) * 3 + last] != 0;
    for (int k = 0; k < 3; ++k)
      if (w(k) > 1e-6f) return vertex_[F(t, k)] != 0;
    return false;
  }

 private:
  std::vector<uint8_t> edge_, vertex_;
};

}  // namespace rq::detail
