#include "reliquary/mesh_simplify.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>
#include <meshoptimizer.h>

namespace rq {

SimplifyResult simplify_mesh(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                             const SimplifyOptions& o, const ProgressCallback& progress) {
  const std::string name = "simplify_mesh: ";
  if (V.rows() == 0 || F.rows() == 0)
    throw std::invalid_argument(name + "the mesh is empty (" + std::to_string(V.rows()) + " vertices, " +
                                std::to_string(F.rows()) + " triangles)");
  if (!V.allFinite()) throw std::invalid_argument(name + "the vertices contain NaN or inf");
  if (F.minCoeff() < 0 || F.maxCoeff() >= V.rows())
    throw std::invalid_argument(name + "triangle indices must be in 0.." + std::to_string(V.rows() - 1) +
                                ", got " + std::to_string(F.minCoeff()) + ".." + std::to_string(F.maxCoeff()));
  if (o.target_faces < 1)
    throw std::invalid_argument(name + "target_faces must be at least 1, got " + std::to_string(o.target_faces));
  if (!(o.max_error >= 0) || !std::isfinite(o.max_error))
    throw std::invalid_argument(name + "max_error must be a finite number >= 0");
  report_progress(progress, 0.0f);

  const size_t n = static_cast<size_t>(V.rows());
  const RowMatX3f Vc = V;  // contiguous rows, whatever V's stride (meshoptimizer reads a packed array)
  std::vector<unsigned int> in(F.size()), out(F.size());
  for (Eigen::Index i = 0; i < F.rows(); ++i)
    for (int j = 0; j < 3; ++j) in[3 * i + j] = static_cast<unsigned int>(F(i, j));
  // meshoptimizer measures error relative to the mesh's extent
  const float scale = meshopt_simplifyScale(Vc.data(), n, 3 * sizeof(float));
  const float relative = o.max_error > 0 && scale > 0 ? static_cast<float>(o.max_error / scale) : 1e30f;
  float result_error = 0;
  const size_t target = static_cast<size_t>(std::min<int64_t>(o.target_faces, F.rows())) * 3;
  const size_t count = meshopt_simplify(out.data(), in.data(), in.size(), Vc.data(), n, 3 * sizeof(float), target,
                                        relative, o.lock_border ? meshopt_SimplifyLockBorder : 0, &result_error);

  // keep the used vertices, in their input order; drop triangles that collapsed, and the second
  // of two triangles on the same three vertices (a fold the collapses flattened: kept twice,
  // its edges would be non-manifold)
  std::vector<int32_t> remap(n, -1);
  std::vector<int32_t> kept;
  std::vector<int32_t> faces;
  faces.reserve(count);
  std::vector<std::array<unsigned, 3>> seen;
  seen.reserve(count / 3);
  for (size_t t = 0; t + 2 < count; t += 3) {
    const unsigned a = out[t], b = out[t + 1], c = out[t + 2];
    if (a == b || b == c || a == c) continue;
    std::array<unsigned, 3> key{a, b, c};
    std::sort(key.begin(), key.end());
    seen.push_back(key);
  }
  std::vector<size_t> order(seen.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t x, size_t y) { return seen[x] != seen[y] ? seen[x] < seen[y] : x < y; });
  std::vector<char> duplicate(seen.size(), 0);
  for (size_t i = 1; i < order.size(); ++i) duplicate[order[i]] = seen[order[i]] == seen[order[i - 1]];
  std::vector<std::array<unsigned, 3>> tri;
  tri.reserve(seen.size());
  size_t face = 0;
  for (size_t t = 0; t + 2 < count; t += 3) {
    const unsigned a = out[t], b = out[t + 1], c = out[t + 2];
    if (a == b || b == c || a == c) continue;
    if (!duplicate[face++]) tri.push_back({a, b, c});
  }
  // meshoptimizer does not test the link condition, so a collapse can leave an edge with three
  // triangles: keep triangles largest first while each of their edges has fewer than two kept
  std::vector<double> area(tri.size());
  for (size_t i = 0; i < tri.size(); ++i) {
    const Eigen::Vector3f p = V.row(tri[i][0]), q = V.row(tri[i][1]), w = V.row(tri[i][2]);
    area[i] = (q - p).cross(w - p).norm();
  }
  std::vector<size_t> by_area(tri.size());
  for (size_t i = 0; i < by_area.size(); ++i) by_area[i] = i;
  std::stable_sort(by_area.begin(), by_area.end(), [&](size_t x, size_t y) { return area[x] > area[y]; });
  // (a triangle is also left out when a kept one already runs along one of its edges in the same
  // direction: two such triangles would be a fold with inconsistent orientation)
  std::unordered_map<uint64_t, int> edge_faces;
  std::unordered_map<uint64_t, char> directed;
  edge_faces.reserve(tri.size() * 2);
  directed.reserve(tri.size() * 3);
  auto edge = [](unsigned a, unsigned b) { return (uint64_t(std::min(a, b)) << 32) | std::max(a, b); };
  auto half = [](unsigned a, unsigned b) { return (uint64_t(a) << 32) | b; };
  std::vector<char> keep(tri.size(), 0);
  for (size_t i : by_area) {
    const auto& t = tri[i];
    const uint64_t e[3] = {edge(t[0], t[1]), edge(t[1], t[2]), edge(t[2], t[0])};
    const uint64_t h[3] = {half(t[0], t[1]), half(t[1], t[2]), half(t[2], t[0])};
    bool ok = true;
    for (int j = 0; j < 3 && ok; ++j) {
      auto f = edge_faces.find(e[j]);
      ok = (f == edge_faces.end() || f->second < 2) && directed.find(h[j]) == directed.end();
    }
    if (!ok) continue;
    for (int j = 0; j < 3; ++j) ++edge_faces[e[j]], directed[h[j]] = 1;
    keep[i] = 1;
  }
  int64_t dropped = 0;
  for (size_t i = 0; i < tri.size(); ++i) {
    if (!keep[i]) {
      ++dropped;
      continue;
    }
    for (unsigned v : tri[i]) faces.push_back(static_cast<int32_t>(v));
  }
  for (int32_t v : faces) remap[v] = 0;
  for (size_t v = 0; v < n; ++v)
    if (remap[v] == 0) remap[v] = static_cast<int32_t>(kept.size()), kept.push_back(static_cast<int32_t>(v));

  SimplifyResult r;
  r.vertices.resize(static_cast<Eigen::Index>(kept.size()), 3);
  r.vertex_map.resize(static_cast<Eigen::Index>(kept.size()));
  for (size_t k = 0; k < kept.size(); ++k) {
    r.vertices.row(static_cast<Eigen::Index>(k)) = V.row(kept[k]);
    r.vertex_map(static_cast<Eigen::Index>(k)) = kept[k];
  }
  r.faces.resize(static_cast<Eigen::Index>(faces.size() / 3), 3);
  for (size_t i = 0; i < faces.size(); ++i) r.faces(static_cast<Eigen::Index>(i / 3), i % 3) = remap[faces[i]];
  r.error = static_cast<double>(result_error) * scale;
  r.reached_target = r.faces.rows() <= o.target_faces;
  r.nonmanifold_faces_dropped = dropped;
  report_progress(progress, 1.0f);
  return r;
}

}  // namespace rq
