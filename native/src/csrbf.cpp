// CSRBF fit (sparse SPD solve), evaluation, and the deformation of an insert onto a mesh.
#include "reliquary/csrbf.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "reliquary/mesh_index.h"
#include "reliquary/point_index.h"
#include "detail/mesh_rim.h"

namespace rq {

double wendland_c2(double r, double R) {
  if (!(r < R)) return 0.0;
  const double s = 1.0 - r / R;
  return s * s * s * s * (4.0 * r / R + 1.0);
}

namespace {
void require_finite(const Eigen::Ref<const RowMatX3f>& P, const char* what) {
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    if (!P.row(i).allFinite())
      throw std::invalid_argument(std::string(what) + ": row " + std::to_string(i) + " is not finite");
}
}  // namespace

CsrbfField csrbf_fit(const Eigen::Ref<const RowMatX3f>& C, const Eigen::Ref<const RowMatX3f>& D,
                     const CsrbfOptions& o) {
  if (C.rows() != D.rows())
    throw std::invalid_argument("csrbf_fit: " + std::to_string(C.rows()) + " centres but " +
                                std::to_string(D.rows()) + " displacements");
  if (!(o.support > 0) || !std::isfinite(o.support))
    throw std::invalid_argument("csrbf_fit: support radius must be > 0, got " + std::to_string(o.support));
  if (!(o.regularization >= 0)) throw std::invalid_argument("csrbf_fit: regularization must be >= 0");
  require_finite(C, "csrbf centres");
  require_finite(D, "csrbf displacements");
  CsrbfField field;
  field.centres = C;
  field.support = o.support;
  field.weights = RowMatX3d::Zero(C.rows(), 3);
  if (C.rows() == 0) return field;
  PointIndex index(C);
  std::vector<Eigen::Triplet<double>> triplets;
  for (Eigen::Index i = 0; i < C.rows(); ++i) {
    Neighbours nb = index.radius_search(C.row(i).transpose(), float(o.support));
    for (size_t k = 0; k < nb.indices.size(); ++k) {
      const int j = nb.indices[k];
      if (j < i) continue;  // lower triangle only (SimplicialLDLT reads it)
      const double r = (C.row(i).cast<double>() - C.row(j).cast<double>()).norm();
      double v = wendland_c2(r, o.support);
      if (j == i) v += o.regularization;
      if (v != 0) triplets.emplace_back(j, i, v);
    }
  }
  Eigen::SparseMatrix<double> A(C.rows(), C.rows());
  A.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver(A);
  if (solver.info() != Eigen::Success || (solver.vectorD().array() <= 0).any())
    throw std::invalid_argument("csrbf_fit: the interpolation system is singular (coincident centres?); "
                                "use a regularization > 0");
  Eigen::MatrixXd rhs = D.cast<double>();
  Eigen::MatrixXd w = solver.solve(rhs);
  if (!w.allFinite()) throw std::invalid_argument("csrbf_fit: the solve failed (ill-conditioned centres)");
  field.weights = w;
  return field;
}

RowMatX3f csrbf_evaluate(const CsrbfField& f, const Eigen::Ref<const RowMatX3f>& X) {
  RowMatX3f out = RowMatX3f::Zero(X.rows(), 3);
  if (f.centres.rows() == 0) return out;
  require_finite(X, "csrbf queries");
  PointIndex index(f.centres);
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    Neighbours nb = index.radius_search(X.row(i).transpose(), float(f.support));
    Eigen::RowVector3d d = Eigen::RowVector3d::Zero();
    for (int j : nb.indices) {
      const double r = (X.row(i).cast<double>() - f.centres.row(j).cast<double>()).norm();
      d += wendland_c2(r, f.support) * f.weights.row(j);
    }
    out.row(i) = d.cast<float>();
  }
  return out;
}

CsrbfDeformResult csrbf_deform(const Eigen::Ref<const RowMatX3f>& Vi, const Eigen::Ref<const RowMatX3i>& Fi,
                               const Eigen::Ref<const RowMatX3f>& Vo, const Eigen::Ref<const RowMatX3i>& Fo,
                               const CsrbfDeformOptions& o, const ProgressCallback& progress) {
  if (Vi.rows() == 0) throw std::invalid_argument("csrbf_deform: the insert has no vertices");
  if (Vo.rows() == 0 || Fo.rows() == 0)
    throw std::invalid_argument("csrbf_deform: the original mesh is empty (expected vertices and faces)");
  if (!(o.max_distance > 0)) throw std::invalid_argument("csrbf_deform: max_distance must be > 0");
  if (!(o.support > 0)) throw std::invalid_argument("csrbf_deform: support must be > 0");
  require_finite(Vi, "insert vertices");
  require_finite(Vo, "original vertices");
  for (Eigen::Index f = 0; f < Fi.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (Fi(f, k) < 0 || Fi(f, k) >= Vi.rows())
        throw std::invalid_argument("csrbf_deform: insert face " + std::to_string(f) + " has an index out of range");
  for (Eigen::Index f = 0; f < Fo.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (Fo(f, k) < 0 || Fo(f, k) >= Vo.rows())
        throw std::invalid_argument("csrbf_deform: original face " + std::to_string(f) + " has an index out of range");

  MeshIndex mesh(Vo, Fo);
  ClosestPointOptions co;
  co.max_distance = float(o.max_distance * 4);
  ClosestPoints cp = mesh.closest_points(Vi, co);
  report_progress(progress, 0.2f);

  std::vector<uint8_t> eligible(Vi.rows(), 1);
  if (o.boundary_only) {
    std::fill(eligible.begin(), eligible.end(), 0);
    std::map<std::pair<int, int>, int> edges;
    for (Eigen::Index f = 0; f < Fi.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        int a = Fi(f, k), b = Fi(f, (k + 1) % 3);
        edges[{std::min(a, b), std::max(a, b)}]++;
      }
    for (auto& [e, n] : edges)
      if (n == 1) eligible[e.first] = eligible[e.second] = 1;
  }
  // Vertex normals of the insert (area-weighted) and triangle normals of the original.
  const bool check_normals = o.max_normal_angle < 180;
  const double cos_max = std::cos(o.max_normal_angle * M_PI / 180.0);
  RowMatX3f N = RowMatX3f::Zero(Vi.rows(), 3);
  if (check_normals)
    for (Eigen::Index f = 0; f < Fi.rows(); ++f) {
      Eigen::RowVector3f a = Vi.row(Fi(f, 0)), b = Vi.row(Fi(f, 1)), c = Vi.row(Fi(f, 2));
      Eigen::RowVector3f n = (b - a).cross(c - a);
      for (int k = 0; k < 3; ++k) N.row(Fi(f, k)) += n;
    }
  // The insert may be oriented either way against the mesh: take the orientation most nearby
  // pairs agree on, then reject pairs facing the other way (the back of an object near a wall).
  int sign = 1;
  if (check_normals) {
    double vote = 0;
    for (Eigen::Index i = 0; i < Vi.rows(); ++i) {
      const int t = cp.triangles(i);
      if (t < 0 || !(cp.distances(i) <= o.max_distance)) continue;
      Eigen::Vector3f a = Vo.row(Fo(t, 0)), b = Vo.row(Fo(t, 1)), c = Vo.row(Fo(t, 2));
      Eigen::Vector3f m = (b - a).cross(c - a);
      Eigen::Vector3f nn = N.row(i);
      if (m.norm() > 0 && nn.norm() > 0) vote += m.normalized().dot(nn.normalized());
    }
    sign = vote >= 0 ? 1 : -1;
  }
  auto compatible = [&](Eigen::Index i) {
    if (!check_normals) return true;
    const int t = cp.triangles(i);
    Eigen::Vector3f a = Vo.row(Fo(t, 0)), b = Vo.row(Fo(t, 1)), c = Vo.row(Fo(t, 2));
    Eigen::Vector3f m = (b - a).cross(c - a);
    Eigen::Vector3f n = N.row(i);
    if (m.norm() == 0 || n.norm() == 0) return true;  // undefined: do not reject on it
    return double(sign) * double(m.normalized().dot(n.normalized())) >= cos_max;
  };
  // Pairs sorted by distance; rejected beyond the threshold; thinned on a hash grid.
  double mean_edge = 0;
  for (Eigen::Index f = 0; f < Fi.rows(); ++f)
    for (int k = 0; k < 3; ++k) mean_edge += (Vi.row(Fi(f, k)) - Vi.row(Fi(f, (k + 1) % 3))).norm();
  if (Fi.rows() > 0) mean_edge /= 3.0 * Fi.rows();
  std::unique_ptr<detail::MeshRim> rim;
  const double rim_tol = o.rim_tolerance > 0 ? o.rim_tolerance : mean_edge;
  if (o.reject_boundary) rim = std::make_unique<detail::MeshRim>(Fo, Vo.rows());
  auto off_rim = [&](Eigen::Index i) {
    const int t = cp.triangles(i);
    if (!rim || !rim->on_rim(Fo, t, cp.barycentrics.row(i).transpose())) return true;
    Eigen::Vector3f a = Vo.row(Fo(t, 0)), b = Vo.row(Fo(t, 1)), c = Vo.row(Fo(t, 2));
    Eigen::Vector3f m = (b - a).cross(c - a);
    const Eigen::Vector3f d = cp.points.row(i) - Vi.row(i);
    if (m.norm() == 0) return false;
    m.normalize();
    return double((d - d.dot(m) * m).norm()) <= rim_tol;  // sideways offset
  };
  std::vector<int> order;
  for (Eigen::Index i = 0; i < Vi.rows(); ++i)
    if (eligible[i] && cp.triangles(i) >= 0 && cp.distances(i) <= o.max_distance && compatible(i) && off_rim(i))
      order.push_back(int(i));
  if (order.empty())
    throw std::invalid_argument("csrbf_deform: no insert vertex lies within max_distance " +
                                std::to_string(o.max_distance) + " of the original mesh (is the patch near the surface?)");
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cp.distances(a) < cp.distances(b); });
  const double h = o.min_centre_spacing > 0 ? o.min_centre_spacing
                 : mean_edge > 0 ? std::min(o.support / 8, 0.5 * mean_edge) : o.support / 8;
  std::unordered_map<int64_t, std::vector<int>> grid;
  auto key = [&](const Eigen::Vector3f& p, int dx, int dy, int dz) {
    int64_t x = int64_t(std::floor(p.x() / h)) + dx, y = int64_t(std::floor(p.y() / h)) + dy,
            z = int64_t(std::floor(p.z() / h)) + dz;
    return (x * 73856093) ^ (y * 19349663) ^ (z * 83492791);
  };
  std::vector<int> kept;
  for (int i : order) {
    Eigen::Vector3f p = Vi.row(i);
    bool clash = false;
    for (int dx = -1; dx <= 1 && !clash; ++dx)
      for (int dy = -1; dy <= 1 && !clash; ++dy)
        for (int dz = -1; dz <= 1 && !clash; ++dz) {
          auto it = grid.find(key(p, dx, dy, dz));
          if (it == grid.end()) continue;
          for (int j : it->second)
            if ((Vi.row(j) - Vi.row(i)).norm() < h) { clash = true; break; }
        }
    if (clash) continue;
    grid[key(p, 0, 0, 0)].push_back(i);
    kept.push_back(i);
  }
  RowMatX3f C(kept.size(), 3), D(kept.size(), 3);
  for (size_t k = 0; k < kept.size(); ++k) {
    C.row(k) = Vi.row(kept[k]);
    D.row(k) = cp.points.row(kept[k]) - Vi.row(kept[k]);
  }
  report_progress(progress, 0.4f);
  CsrbfOptions fo;
  fo.support = o.support;
  fo.regularization = o.regularization;
  CsrbfField field = csrbf_fit(C, D, fo);
  report_progress(progress, 0.7f);
  CsrbfDeformResult res;
  res.vertices = Vi + csrbf_evaluate(field, Vi);
  res.constraints = int(kept.size());
  res.gap_before = cp.distances;
  res.gap_after = mesh.closest_points(res.vertices, co).distances;
  report_progress(progress, 1.f);
  return res;
}

}  // namespace rq
