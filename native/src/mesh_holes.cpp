// Boundary loops and Liepa's hole filling (minimum-weight triangulation, refinement, fairing).
#include "reliquary/mesh_holes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include "detail/edge_table.h"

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

// Boundary loops traced around each vertex's face fan, so the faces' orientation does not matter
// (a merged model may hold pieces, or twisted patches, meshed with opposite normals): from a
// boundary edge a-b arriving at b, the next boundary edge is the one met by turning about b
// through the faces sharing manifold edges. Each loop is then directed so that most of its faces
// run against it (a "hole half-edge" b->a for a face edge a->b): new triangles containing the
// loop's edges in its direction are oriented like the faces around it. A loop that comes back to
// a vertex (several boundaries meeting there) is split at that vertex.
std::vector<std::vector<int32_t>> boundary_loops(const Eigen::Ref<const RowMatX3i>& F, const detail::EdgeTable& table) {
  std::vector<Edge> boundary;
  table.each_edge([&](uint64_t k, int n) {
    const int a = detail::EdgeTable::first(k), b = detail::EdgeTable::second(k);
    if (n == 1 && a != b) boundary.push_back({a, b});
  });  // sorted: a deterministic order
  auto only_face = [&](int a, int b) { return *table.faces(a, b).first; };
  std::unordered_map<int, std::vector<int>> at;  // vertex -> other ends of its boundary edges
  for (const Edge& e : boundary) { at[e.first].push_back(e.second); at[e.second].push_back(e.first); }
  std::unordered_set<Edge, EdgeHash> used;
  auto third = [&](int f, int a, int b) {
    for (int k = 0; k < 3; ++k)
      if (F(f, k) != a && F(f, k) != b) return int(F(f, k));
    return -1;
  };
  // the boundary edge after (a, b) about b: turn through b's fan starting at (a, b)'s face
  auto next = [&](int a, int b) -> int {
    int f = only_face(a, b), p = a;
    for (size_t step = 0; step < 4096; ++step) {
      const int x = third(f, p, b);
      if (x < 0) return -1;  // a degenerate face
      const auto fs = table.faces(b, x);
      if (fs.second - fs.first == 1) return x;
      if (fs.second - fs.first != 2) break;  // non-manifold edge: no fan to turn through
      f = fs.first[0] == f ? fs.first[1] : fs.first[0];
      p = x;
    }
    for (int c : at[b])  // fallback: any unused boundary edge at b
      if (c != a && !used.count(undirected(b, c))) return c;
    return -1;
  };
  auto runs = [&](int f, int a, int b) {
    for (int k = 0; k < 3; ++k)
      if (F(f, k) == a && F(f, (k + 1) % 3) == b) return true;
    return false;
  };
  std::vector<std::vector<int32_t>> loops;
  for (const Edge& start : boundary) {
    if (used.count(start)) continue;
    std::vector<int32_t> path{start.first};
    used.insert(start);
    int a = start.first, b = start.second;
    bool closed = false;
    for (size_t step = 0; step <= boundary.size(); ++step) {
      if (b == start.first) { closed = true; break; }
      path.push_back(b);
      const int c = next(a, b);
      if (c < 0 || used.count(undirected(b, c))) break;
      used.insert(undirected(b, c));
      a = b;
      b = c;
    }
    if (!closed || path.size() < 3) continue;
    // direct it: most faces run against the loop
    int against = 0;
    const size_t n = path.size();
    for (size_t i = 0; i < n; ++i) {
      const int p = path[i], q = path[(i + 1) % n];
      against += runs(only_face(p, q), q, p) ? 1 : -1;
    }
    if (against < 0) std::reverse(path.begin(), path.end());
    // split where it comes back to a vertex
    std::unordered_map<int32_t, size_t> pos;
    std::vector<int32_t> stack;
    for (int32_t v : path) {
      auto it = pos.find(v);
      if (it != pos.end()) {
        std::vector<int32_t> loop(stack.begin() + std::ptrdiff_t(it->second), stack.end());
        for (size_t k = it->second + 1; k < stack.size(); ++k) pos.erase(stack[k]);
        stack.resize(it->second + 1);
        if (loop.size() >= 3) loops.push_back(std::move(loop));
        continue;
      }
      pos[v] = stack.size();
      stack.push_back(v);
    }
    if (stack.size() >= 3) loops.push_back(std::move(stack));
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

// Weights compare the largest dihedral angle first, as 1 - cos (monotone in the angle, no acos),
// then the area. A triangle without area weighs more than any fold, so it is only made when
// nothing else closes the polygon.
struct Weight {
  double angle = 0, area = 0;
  bool operator<(const Weight& o) const {
    if (std::abs(angle - o.angle) > 1e-12) return angle < o.angle;
    return area < o.area;
  }
};
const Weight kInfinite{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
constexpr double kFlat = 2.0, kDegenerate = 3.0;  // 1 - cos of an unknown neighbour; a triangle without area

Eigen::Vector3d normal_of(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  Eigen::Vector3d n = (b - a).cross(c - a);
  double l = n.norm();
  return l > 1e-300 ? Eigen::Vector3d(n / l) : Eigen::Vector3d::Zero();
}
double dihedral(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2) {
  if (n1.isZero() || n2.isZero()) return kFlat;
  return 1.0 - std::clamp(n1.dot(n2), -1.0, 1.0);
}

// Triangles (as polygon positions i < m < k) of the minimum-weight triangulation, or empty.
// `outer_normal[i]` is the normal of the face beyond polygon edge (i, i+1 mod n) (zero: unknown);
// forbidden(i, k): the diagonal would repeat an edge of the mesh.
template <class Forbidden>
std::vector<std::array<int, 3>> min_weight_triangulation(const std::vector<Eigen::Vector3d>& P,
                                                         const std::vector<Eigen::Vector3d>& outer_normal,
                                                         Forbidden&& forbidden) {
  const int n = int(P.size());
  std::vector<Weight> W(size_t(n) * n);
  std::vector<int> L(size_t(n) * n, -1);
  std::vector<Eigen::Vector3d> N(size_t(n) * n, Eigen::Vector3d::Zero());  // normal of the triangle on (i, k)
  auto at = [n](int i, int k) { return size_t(i) * n + k; };
  auto inner = [&](int i, int k) -> const Eigen::Vector3d& { return k == i + 1 ? outer_normal[i] : N[at(i, k)]; };
  for (int i = 0; i + 1 < n; ++i) W[at(i, i + 1)] = Weight{};
  for (int len = 2; len < n; ++len)
    for (int i = 0; i + len < n; ++i) {
      const int k = i + len;
      Weight best = kInfinite;
      int best_m = -1;
      if (!(i == 0 && k == n - 1) && forbidden(i, k)) {
        W[at(i, k)] = kInfinite;
        continue;
      }
      for (int m = i + 1; m < k; ++m) {
        const Weight& a = W[at(i, m)];
        const Weight& b = W[at(m, k)];
        if (std::isinf(a.angle) || std::isinf(b.angle)) continue;
        const Eigen::Vector3d c = (P[m] - P[i]).cross(P[k] - P[i]);
        const double twice = c.norm();
        double ang;
        if (!(twice > 1e-300)) ang = kDegenerate;
        else {
          const Eigen::Vector3d nt = c / twice;
          ang = std::max(dihedral(nt, inner(i, m)), dihedral(nt, inner(m, k)));
          if (i == 0 && k == n - 1) ang = std::max(ang, dihedral(nt, outer_normal[n - 1]));
        }
        Weight w{std::max({a.angle, b.angle, ang}), a.area + b.area + 0.5 * twice};
        if (w < best) { best = w; best_m = m; }
      }
      W[at(i, k)] = best;
      L[at(i, k)] = best_m;
      if (best_m >= 0) N[at(i, k)] = normal_of(P[i], P[best_m], P[k]);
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

// Splits a polygon (positions into a loop of n points, in order) by chords until every piece has
// at most `leaf` corners, so the cubic triangulation stays cheap on long loops: each cut is the
// chord with the smallest length relative to the shorter way round between its ends (it crosses
// the loop's narrowest part), both sides keeping at least a quarter of the corners.
// ok(i, k): the chord between loop positions i and k may be made.
template <class Ok>
void split_polygon(const std::vector<Eigen::Vector3d>& P, std::vector<int> poly, int leaf, Ok&& ok,
                   std::vector<std::vector<int>>& out) {
  const int m = int(poly.size());
  if (m <= leaf) { out.push_back(std::move(poly)); return; }
  std::vector<double> cum(size_t(m) + 1, 0.0);
  for (int j = 0; j < m; ++j) cum[size_t(j) + 1] = cum[size_t(j)] + (P[poly[size_t((j + 1) % m)]] - P[poly[size_t(j)]]).norm();
  const double total = cum[size_t(m)];
  const int min_side = std::max(3, m / 4);
  double best = std::numeric_limits<double>::infinity();
  int ba = -1, bb = -1;
  for (int a = 0; a < m; ++a)
    for (int b = a + min_side; b <= a + m - min_side && b < m; ++b) {
      const double along = cum[size_t(b)] - cum[size_t(a)];
      const double way = std::min(along, total - along);
      if (!(way > 0)) continue;
      const double score = (P[poly[size_t(a)]] - P[poly[size_t(b)]]).norm() / way;
      if (score < best && ok(poly[size_t(a)], poly[size_t(b)])) { best = score; ba = a; bb = b; }
    }
  if (ba < 0) { out.push_back(std::move(poly)); return; }  // no chord: the triangulation decides
  std::vector<int> one(poly.begin() + ba, poly.begin() + bb + 1), two(poly.begin() + bb, poly.end());
  two.insert(two.end(), poly.begin(), poly.begin() + ba + 1);
  split_polygon(P, std::move(one), leaf, ok, out);
  split_polygon(P, std::move(two), leaf, ok, out);
}

std::vector<Hole> holes_of(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                           const detail::EdgeTable& table, const HoleOptions& o) {
  std::vector<Hole> holes;
  for (auto& loop : boundary_loops(F, table)) holes.push_back(describe(V, std::move(loop)));
  std::stable_sort(holes.begin(), holes.end(), [](const Hole& a, const Hole& b) { return a.perimeter > b.perimeter; });
  for (size_t i = 0; i < holes.size(); ++i) {
    Hole& h = holes[i];
    if (i == 0 && o.mark_outer && holes.size() >= 2) h.kind = HoleClass::outer;
    else if (h.edges <= o.max_small_edges) h.kind = HoleClass::small;
    else if (h.planarity <= o.max_planarity) h.kind = HoleClass::planar;
    else h.kind = HoleClass::curved;
  }
  return holes;
}

}  // namespace

std::vector<Hole> find_holes(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                             const HoleOptions& o) {
  validate(V, F, "find_holes");
  return holes_of(V, F, detail::EdgeTable(F), o);
}

CloseHolesResult close_holes(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                             const CloseHolesOptions& o, const ProgressCallback& progress) {
  validate(V, F, "close_holes");
  if (V.rows() == 0 || F.rows() == 0) throw std::invalid_argument("close_holes: the mesh is empty (no faces)");
  if (o.max_edges < 3) throw std::invalid_argument("close_holes: max_edges must be >= 3, got " + std::to_string(o.max_edges));
  if (o.max_polygon < 8)
    throw std::invalid_argument("close_holes: max_polygon must be >= 8, got " + std::to_string(o.max_polygon));
  const detail::EdgeTable table(F);
  HoleOptions ho;
  ho.mark_outer = o.keep_outer;
  std::vector<Hole> holes = holes_of(V, F, table, ho);
  report_progress(progress, 0.05f);

  std::vector<Eigen::Vector3d> pos(V.rows());
  for (Eigen::Index i = 0; i < V.rows(); ++i) pos[i] = vec(V, int(i));
  const size_t original_vertices = pos.size(), original_faces = size_t(F.rows());
  // faces by id: the originals are read from F, the new ones live in `added`
  std::vector<std::array<int, 3>> added;
  std::vector<int32_t> added_hole, added_piece;
  int pieces_made = 0;
  auto face = [&](int f) -> std::array<int, 3> {
    if (size_t(f) < original_faces) return {F(f, 0), F(f, 1), F(f, 2)};
    return added[size_t(f) - original_faces];
  };
  std::unordered_map<uint64_t, std::vector<int>> new_edges;  // edge -> new faces on it
  new_edges.reserve(1 << 16);
  std::vector<int> dirty;  // new faces changed in the current refinement pass
  auto faces_on = [&](int a, int b) {
    auto r = table.faces(a, b);
    std::vector<int> fs(r.first, r.second);
    auto it = new_edges.find(detail::EdgeTable::key(a, b));
    if (it != new_edges.end()) fs.insert(fs.end(), it->second.begin(), it->second.end());
    return fs;
  };
  auto edge_used = [&](int a, int b) {
    if (table.count(a, b) > 0) return true;
    auto it = new_edges.find(detail::EdgeTable::key(a, b));
    return it != new_edges.end() && !it->second.empty();
  };
  auto learn = [&](int f) {
    const auto t = face(f);
    for (int k = 0; k < 3; ++k) new_edges[detail::EdgeTable::key(t[k], t[(k + 1) % 3])].push_back(f);
  };
  auto forget = [&](int f) {
    const auto t = face(f);
    for (int k = 0; k < 3; ++k) {
      auto& v = new_edges[detail::EdgeTable::key(t[k], t[(k + 1) % 3])];
      v.erase(std::find(v.begin(), v.end(), f));
    }
  };
  auto add_face = [&](std::array<int, 3> t, int hole, int piece) {
    const int id = int(original_faces + added.size());
    added.push_back(t);
    added_hole.push_back(hole);
    added_piece.push_back(piece);
    learn(id);
    return id;
  };
  // Liepa's scale attribute: mean length of the edges at a vertex.
  std::vector<double> sigma(V.rows(), 0.0);
  {
    std::vector<int> degree(V.rows(), 0);
    table.each_edge([&](uint64_t k, int) {
      const int a = detail::EdgeTable::first(k), b = detail::EdgeTable::second(k);
      const double l = (pos[a] - pos[b]).norm();
      sigma[a] += l; sigma[b] += l;
      degree[a]++; degree[b]++;
    });
    for (size_t i = 0; i < sigma.size(); ++i) if (degree[i]) sigma[i] /= degree[i];
  }

  std::unordered_set<int32_t> keep_open(o.keep_open.begin(), o.keep_open.end());
  CloseHolesResult res;
  std::vector<Eigen::Vector3d> lift;  // per new vertex: its hole's normal (fairing moves it along it)
  auto face_normal = [&](int f) { const auto t = face(f); return normal_of(pos[t[0]], pos[t[1]], pos[t[2]]); };

  for (size_t hi = 0; hi < holes.size(); ++hi) {
    report_progress(progress, 0.05f + 0.75f * float(hi) / float(holes.size()));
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
    for (int i = 0; i < n && ok; ++i) {
      P[i] = pos[h.loop[i]];
      const auto fs = faces_on(h.loop[i], h.loop[(i + 1) % n]);
      if (fs.size() != 1) { ok = false; break; }
      // the neighbour's normal as if it ran against the loop (it may be oriented the other way)
      const auto t = face(fs[0]);
      bool along = false;
      for (int k = 0; k < 3; ++k) along |= t[k] == h.loop[i] && t[(k + 1) % 3] == h.loop[(i + 1) % n];
      outer[i] = along ? Eigen::Vector3d(-face_normal(fs[0])) : face_normal(fs[0]);
    }
    if (!ok) { res.skipped++; continue; }
    auto chord_ok = [&](int i, int k) { return h.loop[i] != h.loop[k] && !edge_used(h.loop[i], h.loop[k]); };
    std::vector<int> all(n);
    std::iota(all.begin(), all.end(), 0);
    std::vector<std::vector<int>> pieces;
    split_polygon(P, std::move(all), o.max_polygon, chord_ok, pieces);
    std::vector<std::array<int, 3>> tris;  // loop positions
    std::vector<int> tri_piece;
    for (size_t pi = 0; pi < pieces.size(); ++pi) {
      const auto& poly = pieces[pi];
      const int m = int(poly.size());
      std::vector<Eigen::Vector3d> Q(m), N(m);
      for (int j = 0; j < m; ++j) {
        Q[j] = P[poly[j]];
        const int next = poly[(j + 1) % m];
        N[j] = next == (poly[j] + 1) % n ? outer[poly[j]] : h.normal;  // a chord: the hole's plane
      }
      auto piece = min_weight_triangulation(Q, N, [&](int i, int k) { return !chord_ok(poly[i], poly[k]); });
      if (piece.empty()) { tris.clear(); break; }
      for (auto& t : piece) {
        tris.push_back({poly[t[0]], poly[t[1]], poly[t[2]]});
        tri_piece.push_back(pieces_made + int(pi));
      }
    }
    // a diagonal made in two pieces would carry more than two faces: refuse the whole hole
    std::map<uint64_t, int> uses;
    for (auto& t : tris)
      for (int k = 0; k < 3; ++k) uses[detail::EdgeTable::key(h.loop[t[k]], h.loop[t[(k + 1) % 3]])]++;
    for (auto& [e, c] : uses) if (c > 2) tris.clear();
    if (tris.empty()) { res.skipped++; continue; }
    const int hole_id = int(hi);
    std::vector<int> patch;
    for (size_t ti = 0; ti < tris.size(); ++ti)
      patch.push_back(add_face({h.loop[tris[ti][0]], h.loop[tris[ti][1]], h.loop[tris[ti][2]]}, hole_id, tri_piece[ti]));
    pieces_made += int(pieces.size());

    if (o.refine) {
      auto interior_edge = [&](int a, int b) {
        if (table.count(a, b) != 0) return false;
        auto it = new_edges.find(detail::EdgeTable::key(a, b));
        // two new faces of one piece (a chord between pieces stays, so each piece keeps its outline)
        return it != new_edges.end() && it->second.size() == 2 &&
               added_piece[size_t(it->second[0]) - original_faces] == added_piece[size_t(it->second[1]) - original_faces];
      };
      auto set_face = [&](int f, std::array<int, 3> t) { added[size_t(f) - original_faces] = t; };
      // Swaps edge (a, b) when the opposite angles sum to more than pi (not locally Delaunay).
      auto relax = [&](int a, int b) -> bool {
        if (!interior_edge(a, b)) return false;
        const auto fs = new_edges[detail::EdgeTable::key(a, b)];
        const int f1 = fs[0], f2 = fs[1];
        const auto t1o = face(f1), t2o = face(f2);
        auto opposite = [&](const std::array<int, 3>& t) { for (int k = 0; k < 3; ++k) if (t[k] != a && t[k] != b) return t[k]; return -1; };
        const int c = opposite(t1o), d = opposite(t2o);
        if (c < 0 || d < 0 || c == d || edge_used(c, d)) return false;
        auto angle = [&](int apex, int p, int q) {
          Eigen::Vector3d u = pos[p] - pos[apex], v = pos[q] - pos[apex];
          return std::atan2(u.cross(v).norm(), u.dot(v));
        };
        if (angle(c, a, b) + angle(d, a, b) <= M_PI + 1e-9) return false;
        int k1 = 0;
        while (t1o[k1] != a) ++k1;
        const bool ab = t1o[(k1 + 1) % 3] == b;  // f1 = (a, b, c) else (b, a, c)
        forget(f1);
        forget(f2);
        dirty.push_back(f1);
        dirty.push_back(f2);
        set_face(f1, ab ? std::array<int, 3>{a, d, c} : std::array<int, 3>{a, c, d});
        set_face(f2, ab ? std::array<int, 3>{d, b, c} : std::array<int, 3>{c, b, d});
        learn(f1);
        learn(f2);
        return true;
      };
      // Only faces made or changed in the last pass are tested again (the others were small
      // enough and stay so), and only their edges relaxed: linear in the patch, not quadratic.
      std::vector<int> work = patch;
      for (int pass = 0; pass < 50 && !work.empty(); ++pass) {
        dirty.clear();
        if (pass == 0) dirty = patch;  // the first triangulation is relaxed too
        for (const int f : work) {
          const auto t = face(f);
          Eigen::Vector3d c = (pos[t[0]] + pos[t[1]] + pos[t[2]]) / 3.0;
          double sc = (sigma[t[0]] + sigma[t[1]] + sigma[t[2]]) / 3.0;
          bool big = true;
          for (int k = 0; k < 3 && big; ++k) {
            double l = o.density * (c - pos[t[k]]).norm();
            big = l > sc && l > sigma[t[k]];
          }
          if (!big) continue;
          const int vc = int(pos.size());
          pos.push_back(c);
          lift.push_back(h.normal);
          sigma.push_back(sc);
          forget(f);
          set_face(f, {t[0], t[1], vc});
          learn(f);
          const int pc = added_piece[size_t(f) - original_faces];
          dirty.push_back(f);
          dirty.push_back(add_face({t[1], t[2], vc}, hole_id, pc));
          dirty.push_back(add_face({t[2], t[0], vc}, hole_id, pc));
          for (int k = 0; k < 3; ++k) relax(t[k], t[(k + 1) % 3]);
        }
        for (int sweep = 0; sweep < 4 && !dirty.empty(); ++sweep) {  // relax the edges of what changed
          std::vector<uint64_t> edges;
          edges.reserve(dirty.size() * 3);
          for (int f : dirty) {
            const auto t = face(f);
            for (int k = 0; k < 3; ++k) edges.push_back(detail::EdgeTable::key(t[k], t[(k + 1) % 3]));
          }
          std::sort(edges.begin(), edges.end());
          edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
          const size_t before = dirty.size();
          for (uint64_t e : edges) relax(detail::EdgeTable::first(e), detail::EdgeTable::second(e));
          if (dirty.size() == before) break;
        }
        std::sort(dirty.begin(), dirty.end());
        dirty.erase(std::unique(dirty.begin(), dirty.end()), dirty.end());
        work.swap(dirty);
      }
    }
    res.closed++;
  }
  report_progress(progress, 0.85f);

  const int n_added = int(pos.size() - original_vertices);
  if (o.fair && n_added > 0) {
    // Bi-Laplacian (uniform weights) on the new vertices, every original vertex fixed; each new
    // vertex moves only along its hole's normal (x = p + t n), so the refined triangulation's
    // layout in the hole's plane stays (uniform weights would drag vertices sideways, out over the
    // rim, on long cut holes). Neighbours of the new vertices and of the rims they touch: the new
    // faces' edges and the mesh's.
    std::unordered_map<int, std::vector<int>> nb;
    auto link = [&](int a, int b) {
      auto& x = nb[a];
      if (std::find(x.begin(), x.end(), b) == x.end()) x.push_back(b);
    };
    for (const auto& t : added)
      for (int k = 0; k < 3; ++k) { link(t[k], t[(k + 1) % 3]); link(t[(k + 1) % 3], t[k]); }
    {  // the rim vertices' original neighbours (one pass over the mesh's edges)
      std::vector<uint8_t> rim(original_vertices, 0);
      for (const auto& t : added)
        for (int v : t) if (size_t(v) < original_vertices) rim[size_t(v)] = 1;
      table.each_edge([&](uint64_t k, int) {
        const int a = detail::EdgeTable::first(k), b = detail::EdgeTable::second(k);
        if (rim[size_t(a)]) link(a, b);
        if (rim[size_t(b)]) link(b, a);
      });
    }
    std::vector<int> unknown(pos.size(), -1);
    for (int i = 0; i < n_added; ++i) unknown[original_vertices + i] = i;
    auto lap_row = [&](int v, double scale, std::map<int, double>& row) {
      const auto& x = nb[v];
      row[v] += scale;
      for (int u : x) row[u] -= scale / double(x.size());
    };
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n_added);
    for (int i = 0; i < n_added; ++i) {
      const int v = int(original_vertices) + i;
      const Eigen::Vector3d& ni = lift[size_t(i)];
      std::map<int, double> row;
      lap_row(v, 1.0, row);
      const auto x = nb[v];
      for (int u : x) lap_row(u, -1.0 / double(x.size()), row);
      for (auto& [u, w] : row) {  // (L L x)_i . n_i = 0 with x_u = p_u + t_u n_u
        rhs(i) -= w * pos[u].dot(ni);
        if (unknown[u] >= 0) trip.emplace_back(i, unknown[u], w * lift[size_t(unknown[u])].dot(ni));
      }
    }
    Eigen::SparseMatrix<double> A(n_added, n_added);
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() == Eigen::Success) {
      Eigen::VectorXd t = lu.solve(rhs);
      if (lu.info() == Eigen::Success && t.allFinite())
        for (int i = 0; i < n_added; ++i) pos[original_vertices + i] += t(i) * lift[size_t(i)];
    }
  }
  report_progress(progress, 1.f);
  res.vertices.resize(Eigen::Index(pos.size()), 3);
  for (size_t i = 0; i < pos.size(); ++i) res.vertices.row(Eigen::Index(i)) = pos[i].cast<float>().transpose();
  res.faces.resize(Eigen::Index(original_faces + added.size()), 3);
  res.faces.topRows(F.rows()) = F;
  for (size_t f = 0; f < added.size(); ++f)
    res.faces.row(Eigen::Index(original_faces + f)) << added[f][0], added[f][1], added[f][2];
  res.face_hole = Eigen::Map<const VecXi>(added_hole.data(), Eigen::Index(added_hole.size()));
  res.face_piece = Eigen::Map<const VecXi>(added_piece.data(), Eigen::Index(added_piece.size()));
  res.new_vertices = n_added;
  res.new_faces = int(added.size());
  return res;
}

}  // namespace rq
