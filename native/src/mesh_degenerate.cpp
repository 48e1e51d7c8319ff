// Zero-area triangles out of a mesh: flips, collapses, then drops (mesh_degenerate.h).
// The arithmetic is the one reconstruction.drop_degenerate did in numpy (float64 differences,
// cross product component by component, squared lengths summed x, y, z in that order), so the
// same slivers are found and each is fixed the same way: the result is the same face array.
#include "reliquary/mesh_degenerate.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include <tbb/parallel_for.h>

namespace rq {

namespace {

using Face = std::array<int32_t, 3>;

void validate(Eigen::Index n_vertices, const Eigen::Ref<const RowMatX3i>& F) {
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= n_vertices)
        throw std::invalid_argument("drop_degenerate: face " + std::to_string(f) + " has vertex index " +
                                    std::to_string(F(f, k)) + ", expected [0, " + std::to_string(n_vertices) + ")");
}

struct Geometry {
  const Eigen::Ref<const RowMatX3f>& V;
  double c(int32_t i, int k) const { return double(V(i, k)); }
  // squared distance, summed x, y, z in order (numpy's sum of a 3-vector)
  double dist2(int32_t a, int32_t b) const {
    const double dx = c(b, 0) - c(a, 0), dy = c(b, 1) - c(a, 1), dz = c(b, 2) - c(a, 2);
    return dx * dx + dy * dy + dz * dz;
  }
  bool zero_area(const Face& f) const {
    const double u0 = c(f[1], 0) - c(f[0], 0), u1 = c(f[1], 1) - c(f[0], 1), u2 = c(f[1], 2) - c(f[0], 2);
    const double w0 = c(f[2], 0) - c(f[0], 0), w1 = c(f[2], 1) - c(f[0], 1), w2 = c(f[2], 2) - c(f[0], 2);
    const double n0 = u1 * w2 - u2 * w1, n1 = u2 * w0 - u0 * w2, n2 = u0 * w1 - u1 * w0;
    return n0 * n0 + n1 * n1 + n2 * n2 == 0.0;  // non-negative terms: 0 only when each is
  }
  // the corner k starting the longest edge (k, k+1); the first one on ties
  int longest(const Face& f) const {
    const double l[3] = {dist2(f[0], f[1]), dist2(f[1], f[2]), dist2(f[2], f[0])};
    int k = 0;
    for (int j = 1; j < 3; ++j)
      if (l[j] > l[k]) k = j;
    return k;
  }
};

bool repeated(const Face& f) { return f[0] == f[1] || f[1] == f[2] || f[0] == f[2]; }

std::vector<int32_t> zero_area_faces(const Geometry& g, const std::vector<Face>& f) {
  std::vector<uint8_t> mask(f.size());
  tbb::parallel_for(size_t(0), f.size(), [&](size_t i) { mask[i] = g.zero_area(f[i]); });
  std::vector<int32_t> bad;
  for (size_t i = 0; i < f.size(); ++i)
    if (mask[i]) bad.push_back(int32_t(i));
  return bad;
}

// the faces touching a vertex of a bad face, ascending (only they can be a sliver's neighbour or
// hold an edge a fix would make)
std::vector<int32_t> near_faces(const std::vector<Face>& f, const std::vector<int32_t>& bad, size_t n_vertices) {
  std::vector<uint8_t> mark(n_vertices, 0);
  for (int32_t i : bad)
    for (int32_t x : f[size_t(i)]) mark[size_t(x)] = 1;
  std::vector<uint8_t> is_near(f.size());
  tbb::parallel_for(size_t(0), f.size(), [&](size_t i) {
    is_near[i] = mark[size_t(f[i][0])] | mark[size_t(f[i][1])] | mark[size_t(f[i][2])];
  });
  std::vector<int32_t> near;
  for (size_t i = 0; i < f.size(); ++i)
    if (is_near[i]) near.push_back(int32_t(i));
  return near;
}

void erase_rows(std::vector<Face>& f, const std::vector<uint8_t>& gone) {
  size_t w = 0;
  for (size_t i = 0; i < f.size(); ++i)
    if (!gone[i]) f[w++] = f[i];
  f.resize(w);
}

uint64_t directed_key(int32_t a, int32_t b) { return (uint64_t(uint32_t(a)) << 32) | uint32_t(b); }

// One round of flips; returns false when there was no sliver.
bool flip_round(const Geometry& g, std::vector<Face>& f, size_t n_vertices, DegenerateResult& r) {
  const std::vector<int32_t> bad = zero_area_faces(g, f);
  if (bad.empty()) return false;
  // directed edge -> (face, corner) of the near faces, kept up to date as faces are flipped
  std::unordered_map<uint64_t, std::vector<std::pair<int32_t, int>>> directed;
  auto learn = [&](int32_t i) {
    const Face& row = f[size_t(i)];
    for (int c = 0; c < 3; ++c) directed[directed_key(row[c], row[(c + 1) % 3])].push_back({i, c});
  };
  auto forget = [&](int32_t i) {
    const Face& row = f[size_t(i)];
    for (int c = 0; c < 3; ++c) {
      auto it = directed.find(directed_key(row[c], row[(c + 1) % 3]));
      if (it == directed.end()) continue;
      auto& v = it->second;
      v.erase(std::remove_if(v.begin(), v.end(), [&](const auto& x) { return x.first == i; }), v.end());
    }
  };
  auto has = [&](int32_t a, int32_t b) {
    auto it = directed.find(directed_key(a, b));
    return it != directed.end() && !it->second.empty();
  };
  for (int32_t i : near_faces(f, bad, n_vertices)) learn(i);
  std::vector<uint8_t> drop(f.size(), 0);
  int64_t dropped = 0;
  for (int32_t i : bad) {
    const Face row = f[size_t(i)];
    if (repeated(row)) {
      drop[size_t(i)] = 1, ++dropped;
      continue;
    }
    const int k = g.longest(row);
    const int32_t a = row[k], b = row[(k + 1) % 3], o = row[(k + 2) % 3];
    auto twins = directed.find(directed_key(b, a));
    if (twins == directed.end() || twins->second.size() != 1) {
      drop[size_t(i)] = 1, ++dropped;  // boundary (or a non-manifold edge): the sliver covers nothing
      continue;
    }
    const auto [j, c] = twins->second.front();
    const int32_t d = f[size_t(j)][(c + 2) % 3];
    if (d == o || has(o, d) || has(d, o)) continue;  // the new edge o-d exists already: leave this one
    forget(i);
    forget(j);
    f[size_t(i)] = {a, d, o};
    f[size_t(j)] = {d, b, o};
    learn(i);
    learn(j);
    ++r.flipped;
  }
  if (dropped) erase_rows(f, drop);
  r.dropped += dropped;
  return true;
}

std::vector<int32_t> sorted_unique(std::vector<int32_t> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// One round of collapses; returns false when nothing was collapsed (or there was no sliver).
bool collapse_round(const Geometry& g, std::vector<Face>& f, size_t n_vertices, DegenerateResult& r) {
  const std::vector<int32_t> bad = zero_area_faces(g, f);
  if (bad.empty()) return false;
  // vertex -> the near faces holding it at the start of the round (not updated by collapses, as
  // before: the touched vertices below keep a round's collapses apart)
  std::unordered_map<int32_t, std::vector<int32_t>> faces_of;
  for (int32_t i : near_faces(f, bad, n_vertices))
    for (int32_t x : f[size_t(i)]) {
      auto& v = faces_of[x];
      if (v.empty() || v.back() != i) v.push_back(i);  // ascending, once per face
    }
  static const std::vector<int32_t> none;
  auto fans = [&](int32_t x) -> const std::vector<int32_t>& {
    auto it = faces_of.find(x);
    return it == faces_of.end() ? none : it->second;
  };
  auto ring = [&](int32_t x) {  // the vertices of x's faces (as they are now) but x
    std::vector<int32_t> out;
    for (int32_t i : fans(x))
      for (int32_t y : f[size_t(i)])
        if (y != x) out.push_back(y);
    return sorted_unique(std::move(out));
  };
  std::vector<uint8_t> touched(n_vertices, 0), gone(f.size(), 0);
  int64_t n_gone = 0;
  for (int32_t i : bad) {
    const Face row = f[size_t(i)];
    if (gone[size_t(i)] || touched[size_t(row[0])] || touched[size_t(row[1])] || touched[size_t(row[2])] ||
        repeated(row))
      continue;
    const int k = g.longest(row);
    const int32_t a = row[k], b = row[(k + 1) % 3], o = row[(k + 2) % 3];
    const int32_t ends[2] = {a, b};
    const bool b_first = g.dist2(o, b) < g.dist2(o, a);  // the nearer end first (a on ties)
    for (int e = 0; e < 2; ++e) {
      const int32_t t = ends[b_first ? 1 - e : e];
      const auto& fo = fans(o);
      const auto& ft = fans(t);
      std::vector<int32_t> shared;  // faces on the edge o-t
      std::set_intersection(fo.begin(), fo.end(), ft.begin(), ft.end(), std::back_inserter(shared));
      if (shared.empty()) continue;
      std::vector<int32_t> across;
      for (int32_t j : shared)
        for (int32_t y : f[size_t(j)])
          if (y != o && y != t) across.push_back(y);
      across = sorted_unique(std::move(across));
      const std::vector<int32_t> ro = ring(o), rt = ring(t);
      std::vector<int32_t> common;
      std::set_intersection(ro.begin(), ro.end(), rt.begin(), rt.end(), std::back_inserter(common));
      if (common != across) continue;  // collapsing would glue two sheets together
      for (int32_t j : fo)
        if (!std::binary_search(shared.begin(), shared.end(), j))
          for (int32_t& x : f[size_t(j)])
            if (x == o) x = t;
      for (int32_t j : shared)
        if (!gone[size_t(j)]) gone[size_t(j)] = 1, ++n_gone;
      for (int32_t y : ring(o)) touched[size_t(y)] = 1;
      for (int32_t y : ring(t)) touched[size_t(y)] = 1;
      touched[size_t(o)] = touched[size_t(t)] = 1;
      break;
    }
  }
  if (n_gone == 0) return false;
  erase_rows(f, gone);
  r.collapsed += n_gone;
  return true;
}

}  // namespace

std::vector<uint8_t> zero_area_mask(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F) {
  validate(V.rows(), F);
  const Geometry g{V};
  std::vector<uint8_t> mask(size_t(F.rows()));
  tbb::parallel_for(Eigen::Index(0), F.rows(), [&](Eigen::Index i) {
    mask[size_t(i)] = g.zero_area(Face{F(i, 0), F(i, 1), F(i, 2)});
  });
  return mask;
}

DegenerateResult drop_degenerate(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                                 const DegenerateOptions& options, const ProgressCallback& progress) {
  if (options.passes < 0)
    throw std::invalid_argument("drop_degenerate: passes must be >= 0, got " + std::to_string(options.passes));
  validate(V.rows(), F);
  const Geometry g{V};
  const size_t n_vertices = size_t(V.rows());
  std::vector<Face> f(size_t(F.rows()));
  for (Eigen::Index i = 0; i < F.rows(); ++i) f[size_t(i)] = {F(i, 0), F(i, 1), F(i, 2)};
  DegenerateResult r;
  const float steps = float(2 * options.passes + 1);
  int step = 0;
  for (int p = 0; p < options.passes; ++p) {
    report_progress(progress, float(step++) / steps);
    if (!flip_round(g, f, n_vertices, r)) break;
  }
  step = options.passes;
  for (int p = 0; p < options.passes; ++p) {
    report_progress(progress, float(step++) / steps);
    if (!collapse_round(g, f, n_vertices, r)) break;
  }
  report_progress(progress, float(2 * options.passes) / steps);
  // the last few sit on coincident vertices where a collapse would glue two sheets: dropped (they
  // cover nothing; each leaves a loop of zero area), so no written mesh has a zero-area triangle
  const std::vector<int32_t> left = zero_area_faces(g, f);
  if (!left.empty()) {
    std::vector<uint8_t> gone(f.size(), 0);
    for (int32_t i : left) gone[size_t(i)] = 1;
    erase_rows(f, gone);
    r.dropped += int64_t(left.size());
  }
  r.fixed = r.flipped + r.dropped + r.collapsed;
  r.faces.resize(Eigen::Index(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i)
    for (int k = 0; k < 3; ++k) r.faces(Eigen::Index(i), k) = f[i][size_t(k)];
  report_progress(progress, 1.f);
  return r;
}

}  // namespace rq
