// Seam bridging: consistent orientation, facing rim chains, shortest-diagonal zipper strips.
#include "reliquary/seam_bridge.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "reliquary/mesh_index.h"
#include "reliquary/point_index.h"

namespace rq {

namespace {

using Tri = std::array<int32_t, 3>;

uint64_t key(int32_t a, int32_t b) {
  if (a > b) std::swap(a, b);
  return (uint64_t(uint32_t(a)) << 32) | uint32_t(b);
}

struct EdgeFaces {
  std::unordered_map<uint64_t, std::vector<int32_t>> map;
  void add(const std::vector<Tri>& faces, int32_t f) {
    for (int k = 0; k < 3; ++k) map[key(faces[f][k], faces[f][(k + 1) % 3])].push_back(f);
  }
  int count(int32_t a, int32_t b) const {
    auto it = map.find(key(a, b));
    return it == map.end() ? 0 : int(it->second.size());
  }
  const std::vector<int32_t>* faces(int32_t a, int32_t b) const {
    auto it = map.find(key(a, b));
    return it == map.end() ? nullptr : &it->second;
  }
};

// whether face t runs a -> b
bool runs(const Tri& t, int32_t a, int32_t b) {
  for (int k = 0; k < 3; ++k)
    if (t[k] == a && t[(k + 1) % 3] == b) return true;
  return false;
}

Eigen::Vector3d pos(const Eigen::Ref<const RowMatX3f>& V, int32_t i) { return V.row(i).transpose().cast<double>(); }

double area(const Eigen::Ref<const RowMatX3f>& V, const Tri& t) {
  return 0.5 * (pos(V, t[1]) - pos(V, t[0])).cross(pos(V, t[2]) - pos(V, t[0])).norm();
}

// Union-find with a parity bit per element (relative to its root).
struct ParitySets {
  std::vector<int32_t> parent;
  std::vector<uint8_t> parity;
  explicit ParitySets(size_t n) : parent(n), parity(n, 0) { std::iota(parent.begin(), parent.end(), 0); }
  std::pair<int32_t, uint8_t> find(int32_t x) {
    uint8_t p = 0;
    int32_t r = x;
    while (parent[r] != r) { p ^= parity[r]; r = parent[r]; }
    // path compression with parities
    uint8_t q = p;
    while (parent[x] != x) {
      const int32_t next = parent[x];
      const uint8_t px = parity[x];
      parent[x] = r;
      parity[x] = q;
      q ^= px;
      x = next;
    }
    return {r, p};
  }
  // joins x and y with parity(x) ^ parity(y) == want; false when that contradicts what is known
  bool unite(int32_t x, int32_t y, uint8_t want) {
    auto [rx, px] = find(x);
    auto [ry, py] = find(y);
    if (rx == ry) return (px ^ py) == want;
    parent[ry] = rx;
    parity[ry] = uint8_t(px ^ py ^ want);
    return true;
  }
};

// Flips faces so neighbours across manifold edges agree. The pieces of a merged model are each
// oriented consistently, but a weld may join two pieces meshed with opposite normals: faces joined
// by consistent edges form patches, and patches are flipped relative to each other along a
// maximum spanning tree of their shared inconsistent edges (so one stray weld never outvotes a
// long seam). Per connected part the orientation of the larger area is kept. Returns the number
// of faces flipped.
int64_t orient(const Eigen::Ref<const RowMatX3f>& V, std::vector<Tri>& faces, const EdgeFaces& ef,
               const ProgressCallback& progress) {
  const size_t n = faces.size();
  ParitySets patch(n);
  std::vector<std::pair<int32_t, int32_t>> inconsistent;  // face pairs sharing a same-direction edge
  size_t seen = 0;
  for (auto& [k, fs] : ef.map) {
    if ((++seen & 0xffff) == 0) report_progress(progress, 0.05f * float(seen) / float(ef.map.size()));
    if (fs.size() != 2) continue;
    const int32_t a = int32_t(k >> 32), b = int32_t(k & 0xffffffffu);
    const bool same = runs(faces[fs[0]], a, b) == runs(faces[fs[1]], a, b);
    if (same) inconsistent.push_back({fs[0], fs[1]});
    else patch.unite(fs[0], fs[1], 0);
  }
  std::vector<int32_t> patch_of(n);
  for (size_t f = 0; f < n; ++f) patch_of[f] = patch.find(int32_t(f)).first;
  std::map<std::pair<int32_t, int32_t>, int64_t> shared;
  for (auto [f, g] : inconsistent) {
    int32_t p = patch_of[f], q = patch_of[g];
    if (p == q) continue;  // a twisted patch: nothing to flip
    if (p > q) std::swap(p, q);
    shared[{p, q}]++;
  }
  std::vector<std::pair<int64_t, std::pair<int32_t, int32_t>>> order;
  for (auto& [pq, c] : shared) order.push_back({c, pq});
  std::stable_sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  ParitySets flips(n);  // over patch roots
  for (auto& [c, pq] : order) flips.unite(pq.first, pq.second, 1);
  report_progress(progress, 0.08f);
  // per connected part (root of `flips`), keep the orientation of the larger area
  std::unordered_map<int32_t, std::pair<double, double>> votes;  // part -> (kept, turned) area
  std::vector<uint8_t> flip(n);
  std::vector<int32_t> part(n);
  for (size_t f = 0; f < n; ++f) {
    auto [root, parity] = flips.find(patch_of[f]);
    flip[f] = parity;
    part[f] = root;
    auto& v = votes[root];
    (parity ? v.second : v.first) += area(V, faces[f]);
  }
  int64_t flipped = 0;
  for (size_t f = 0; f < n; ++f) {
    const auto& v = votes[part[f]];
    if (flip[f] ^ (v.second > v.first ? 1 : 0)) {
      std::swap(faces[f][1], faces[f][2]);
      ++flipped;
    }
  }
  return flipped;
}

}  // namespace

SeamResult bridge_seams(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                        const SeamOptions& o, const ProgressCallback& progress) {
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (!V.row(i).allFinite())
      throw std::invalid_argument("bridge_seams: vertex " + std::to_string(i) + " is not finite");
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= V.rows())
        throw std::invalid_argument("bridge_seams: face " + std::to_string(f) + " has vertex index " +
                                    std::to_string(F(f, k)) + ", expected [0, " + std::to_string(V.rows()) + ")");
  if (!(o.gap > 0) || !std::isfinite(o.gap))
    throw std::invalid_argument("bridge_seams: gap must be a positive distance, got " + std::to_string(o.gap));
  if (!(o.max_angle > 0 && o.max_angle < 180))
    throw std::invalid_argument("bridge_seams: max_angle must be in (0, 180) degrees, got " + std::to_string(o.max_angle));
  if (o.min_chain < 2) throw std::invalid_argument("bridge_seams: min_chain must be >= 2, got " + std::to_string(o.min_chain));
  if (!(o.max_diagonal >= 1)) throw std::invalid_argument("bridge_seams: max_diagonal must be >= 1");

  SeamResult res;
  std::vector<Tri> faces(size_t(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) faces[f] = {F(f, 0), F(f, 1), F(f, 2)};
  EdgeFaces ef;
  for (size_t f = 0; f < faces.size(); ++f) ef.add(faces, int32_t(f));
  if (o.orient) res.flipped_faces = orient(V, faces, ef, progress);
  report_progress(progress, 0.1f);

  // --- rims: boundary edges, regular boundary vertices (two boundary edges) in hole order ---
  std::unordered_map<int32_t, std::vector<int32_t>> bnb;  // boundary neighbours
  std::vector<std::pair<int32_t, int32_t>> bedges;
  for (auto& [k, fs] : ef.map)
    if (fs.size() == 1) {
      const int32_t a = int32_t(k >> 32), b = int32_t(k & 0xffffffffu);
      bnb[a].push_back(b);
      bnb[b].push_back(a);
      bedges.push_back({a, b});
    }
  std::vector<int32_t> rim_vertices;
  for (auto& [v, nb] : bnb)
    if (nb.size() == 2) rim_vertices.push_back(v);
  std::sort(rim_vertices.begin(), rim_vertices.end());
  std::unordered_map<int32_t, int32_t> slot;  // vertex -> index into rim_vertices
  for (size_t i = 0; i < rim_vertices.size(); ++i) slot[rim_vertices[i]] = int32_t(i);
  const size_t R = rim_vertices.size();
  std::vector<int32_t> rim_of(R, -1), at(R, -1);
  std::vector<std::vector<int32_t>> rims;  // slots in order
  std::vector<uint8_t> cyclic;
  auto regular = [&](int32_t v) { return slot.count(v) != 0; };
  auto regular_neighbours = [&](int32_t v) {
    std::array<int32_t, 2> out{-1, -1};
    int n = 0;
    for (int32_t u : bnb[v])
      if (regular(u) && n < 2) out[size_t(n++)] = u;
    return out;
  };
  for (size_t s0 = 0; s0 < R; ++s0) {
    if (rim_of[s0] >= 0) continue;
    // the chain's end (a vertex with fewer than two regular neighbours), or s0 on a cycle
    int32_t start = rim_vertices[s0];
    {
      int32_t v = start, prev = -1;
      for (size_t step = 0; step < R; ++step) {
        const auto nb = regular_neighbours(v);
        if (nb[1] < 0) { start = v; break; }
        const int32_t u = nb[0] != prev ? nb[0] : nb[1];
        if (u == rim_vertices[s0]) break;  // a cycle
        prev = v;
        v = u;
      }
    }
    const int id = int(rims.size());
    std::vector<int32_t> order;
    int32_t v = start, prev = -1;
    bool closed = false;
    while (true) {
      const int32_t s = slot[v];
      rim_of[s] = id;
      at[s] = int32_t(order.size());
      order.push_back(s);
      const auto nb = regular_neighbours(v);
      int32_t u = nb[0] != prev ? nb[0] : nb[1];
      if (nb[0] == prev && nb[1] == prev) u = -1;
      if (u < 0) break;
      if (u == start) { closed = order.size() >= 3; break; }
      if (rim_of[slot[u]] >= 0) break;
      prev = v;
      v = u;
    }
    rims.push_back(std::move(order));
    cyclic.push_back(closed ? 1 : 0);
  }
  report_progress(progress, 0.2f);

  // --- hole directions: in each boundary face's plane, perpendicular to the edge, away from it ---
  std::vector<Eigen::Vector3d> hole_dir(R, Eigen::Vector3d::Zero());
  for (auto& [a, b] : bedges) {
    const auto* fs = ef.faces(a, b);
    const Tri& t = faces[(*fs)[0]];
    int32_t c = t[0] == a || t[0] == b ? (t[1] == a || t[1] == b ? t[2] : t[1]) : t[0];
    Eigen::Vector3d d = pos(V, b) - pos(V, a);
    const double l = d.norm();
    if (!(l > 0)) continue;
    d /= l;
    Eigen::Vector3d w = pos(V, c) - pos(V, a);
    Eigen::Vector3d out = -(w - w.dot(d) * d);
    if (!(out.norm() > 0)) continue;
    out.normalize();
    for (int32_t x : {a, b}) {
      auto it = slot.find(x);
      if (it != slot.end()) hole_dir[it->second] += out;
    }
  }
  for (auto& d : hole_dir)
    if (d.norm() > 0) d.normalize();

  // --- partners: the nearest facing rim vertex within the gap whose bridge crosses nothing ---
  std::vector<int32_t> partner(R, -1);
  if (R >= 2) {
    RowMatX3f RP(Eigen::Index(R), 3);
    for (size_t i = 0; i < R; ++i) RP.row(Eigen::Index(i)) = V.row(rim_vertices[i]);
    PointIndex index(RP);
    RowMatX3i FI(Eigen::Index(faces.size()), 3);
    for (size_t f = 0; f < faces.size(); ++f) FI.row(Eigen::Index(f)) << faces[f][0], faces[f][1], faces[f][2];
    MeshIndex mesh(V, FI);
    const int k = int(std::min<size_t>(24, R));
    std::vector<int32_t> idx(static_cast<size_t>(k));
    std::vector<float> dist(static_cast<size_t>(k));
    const double cos_max = std::cos(o.max_angle * M_PI / 180.0);
    for (size_t s = 0; s < R; ++s) {
      if ((s & 0x3ff) == 0) report_progress(progress, 0.2f + 0.5f * float(s) / float(R));
      if (hole_dir[s].isZero()) continue;
      const Eigen::Vector3d p = pos(V, rim_vertices[s]);
      const int found = index.knn(RP.row(Eigen::Index(s)).transpose(), k, idx.data(), dist.data());
      for (int q = 0; q < found; ++q) {
        const int32_t t = idx[size_t(q)];
        const double d = dist[size_t(q)];
        if (size_t(t) == s || d < 1e-7) continue;
        if (d > o.gap) break;
        if (hole_dir[t].isZero()) continue;
        if (rim_of[t] == rim_of[s]) {
          const int L = int(rims[rim_of[s]].size());
          int hops = std::abs(at[t] - at[s]);
          if (cyclic[rim_of[s]]) hops = std::min(hops, L - hops);
          if (hops < o.min_hops) continue;
        }
        if (ef.count(rim_vertices[s], rim_vertices[t]) > 0) continue;  // already joined by an edge
        const Eigen::Vector3d w = pos(V, rim_vertices[t]);
        const Eigen::Vector3d u = (w - p) / d;
        if (u.dot(hole_dir[s]) < cos_max || (-u).dot(hole_dir[t]) < cos_max) continue;
        // crosses nothing: no surface between the two rims, and the middle of the bridge is
        // not lying on surface (an overlap of two pieces)
        const auto hit = mesh.first_hit(p.cast<float>(), u.cast<float>(), float(0.05 * d), float(0.95 * d));
        if (hit.triangle >= 0) { res.refused_crossing++; continue; }
        const auto near = mesh.closest_point(((p + w) / 2).cast<float>(), float(0.2 * d));
        if (near.triangle >= 0) { res.refused_crossing++; continue; }
        partner[s] = t;
        break;
      }
    }
  }
  report_progress(progress, 0.7f);

  // --- chains: runs of consecutive rim vertices whose partners advance along one other rim ---
  struct Chain {
    std::vector<int32_t> a, b;  // vertex ids
  };
  std::vector<Chain> chains;
  for (size_t r = 0; r < rims.size(); ++r) {
    const auto& rim = rims[r];
    const int L = int(rim.size());
    if (L < 2) continue;
    // start after a vertex without partner, so a run does not wrap (cycles)
    int first = 0;
    if (cyclic[r])
      for (int i = 0; i < L; ++i)
        if (partner[rim[i]] < 0) { first = (i + 1) % L; break; }
    const int steps = L;
    int i = 0;
    while (i < steps) {
      const int32_t s = rim[(first + i) % L];
      if (partner[s] < 0) { ++i; continue; }
      const int target = rim_of[partner[s]];
      const int TL = int(rims[target].size());
      std::vector<int32_t> run{s};
      int dir = 0;
      int j = i + 1;
      for (; j < steps; ++j) {
        const int32_t s2 = rim[(first + j) % L];
        const int32_t p1 = partner[run.back()], p2 = partner[s2];
        if (p2 < 0 || rim_of[p2] != target) break;
        int delta = at[p2] - at[p1];
        if (cyclic[target]) {
          if (delta > TL / 2) delta -= TL;
          if (delta < -TL / 2) delta += TL;
        }
        if (std::abs(delta) > 4) break;
        const int sg = (delta > 0) - (delta < 0);
        if (sg != 0 && dir != 0 && sg != dir) break;
        if (sg != 0) dir = sg;
        run.push_back(s2);
      }
      i = j;
      // the partner path along the target rim
      Chain c;
      for (int32_t x : run) c.a.push_back(rim_vertices[x]);
      int p = at[partner[run.front()]];
      const int pe = at[partner[run.back()]];
      c.b.push_back(rim_vertices[rims[target][p]]);
      int guard = 0;
      while (p != pe && guard++ < TL) {
        p += dir == 0 ? 1 : dir;
        if (cyclic[target]) p = (p % TL + TL) % TL;
        if (p < 0 || p >= TL) break;
        c.b.push_back(rim_vertices[rims[target][p]]);
      }
      if (cyclic[r] && int(run.size()) == L && cyclic[target] && dir != 0) {
        // the whole ring faces the whole other ring (a tube cut across): close the strip on itself
        const int p0 = at[partner[run.front()]];
        guard = 0;
        while (p != p0 && guard++ < TL) {
          p = ((p + dir) % TL + TL) % TL;
          c.b.push_back(rim_vertices[rims[target][p]]);
        }
        if (p == p0) c.a.push_back(c.a.front());
      }
      if (int(std::max(c.a.size(), c.b.size())) >= o.min_chain) chains.push_back(std::move(c));
    }
  }
  std::stable_sort(chains.begin(), chains.end(), [](const Chain& x, const Chain& y) {
    return x.a.size() + x.b.size() > y.a.size() + y.b.size();
  });
  report_progress(progress, 0.75f);

  // --- zipper: greedy shortest diagonal, each triangle checked for manifoldness ---
  const size_t original = faces.size();
  std::vector<int32_t> strip_of;
  const double max_diag = o.max_diagonal * o.gap;
  auto dlen = [&](int32_t a, int32_t b) { return (pos(V, a) - pos(V, b)).norm(); };
  // a triangle on boundary edge (x, y) with apex z, oriented against the face on (x, y)
  auto make = [&](int32_t x, int32_t y, int32_t z, Tri& t) -> bool {
    if (x == y || y == z || x == z) return false;
    const auto* fs = ef.faces(x, y);
    if (fs == nullptr || fs->size() != 1) return false;  // not (or no longer) a boundary edge
    if (ef.count(y, z) > 1 || ef.count(z, x) > 1) return false;
    if (dlen(y, z) > max_diag || dlen(z, x) > max_diag) return false;
    t = runs(faces[(*fs)[0]], x, y) ? Tri{y, x, z} : Tri{x, y, z};
    return area(V, t) > 0;
  };
  for (size_t ci = 0; ci < chains.size(); ++ci) {
    if ((ci & 0xff) == 0) report_progress(progress, 0.75f + 0.25f * float(ci) / float(chains.size()));
    const Chain& c = chains[ci];
    const size_t m = c.a.size() - 1, n = c.b.size() - 1;
    if (dlen(c.a[0], c.b[0]) > max_diag || ef.count(c.a[0], c.b[0]) > 0) continue;
    size_t i = 0, j = 0;
    std::vector<Tri> strip;
    std::vector<double> diagonals{dlen(c.a[0], c.b[0])};
    const size_t base = faces.size();
    while (i < m || j < n) {
      Tri t;
      const bool can_a = i < m, can_b = j < n;
      const double da = can_a ? dlen(c.a[i + 1], c.b[j]) : INFINITY;
      const double db = can_b ? dlen(c.a[i], c.b[j + 1]) : INFINITY;
      bool took = false;
      for (int attempt = 0; attempt < 2 && !took; ++attempt) {
        const bool use_a = (attempt == 0) == (da <= db);
        if (use_a && can_a && make(c.a[i], c.a[i + 1], c.b[j], t)) {
          faces.push_back(t);
          ef.add(faces, int32_t(faces.size() - 1));
          diagonals.push_back(da);
          ++i;
          took = true;
        } else if (!use_a && can_b && make(c.b[j], c.b[j + 1], c.a[i], t)) {
          faces.push_back(t);
          ef.add(faces, int32_t(faces.size() - 1));
          diagonals.push_back(db);
          ++j;
          took = true;
        }
      }
      if (!took) break;
    }
    if (faces.size() == base) continue;
    double a = 0;
    for (size_t f = base; f < faces.size(); ++f) a += area(V, faces[f]);
    std::nth_element(diagonals.begin(), diagonals.begin() + diagonals.size() / 2, diagonals.end());
    res.strip_area.push_back(a);
    res.strip_gap.push_back(diagonals[diagonals.size() / 2]);
    strip_of.resize(faces.size() - original, res.strips);
    res.strips++;
  }
  res.new_faces = int64_t(faces.size() - original);
  res.strip = Eigen::Map<const VecXi>(strip_of.data(), Eigen::Index(strip_of.size()));
  for (auto& [k, fs] : ef.map)
    if (fs.size() == 2 && size_t(std::max(fs[0], fs[1])) >= original && size_t(std::min(fs[0], fs[1])) < original)
      res.bridged_edges++;
  res.faces.resize(Eigen::Index(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f) res.faces.row(Eigen::Index(f)) << faces[f][0], faces[f][1], faces[f][2];
  report_progress(progress, 1.f);
  return res;
}

}  // namespace rq
