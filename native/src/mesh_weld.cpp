#include "reliquary/mesh_weld.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "reliquary/point_index.h"

namespace rq {
namespace {

using Edge = std::pair<int32_t, int32_t>;

Edge edge(int32_t a, int32_t b) { return a < b ? Edge{a, b} : Edge{b, a}; }

struct Clusters {
  std::vector<int32_t> parent;
  std::vector<std::vector<int32_t>> pieces;  // per root: the pieces it holds (sorted)

  int32_t find(int32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }
};

// Faces after mapping every vertex to its cluster root; degenerate and repeated faces dropped.
std::vector<std::array<int32_t, 3>> mapped_faces(const Eigen::Ref<const RowMatX3i>& F, Clusters& c,
                                                 int64_t& removed) {
  std::vector<std::array<int32_t, 3>> out;
  out.reserve(F.rows());
  std::vector<std::pair<std::array<int32_t, 3>, int64_t>> keys;
  keys.reserve(F.rows());
  removed = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    std::array<int32_t, 3> t{c.find(F(f, 0)), c.find(F(f, 1)), c.find(F(f, 2))};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++removed;
      continue;
    }
    std::array<int32_t, 3> k = t;
    std::sort(k.begin(), k.end());
    keys.push_back({k, static_cast<int64_t>(out.size())});
    out.push_back(t);
  }
  // a face two pieces both carry (an insert over existing surface) is kept once
  std::sort(keys.begin(), keys.end());
  std::vector<char> keep(out.size(), 1);
  for (size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first) keep[keys[i].second] = 0;
  std::vector<std::array<int32_t, 3>> kept;
  kept.reserve(out.size());
  for (size_t i = 0; i < out.size(); ++i) {
    if (keep[i]) kept.push_back(out[i]);
    else ++removed;
  }
  return kept;
}

// Cluster roots that sit on a non-manifold edge or are a non-manifold (pinched) vertex.
std::vector<int32_t> broken_roots(const std::vector<std::array<int32_t, 3>>& faces, Eigen::Index n_vertices,
                                  const std::vector<char>& welded) {
  std::vector<int32_t> bad;
  std::vector<Edge> edges;
  edges.reserve(3 * faces.size());
  for (const auto& t : faces)
    for (int k = 0; k < 3; ++k) edges.push_back(edge(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i > 2) {
      if (welded[edges[i].first]) bad.push_back(edges[i].first);
      if (welded[edges[i].second]) bad.push_back(edges[i].second);
    }
    i = j;
  }
  // pinched vertices: the faces around a welded vertex must form one fan
  std::vector<int32_t> start(n_vertices + 1, 0);
  for (const auto& t : faces)
    for (int32_t v : t)
      if (welded[v]) ++start[v + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int32_t> incident(start.back()), fill(start.begin(), start.end() - 1);
  for (size_t f = 0; f < faces.size(); ++f)
    for (int32_t v : faces[f])
      if (welded[v]) incident[fill[v]++] = static_cast<int32_t>(f);
  std::vector<int32_t> fan;
  for (Eigen::Index v = 0; v < n_vertices; ++v) {
    const int32_t lo = start[v], hi = start[v + 1];
    if (hi - lo < 2) continue;
    fan.resize(hi - lo);
    std::iota(fan.begin(), fan.end(), 0);
    auto root = [&](int32_t a) {
      while (fan[a] != a) a = fan[a] = fan[fan[a]];
      return a;
    };
    // faces around v sharing a second vertex share an edge through v
    std::vector<std::pair<int32_t, int32_t>> spokes;  // (other vertex, local face)
    for (int32_t i = lo; i < hi; ++i)
      for (int32_t w : faces[incident[i]])
        if (w != v) spokes.push_back({w, i - lo});
    std::sort(spokes.begin(), spokes.end());
    for (size_t i = 1; i < spokes.size(); ++i)
      if (spokes[i].first == spokes[i - 1].first) fan[root(spokes[i].second)] = root(spokes[i - 1].second);
    int fans = 0;
    for (int32_t i = 0; i < hi - lo; ++i) fans += root(i) == i;
    if (fans > 1) bad.push_back(static_cast<int32_t>(v));
  }
  std::sort(bad.begin(), bad.end());
  bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  return bad;
}

}  // namespace

WeldResult weld_pieces(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                       const Eigen::Ref<const VecXi>& piece, const WeldOptions& options,
                       const ProgressCallback& progress) {
  const Eigen::Index n = V.rows();
  if (piece.size() != n)
    throw std::invalid_argument("weld: expected one piece id per vertex (" + std::to_string(n) + "), got " +
                                std::to_string(piece.size()));
  if (!V.allFinite()) throw std::invalid_argument("weld: vertex positions contain NaN or inf");
  if (F.size() && (F.minCoeff() < 0 || F.maxCoeff() >= n))
    throw std::invalid_argument("weld: a face index is outside 0.." + std::to_string(n - 1));
  if (!(options.distance >= 0) || !std::isfinite(options.distance))
    throw std::invalid_argument("weld: distance must be a finite number >= 0, got " + std::to_string(options.distance));

  // boundary edges and vertices of the input
  std::vector<Edge> edges;
  edges.reserve(3 * F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) edges.push_back(edge(F(f, k), F(f, (k + 1) % 3)));
  std::sort(edges.begin(), edges.end());
  std::vector<char> on_boundary(n, 0);
  std::vector<double> lengths;
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) {
      on_boundary[edges[i].first] = on_boundary[edges[i].second] = 1;
      lengths.push_back((V.row(edges[i].first) - V.row(edges[i].second)).norm());
    }
    i = j;
  }
  report_progress(progress, 0.2f);

  WeldResult result;
  double d = options.distance;
  if (d == 0 && !lengths.empty()) {
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    d = 0.5 * lengths[lengths.size() / 2];
  }
  result.distance = d;

  Clusters c;
  c.parent.resize(n);
  std::iota(c.parent.begin(), c.parent.end(), 0);
  c.pieces.resize(n);
  for (Eigen::Index v = 0; v < n; ++v) c.pieces[v] = {piece[v]};

  // candidate pairs: boundary vertices of different pieces within d, closest first
  std::vector<int32_t> rim;
  for (Eigen::Index v = 0; v < n; ++v)
    if (on_boundary[v]) rim.push_back(static_cast<int32_t>(v));
  struct Pair {
    float distance;
    int32_t a, b;
    bool operator<(const Pair& o) const {
      return distance != o.distance ? distance < o.distance : (a != o.a ? a < o.a : b < o.b);
    }
  };
  std::vector<Pair> pairs;
  if (rim.size() >= 2) {
    RowMatX3f R(rim.size(), 3);
    for (size_t i = 0; i < rim.size(); ++i) R.row(i) = V.row(rim[i]);
    PointIndex index(R);
    for (size_t i = 0; i < rim.size(); ++i) {
      Neighbours nb = index.radius_search(R.row(i).transpose(), static_cast<float>(d));
      for (size_t k = 0; k < nb.indices.size(); ++k) {
        const int32_t j = nb.indices[k];
        if (static_cast<size_t>(j) > i && piece[rim[i]] != piece[rim[j]]) pairs.push_back({nb.distances[k], rim[i], rim[j]});
      }
    }
    std::sort(pairs.begin(), pairs.end());
  }
  report_progress(progress, 0.5f);

  // greedy union: a cluster never holds two vertices of one piece
  for (const Pair& p : pairs) {
    int32_t a = c.find(p.a), b = c.find(p.b);
    if (a == b) continue;
    auto& pa = c.pieces[a];
    auto& pb = c.pieces[b];
    std::vector<int32_t> both;
    std::set_intersection(pa.begin(), pa.end(), pb.begin(), pb.end(), std::back_inserter(both));
    if (!both.empty()) continue;
    if (b < a) std::swap(a, b);  // the lower index (the earlier piece) is the root and the position
    std::vector<int32_t> merged;
    std::set_union(c.pieces[a].begin(), c.pieces[a].end(), c.pieces[b].begin(), c.pieces[b].end(),
                   std::back_inserter(merged));
    c.pieces[a] = std::move(merged);
    c.pieces[b].clear();
    c.parent[b] = a;
  }

  // undo welds that break manifoldness, until none does (each round splits >= 1 cluster)
  std::vector<std::array<int32_t, 3>> faces;
  for (;;) {
    faces = mapped_faces(F, c, result.removed_faces);
    std::vector<char> welded(n, 0);
    for (Eigen::Index v = 0; v < n; ++v)
      if (c.find(static_cast<int32_t>(v)) != v) welded[c.find(static_cast<int32_t>(v))] = 1;
    std::vector<int32_t> bad = broken_roots(faces, n, welded);
    if (bad.empty()) break;
    std::vector<char> split(n, 0);
    for (int32_t r : bad) split[r] = 1;
    std::vector<int32_t> roots(n);
    for (Eigen::Index v = 0; v < n; ++v) roots[v] = c.find(static_cast<int32_t>(v));
    for (Eigen::Index v = 0; v < n; ++v) {
      if (!split[roots[v]]) continue;
      if (roots[v] != v) ++result.rejected_welds;
      c.parent[v] = static_cast<int32_t>(v);
      c.pieces[v] = {piece[v]};
    }
    report_progress(progress, 0.8f);
  }

  // compact: output vertex per cluster root, in input order
  std::vector<int32_t> out_index(n, -1);
  int32_t count = 0;
  for (Eigen::Index v = 0; v < n; ++v)
    if (c.find(static_cast<int32_t>(v)) == v) out_index[v] = count++;
  result.vertices.resize(count, 3);
  result.vertex_map.resize(n);
  for (Eigen::Index v = 0; v < n; ++v) {
    const int32_t r = c.find(static_cast<int32_t>(v));
    result.vertex_map[v] = out_index[r];
    if (r == v) result.vertices.row(out_index[v]) = V.row(v);
    else ++result.welded_vertices;
  }
  result.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) result.faces(f, k) = out_index[faces[f][k]];
  report_progress(progress, 1.0f);
  return result;
}

}  // namespace rq
