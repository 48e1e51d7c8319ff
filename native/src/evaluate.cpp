// Reconstruction metrics against ground truth (see evaluate.h).
#include "reliquary/evaluate.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "detail/near_points.h"
#include "reliquary/mesh_index.h"

namespace rq {

namespace {

uint64_t mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
double unit(uint64_t x) { return (double(mix(x) >> 11) + 0.5) / double(1ull << 53); }

double triangle_area(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F, Eigen::Index f) {
  const Eigen::Vector3d a = V.row(F(f, 0)).cast<double>().transpose(), b = V.row(F(f, 1)).cast<double>().transpose(),
                        c = V.row(F(f, 2)).cast<double>().transpose();
  return 0.5 * (b - a).cross(c - a).norm();
}

void check_faces(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F, const char* what) {
  for (Eigen::Index i = 0; i < F.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      if (F(i, k) < 0 || F(i, k) >= V.rows())
        throw std::invalid_argument(std::string(what) + ": face " + std::to_string(i) + " refers to vertex " +
                                    std::to_string(F(i, k)) + ", expected an index in [0, " +
                                    std::to_string(V.rows()) + ")");
  if (!V.allFinite()) throw std::invalid_argument(std::string(what) + ": vertices contain NaN or inf");
}

struct Find {
  std::vector<int32_t> parent;
  explicit Find(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int32_t root(int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(int32_t a, int32_t b) {
    a = root(a), b = root(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace

MeshTopology mesh_topology(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F) {
  check_faces(V, F, "mesh_topology");
  MeshTopology t;
  t.vertices = V.rows();
  t.triangles = F.rows();
  std::vector<uint64_t> edges;
  edges.reserve(size_t(3 * F.rows()));
  Find uf(size_t(V.rows()));
  std::vector<uint8_t> used(size_t(V.rows()), 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int32_t a = F(f, 0), b = F(f, 1), c = F(f, 2);
    const double area = triangle_area(V, F, f);
    t.area += area;
    if (a == b || b == c || a == c || !(area > 0)) ++t.degenerate_triangles;
    const int32_t v[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      used[size_t(v[k])] = 1;
      const uint32_t p = uint32_t(v[k]), q = uint32_t(v[(k + 1) % 3]);
      if (p == q) continue;
      edges.push_back(uint64_t(std::min(p, q)) << 32 | std::max(p, q));
    }
    uf.join(a, b);
    uf.join(b, c);
  }
  tbb::parallel_sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    ++t.edges;
    if (j - i == 1) ++t.boundary_edges;
    else if (j - i > 2) ++t.nonmanifold_edges;
    i = j;
  }
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (used[size_t(v)] && uf.root(int32_t(v)) == int32_t(v)) ++t.components;
  return t;
}

SurfaceSamples sample_surface(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                              int64_t count, uint64_t seed) {
  check_faces(V, F, "sample_surface");
  if (count < 0) throw std::invalid_argument("sample_surface: count must be non-negative");
  std::vector<double> cdf(size_t(F.rows()));
  double total = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) cdf[size_t(f)] = total += triangle_area(V, F, f);
  if (F.rows() == 0 || !(total > 0))
    throw std::invalid_argument("sample_surface: the mesh has no area to sample (" + std::to_string(F.rows()) +
                                " triangles)");
  SurfaceSamples s;
  s.points.resize(count, 3);
  s.triangles.resize(count);
  const uint64_t base = mix(seed ^ 0x5A3F1E);
  tbb::parallel_for(int64_t(0), count, [&](int64_t i) {
    const uint64_t k = base + 3 * uint64_t(i);
    const double pick = unit(k) * total;
    Eigen::Index f = Eigen::Index(std::lower_bound(cdf.begin(), cdf.end(), pick) - cdf.begin());
    f = std::min<Eigen::Index>(f, F.rows() - 1);
    while (f > 0 && cdf[size_t(f)] == cdf[size_t(f) - 1]) --f;  // never a zero-area triangle
    const double r1 = std::sqrt(unit(k + 1)), r2 = unit(k + 2);
    const Eigen::Vector3d a = V.row(F(f, 0)).cast<double>().transpose(), b = V.row(F(f, 1)).cast<double>().transpose(),
                          c = V.row(F(f, 2)).cast<double>().transpose();
    s.points.row(i) = ((1 - r1) * a + r1 * (1 - r2) * b + r1 * r2 * c).cast<float>().transpose();
    s.triangles[i] = int32_t(f);
  });
  return s;
}

Evaluation evaluate_reconstruction(const Eigen::Ref<const RowMatX3f>& Vr, const Eigen::Ref<const RowMatX3i>& Fr,
                                   const Eigen::Ref<const RowMatX3f>& Vt, const Eigen::Ref<const RowMatX3i>& Ft,
                                   const Eigen::Ref<const RowMatX3f>& scan, const EvaluateOptions& o,
    const ProgressCallback& progress) {
  if (!(o.tau > 0) || !std::isfinite(o.tau))
    throw std::invalid_argument("evaluate: tau must be a positive distance, got " + std::to_string(o.tau));
  if (o.samples < 1) throw std::invalid_argument("evaluate: samples must be at least 1");
  if (!(o.visibility_radius >= 0) || !std::isfinite(o.visibility_radius))
    throw std::invalid_argument("evaluate: visibility_radius must be a distance >= 0 (0 = tau), got " +
                                std::to_string(o.visibility_radius));
  if (Fr.rows() == 0)
    throw std::invalid_argument("evaluate: the reconstruction is empty (0 triangles): nothing to evaluate");
  if (Ft.rows() == 0) throw std::invalid_argument("evaluate: the reference mesh is empty (0 triangles)");
  Evaluation e;
  e.reconstruction = mesh_topology(Vr, Fr);
  e.reference = mesh_topology(Vt, Ft);
  if (!(e.reconstruction.area > 0))
    throw std::invalid_argument("evaluate: the reconstruction has zero area (all " + std::to_string(Fr.rows()) +
                                " triangles degenerate)");
  if (!(e.reference.area > 0)) throw std::invalid_argument("evaluate: the reference mesh has zero area");
  report_progress(progress, 0.02f);

  const SurfaceSamples sr = sample_surface(Vr, Fr, o.samples, o.seed);
  const SurfaceSamples st = sample_surface(Vt, Ft, o.samples, o.seed + 1);
  MeshIndex truth(Vt, Ft), recon(Vr, Fr);
  report_progress(progress, 0.1f);
  ClosestPointOptions co;
  const VecXf d_rt =
      truth.closest_points(sr.points, co, [&](float f) { return !progress || progress(0.1f + 0.35f * f); }).distances;
  const VecXf d_tr =
      recon.closest_points(st.points, co, [&](float f) { return !progress || progress(0.45f + 0.35f * f); }).distances;

  std::vector<uint8_t> visible(size_t(st.points.rows()), 1);
  if (scan.rows() > 0) {
    e.visibility_known = true;
    const float r = float(o.visibility_radius > 0 ? o.visibility_radius : o.tau);
    visible = detail::has_point_within(scan, st.points, r, [&](float f) {
      return !progress || progress(0.8f + 0.18f * f);
    });
  }
  const float tau = float(o.tau);
  int64_t within_r = 0, within_t = 0, within_t_all = 0, vis = 0, unseen = 0, unseen_within = 0;
  double sum_r = 0, sum_t = 0, max_r = 0, max_t = 0;
  for (Eigen::Index i = 0; i < d_rt.size(); ++i) {
    within_r += d_rt[i] <= tau;
    sum_r += d_rt[i];
    max_r = std::max(max_r, double(d_rt[i]));
  }
  for (Eigen::Index i = 0; i < d_tr.size(); ++i) {
    const bool ok = d_tr[i] <= tau;
    within_t_all += ok;
    if (visible[size_t(i)]) {
      ++vis;
      within_t += ok;
      sum_t += d_tr[i];
      max_t = std::max(max_t, double(d_tr[i]));
    } else {
      ++unseen;
      unseen_within += ok;
    }
  }
  const double n_r = double(d_rt.size());
  e.reconstruction_samples = int64_t(d_rt.size());
  e.reference_samples = int64_t(d_tr.size());
  e.visible_samples = vis;
  e.precision = within_r / n_r;
  e.recall = vis > 0 ? double(within_t) / double(vis) : 0.0;
  e.fscore = e.precision + e.recall > 0 ? 2 * e.precision * e.recall / (e.precision + e.recall) : 0.0;
  e.accuracy = sum_r / n_r;
  e.completeness = vis > 0 ? sum_t / double(vis) : 0.0;
  e.chamfer = 0.5 * (e.accuracy + e.completeness);
  e.hausdorff = std::max(max_r, max_t);
  e.recall_all = double(within_t_all) / double(d_tr.size());
  e.unseen_fraction = double(unseen) / double(d_tr.size());
  e.unseen_covered = unseen > 0 ? double(unseen_within) / double(unseen) : 0.0;
  report_progress(progress, 1.f);
  return e;
}

std::vector<uint8_t> visible_from_stations(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                                           const Eigen::Ref<const RowMatX3f>& points,
                                           const std::vector<Eigen::Vector3d>& stations,
                                           const LineOfSightOptions& o) {
  MeshIndex index(V, F);
  std::vector<uint8_t> out(size_t(points.rows()), 0);
  const double sin_min = std::sin(o.elevation_min_deg * 3.14159265358979323846 / 180.0);
  tbb::parallel_for(Eigen::Index(0), points.rows(), [&](Eigen::Index i) {
    const Eigen::Vector3d p = points.row(i).cast<double>().transpose();
    for (const Eigen::Vector3d& s : stations) {
      const Eigen::Vector3d d = p - s;
      const double len = d.norm();
      if (!(len >= o.min_range && len <= o.max_range) || d.z() / len < sin_min) continue;
      const Eigen::Vector3f dir = (d / len).cast<float>();
      const auto h = index.first_hit(s.cast<float>(), dir, 0.f, float(len + o.tolerance));
      if (h.triangle >= 0 && h.distance >= len - o.tolerance && h.distance >= o.min_range) {
        out[size_t(i)] = 1;
        break;
      }
    }
  });
  return out;
}

}  // namespace rq
