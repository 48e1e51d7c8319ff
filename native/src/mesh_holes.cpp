// Boundary loops and Liepa's hole filling (minimum-weight triangulation, refinement, fairing).
#include "reliquary/mesh_holes.h"

#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

namespace rq {

namespace {

using Edge = std::pair<int, int>;
Edge undirected(int a, int b) { return {std::min(a, b), std::max(a, b)}; }
struct EdgeHash {
  size_t operator()(const Edge& e) const { return std::hash<int64_t>()((int64_t(e.first) << 32) ^ uint32_t(e.second)); }
};

void validate(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F, const char* what) {
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (!V.row(i).allFinite())
      throw std::invalid_argument(std::string(what) + ": vertex " + std::to_string(i) + " is not finite");
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= V.rows())
        throw std::invalid_argument(std::string(what) + ": face " + std::to_string(f) + " has vertex index " +
                                    std::to_string(F(f, k)) + ", expected [0, " + std::to_string(V.rows()) + ")");
}

// Loops of "hole half-edges" b->a for every face edge a->b without a twin: new triangles
// containing them in this direction are oriented like the mesh.
std::vector<std::vector<int32_t>> boundary_loops(const Eigen::Ref<const RowMatX3i>& F) {
  std::unordered_map<Edge, int, EdgeHash> directed;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) directed[{F(f, k), F(f, (k + 1) % 3)}]++;
  std::unordered_map<Edge, int, EdgeHash> count;
  for (auto& [e, n] : directed) count[undirected(e.first, e.second)] += n;
  std::unordered_map<int, std::vector<int>> out;  // vertex -> heads of hole half-edges
  std::vector<Edge> hole_edges;
  for (auto& [e, n] : directed)
    if (count[undirected(e.first, e.second)] == 1) {
      out[e.second].push_back(e.first);
      hole_edges.push_back({e.second, e.first});
    }
  std::sort(hole_edges.begin(), hole_edges.end());  // deterministic order
  for (auto& [v, heads] : out) std::sort(heads.begin(), heads.end());
  std::vector<std::vector<int32_t>> loops;
  for (const Edge& start : hole_edges) {
    auto& heads0 = out[start.first];
    auto it0 = std::find(heads0.begin(), heads0.end(), start.second);
    if (it0 == heads0.end()) continue;  // used
    std::vector<int32_t> path{start.first};
    std::unordered_map<int, size_t> pos{{start.first, 0}};
    int v = start.first;
    while (true) {
      auto& heads = out[v];
      if (heads.empty()) { path.clear(); break; }  // open chain (inconsistent orientation)
      int w = (v == start.first && path.size() == 1) ? start.second : heads.front();
      heads.erase(std::find(heads.begin(), heads.end(), w));
      auto p = pos.find(w);
      if (p != pos.end()) {
        // closed a loop at w: emit path[p..], continue from w with the rest
        std::vector<int32_t> loop(path.begin() + p->second, path.end());
        for (size_t k = p->second + 1; k < path.size(); ++k) pos.erase(path[k]);
        path.resize(p->second + 1);
        if (loop.size() >= 3) loops.push_back(loop);
        if (path.size() == 1 && w == start.first) break;
        v = w;
        if (out[v].empty()) break;
        continue;
      }
      pos[w] = path.size();
      path.push_back(w);
      v = w;
    }
  }
  return loops;
}

Eigen::Vector3d vec(const Eigen::Ref<const RowMatX3f>& V, int i) { return V.row(i).transpose().cast<double>(); }

Hole describe(const Eigen::Ref<const RowMatX3f>& V, std::vector<int32_t> loop) {
  Hole h;
  h.loop = std::move(loop);
  const int n = int(h.loop.size());
  h.edges = n;
  for (int i = 0; i < n; ++i) {
    h.perimeter += (vec(V, h.loop[(i + 1) % n]) - vec(V, h.loop[i])).norm();
    h.centroid += vec(V, h.loop[i]);
  }
  h.centroid /= n;
  Eigen::Vector3d newell = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d a = vec(V, h.loop[i]) - h.centroid, b = vec(V, h.loop[(i + 1) % n]) - h.centroid;
    newell += a.cross(b);
    h.area += 0.5 * a.cross(b).norm();
    cov += a * a.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov / n);
  const double rms = std::sqrt(std::max(0.0, es.eigenvalues()(0)));
  Eigen::Vector3d normal = es.eigenvectors().col(0);
  if (normal.dot(newell) < 0) normal = -normal;
  h.normal = normal;
  const double size = h.area > 0 ? std::sqrt(h.area) : h.perimeter;
  h.planarity = size > 0 ? rms / size : 0;
  return h;
}

// --- Liepa: minimum-weight triangulation -------------------------------------------------

struct Weight {
  double angle = 0, area = 0;
  bool operator<(const Weight& o) const {
    if (std::abs(angle - o.angle) > 1e-9) return angle < o.angle;
    return area < o.area;
  }
};
const Weight kInfinite{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};

Eigen::Vector3d normal_of(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  Eigen::Vector3d n = (b - a).cross(c - a);
  double l = n.norm();
  return l > 0 ? Eigen::Vector3d(n / l) : Eigen::Vector3d::Zero();
}
double dihedral(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2) {
  if (n1.isZero() || n2.isZero()) return M_PI;
  return std::acos(std::clamp(n1.dot(n2), -1.0, 1.0));
}

// Triangles (as loop positions i < m < k) of the minimum-weight triangulation, or empty.
// `outer_normal[i]` is the normal of the mesh face beyond hole edge (i, i+1 mod n).
std::vector<std::array<int, 3>> min_weight_triangulation(const std::vector<Eigen::Vector3d>& P,
                                                         const std::vector<Eigen::Vector3d>& outer_normal,
                                                         const std::vector<std::vector<uint8_t>>& forbidden) {
  const int n = int(P.size());
  std::vector<Weight> W(size_t(n) * n);
  std::vector<int> L(size_t(n) * n, -1);
  auto at = [n](int i, int k) { return size_t(i) * n + k; };
  auto tri_normal = [&](int i, int m, int k) { return normal_of(P[i], P[m], P[k]); };
  // normal of the triangle on edge (i, k) inside sub-polygon [i, k], or the mesh's for a hole edge
  std::function<Eigen::Vector3d(int, int)> inner = [&](int i, int k) -> Eigen::Vector3d {
    if (k == i + 1) return outer_normal[i];
    int m = L[at(i, k)];
    return m < 0 ? Eigen::Vector3d::Zero() : tri_normal(i, m, k);
  };
  for (int i = 0; i + 1 < n; ++i) W[at(i, i + 1)] = Weight{};
  for (int len = 2; len < n; ++len)
    for (int i = 0; i + len < n; ++i) {
      const int k = i + len;
      Weight best = kInfinite;
      int best_m = -1;
      if (!(i == 0 && k == n - 1) && forbidden[i][k]) {
        W[at(i, k)] = kInfinite;
        continue;
      }
      for (int m = i + 1; m < k; ++m) {
        const Weight& a = W[at(i, m)];
        const Weight& b = W[at(m, k)];
        if (std::isinf(a.angle) || std::isinf(b.angle)) continue;
        Eigen::Vector3d nt = tri_normal(i, m, k);
        double ang = std::max(dihedral(nt, inner(i, m)), dihedral(nt, inner(m, k)));
        if (i == 0 && k == n - 1) ang = std::max(ang, dihedral(nt, outer_normal[n - 1]));
        Weight w{std::max({a.angle, b.angle, ang}), a.area + b.area + 0.5 * (P[m] - P[i]).cross(P[k] - P[i]).norm()};
        if (w < best) { best = w; best_m = m; }
      }
      W[at(i, k)] = best;
      L[at(i, k)] = best_m;
    }
  std::vector<std::array<int, 3>> tris;
  if (L[at(0, n - 1)] < 0) return tris;
  std::vector<std::pair<int, int>> stack{{0, n - 1}};
  while (!stack.empty()) {
    auto [i, k] = stack.back();
    stack.pop_back();
    if (k - i < 2) continue;
    int m = L[at(i, k)];
    if (m < 0) return {};
    tris.push_back({i, m, k});
    stack.push_back({i, m});
    stack.push_back({m, k});
  }
  return tris;
}

}  // namespace

std::vector<Hole> find_holes(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                             const HoleOptions& o) {
  validate(V, F, "find_holes");
  std::vector<Hole> holes;
  for (auto& loop : boundary_loops(F)) holes.push_back(describe(V, std::move(loop)));
  std::sort(holes.begin(), holes.end(), [](const Hole& a, const Hole& b) { return a.perimeter > b.perimeter; });
  for (size_t i = 0; i < holes.size(); ++i) {
    Hole& h = holes[i];
    if (i == 0 && o.mark_outer && holes.size() >= 2) h.kind = HoleClass::outer;
    else if (h.edges <= o.max_small_edges) h.kind = HoleClass::small;
    else if (h.planarity <= o.max_planarity) h.kind = HoleClass::planar;
    else h.kind = HoleClass::curved;
  }
  return holes;
}

CloseHolesResult close_holes(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                             const CloseHolesOptions& o, const ProgressCallback& progress) {
  validate(V, F, "close_holes");
  if (V.rows() == 0 || F.rows() == 0) throw std::invalid_argument("close_holes: the mesh is empty (no faces)");
  if (o.max_edges < 3) throw std::invalid_argument("close_holes: max_edges must be >= 3");
  HoleOptions ho;
  ho.mark_outer = o.keep_outer;
  std::vector<Hole> holes = find_holes(V, F, ho);

  std::vector<Eigen::Vector3d> pos(V.rows());
  for (Eigen::Index i = 0; i < V.rows(); ++i) pos[i] = vec(V, int(i));
  std::vector<std::array<int, 3>> faces(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) faces[f] = {F(f, 0), F(f, 1), F(f, 2)};
  std::unordered_map<Edge, std::vector<int>, EdgeHash> edge_faces;
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) edge_faces[undirected(faces[f][k], faces[f][(k + 1) % 3])].push_back(int(f));
  // Liepa's scale attribute: mean length of the edges at a vertex.
  std::vector<double> sigma(V.rows(), 0.0);
  std::vector<int> degree(V.rows(), 0);
  for (auto& [e, fs] : edge_faces) {
    double l = (pos[e.first] - pos[e.second]).norm();
    sigma[e.first] += l; sigma[e.second] += l;
    degree[e.first]++; degree[e.second]++;
  }
  for (size_t i = 0; i < sigma.size(); ++i) if (degree[i]) sigma[i] /= degree[i];

  std::unordered_set<int32_t> keep_open(o.keep_open.begin(), o.keep_open.end());
  CloseHolesResult res;
  const size_t original_vertices = pos.size(), original_faces = faces.size();
  auto face_normal = [&](int f) { return normal_of(pos[faces[f][0]], pos[faces[f][1]], pos[faces[f][2]]); };
  auto add_face = [&](std::array<int, 3> t) {
    int id = int(faces.size());
    faces.push_back(t);
    for (int k = 0; k < 3; ++k) edge_faces[undirected(t[k], t[(k + 1) % 3])].push_back(id);
    return id;
  };
  auto remove_face_edges = [&](int f) {
    for (int k = 0; k < 3; ++k) {
      auto& v = edge_faces[undirected(faces[f][k], faces[f][(k + 1) % 3])];
      v.erase(std::find(v.begin(), v.end(), f));
    }
  };
  auto edge_used = [&](int a, int b) {
    auto it = edge_faces.find(undirected(a, b));
    return it != edge_faces.end() && !it->second.empty();
  };

  for (size_t hi = 0; hi < holes.size(); ++hi) {
    report_progress(progress, 0.8f * float(hi) / float(holes.size()));
    const Hole& h = holes[hi];
    const int n = h.edges;
    if (h.kind == HoleClass::outer || n > o.max_edges) { res.skipped++; continue; }
    if (!keep_open.empty() &&
        std::any_of(h.loop.begin(), h.loop.end(), [&](int32_t v) { return keep_open.count(v) != 0; })) {
      res.skipped++;
      continue;
    }
    std::vector<Eigen::Vector3d> P(n);
    std::vector<Eigen::Vector3d> outer(n);
    bool ok = true;
    for (int i = 0; i < n; ++i) {
      P[i] = pos[h.loop[i]];
      auto it = edge_faces.find(undirected(h.loop[i], h.loop[(i + 1) % n]));
      if (it == edge_faces.end() || it->second.size() != 1) { ok = false; break; }
      outer[i] = face_normal(it->second[0]);
    }
    if (!ok) { res.skipped++; continue; }
    std::vector<std::vector<uint8_t>> forbidden(n, std::vector<uint8_t>(n, 0));
    for (int i = 0; i < n; ++i)
      for (int k = i + 2; k < n; ++k)
        if (!(i == 0 && k == n - 1) && (h.loop[i] == h.loop[k] || edge_used(h.loop[i], h.loop[k]))) forbidden[i][k] = 1;
    auto tris = min_weight_triangulation(P, outer, forbidden);
    if (tris.empty()) { res.skipped++; continue; }
    std::vector<int> patch;
    for (auto& t : tris) patch.push_back(add_face({h.loop[t[0]], h.loop[t[1]], h.loop[t[2]]}));

    if (o.refine) {
      auto interior_edge = [&](int a, int b) {
        auto it = edge_faces.find(undirected(a, b));
        return it != edge_faces.end() && it->second.size() == 2 && size_t(it->second[0]) >= original_faces &&
               size_t(it->second[1]) >= original_faces;
      };
      // Swaps edge (a, b) when the opposite angles sum to more than pi (not locally Delaunay).
      auto relax = [&](int a, int b) -> bool {
        if (!interior_edge(a, b)) return false;
        auto fs = edge_faces[undirected(a, b)];
        int f1 = fs[0], f2 = fs[1];
        auto opposite = [&](int f) { for (int k = 0; k < 3; ++k) if (faces[f][k] != a && faces[f][k] != b) return faces[f][k]; return -1; };
        int c = opposite(f1), d = opposite(f2);
        if (c < 0 || d < 0 || c == d || edge_used(c, d)) return false;
        auto angle = [&](int apex, int p, int q) {
          Eigen::Vector3d u = pos[p] - pos[apex], v = pos[q] - pos[apex];
          return std::atan2(u.cross(v).norm(), u.dot(v));
        };
        if (angle(c, a, b) + angle(d, a, b) <= M_PI + 1e-9) return false;
        // orientation: f1 has a->b or b->a; rebuild both keeping the orientation of f1
        int k1 = 0;
        while (faces[f1][k1] != a) ++k1;
        const bool ab = faces[f1][(k1 + 1) % 3] == b;  // f1 = (a, b, c) else (b, a, c)
        remove_face_edges(f1);
        remove_face_edges(f2);
        std::array<int, 3> t1 = ab ? std::array<int, 3>{a, d, c} : std::array<int, 3>{a, c, d};
        std::array<int, 3> t2 = ab ? std::array<int, 3>{d, b, c} : std::array<int, 3>{c, b, d};
        faces[f1] = t1;
        faces[f2] = t2;
        for (int f : {f1, f2})
          for (int k = 0; k < 3; ++k) edge_faces[undirected(faces[f][k], faces[f][(k + 1) % 3])].push_back(f);
        return true;
      };
      for (int pass = 0; pass < 50; ++pass) {
        bool split = false;
        const size_t count = patch.size();
        for (size_t pi = 0; pi < count; ++pi) {
          int f = patch[pi];
          auto t = faces[f];
          Eigen::Vector3d c = (pos[t[0]] + pos[t[1]] + pos[t[2]]) / 3.0;
          double sc = (sigma[t[0]] + sigma[t[1]] + sigma[t[2]]) / 3.0;
          bool big = true;
          for (int k = 0; k < 3 && big; ++k) {
            double l = o.density * (c - pos[t[k]]).norm();
            big = l > sc && l > sigma[t[k]];
          }
          if (!big) continue;
          int vc = int(pos.size());
          pos.push_back(c);
          sigma.push_back(sc);
          remove_face_edges(f);
          faces[f] = {t[0], t[1], vc};
          for (int k = 0; k < 3; ++k) edge_faces[undirected(faces[f][k], faces[f][(k + 1) % 3])].push_back(f);
          patch.push_back(add_face({t[1], t[2], vc}));
          patch.push_back(add_face({t[2], t[0], vc}));
          for (int k = 0; k < 3; ++k) relax(t[k], t[(k + 1) % 3]);
          split = true;
        }
        // relax every interior edge of the patch
        for (int sweep = 0; sweep < 20; ++sweep) {
          bool swapped = false;
          std::set<Edge> edges;
          for (int f : patch) for (int k = 0; k < 3; ++k) edges.insert(undirected(faces[f][k], faces[f][(k + 1) % 3]));
          for (const Edge& e : edges) swapped |= relax(e.first, e.second);
          if (!swapped) break;
        }
        if (!split) break;
      }
    }
    res.closed++;
  }
  report_progress(progress, 0.85f);

  const int added = int(pos.size() - original_vertices);
  if (o.fair && added > 0) {
    // Bi-Laplacian (uniform weights) on the new vertices, every original vertex fixed.
    std::vector<std::vector<int>> nb(pos.size());
    for (auto& [e, fs] : edge_faces)
      if (!fs.empty()) { nb[e.first].push_back(e.second); nb[e.second].push_back(e.first); }
    std::vector<int> unknown(pos.size(), -1);
    for (int i = 0; i < added; ++i) unknown[original_vertices + i] = i;
    // (L L x)_i = (Lx)_i - mean_j (Lx)_j with (Lx)_v = x_v - mean_{u in N(v)} x_u
    auto lap_row = [&](int v, double scale, std::map<int, double>& row) {
      row[v] += scale;
      for (int u : nb[v]) row[u] -= scale / double(nb[v].size());
    };
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(added, 3);
    for (int i = 0; i < added; ++i) {
      int v = int(original_vertices) + i;
      std::map<int, double> row;
      lap_row(v, 1.0, row);
      for (int u : nb[v]) lap_row(u, -1.0 / double(nb[v].size()), row);
      for (auto& [u, w] : row) {
        if (unknown[u] >= 0) trip.emplace_back(i, unknown[u], w);
        else rhs.row(i) -= w * pos[u].transpose();
      }
    }
    Eigen::SparseMatrix<double> A(added, added);
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() == Eigen::Success) {
      Eigen::MatrixXd x = lu.solve(rhs);
      if (lu.info() == Eigen::Success && x.allFinite())
        for (int i = 0; i < added; ++i) pos[original_vertices + i] = x.row(i).transpose();
    }
  }
  report_progress(progress, 1.f);
  res.vertices.resize(Eigen::Index(pos.size()), 3);
  for (size_t i = 0; i < pos.size(); ++i) res.vertices.row(Eigen::Index(i)) = pos[i].cast<float>().transpose();
  res.faces.resize(Eigen::Index(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f) res.faces.row(Eigen::Index(f)) << faces[f][0], faces[f][1], faces[f][2];
  res.new_vertices = added;
  res.new_faces = int(faces.size() - original_faces);
  return res;
}

}  // namespace rq
