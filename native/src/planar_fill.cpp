// Bounding-plane insertion (paper Fig. 9) with coverage-aware inserts and diffused colour; the
// face chosen, and the insert trimmed, by what the stations saw (free space along their rays).
#include "reliquary/planar_fill.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "reliquary/csrbf.h"
#include "reliquary/icp.h"
#include "reliquary/mesh_index.h"
#include "reliquary/point_index.h"
#include "reliquary/spacing.h"

namespace rq {

OrientedBox oriented_bounding_box(const Eigen::Ref<const RowMatX3f>& P, double trim) {
  if (P.rows() == 0) throw std::invalid_argument("oriented_bounding_box: no points (expected #P >= 1)");
  if (!P.allFinite()) throw std::invalid_argument("oriented_bounding_box: the points are not all finite");
  if (!(trim >= 0 && trim < 0.5))
    throw std::invalid_argument("oriented_bounding_box: trim must be in [0, 0.5), got " + std::to_string(trim));
  Eigen::Vector3d mean = P.cast<double>().colwise().mean().transpose();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    Eigen::Vector3d d = P.row(i).transpose().cast<double>() - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Matrix3d A;
  A.col(0) = es.eigenvectors().col(2);  // largest first
  A.col(1) = es.eigenvectors().col(1);
  A.col(2) = A.col(0).cross(A.col(1)).normalized();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    Eigen::Vector3d q = A.transpose() * (P.row(i).transpose().cast<double>() - mean);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const Eigen::Index cut = static_cast<Eigen::Index>(trim * static_cast<double>(P.rows()));
  if (cut > 0) {
    std::vector<double> t(P.rows());
    for (int a = 0; a < 3; ++a) {
      for (Eigen::Index i = 0; i < P.rows(); ++i)
        t[i] = A.col(a).dot(P.row(i).transpose().cast<double>() - mean);
      std::nth_element(t.begin(), t.begin() + cut, t.end());
      const double tlo = t[cut];
      std::nth_element(t.begin(), t.end() - 1 - cut, t.end());
      const double thi = t[t.size() - 1 - cut];
      const double margin = 0.02 * (thi - tlo);
      lo(a) = std::max(lo(a), tlo - margin);
      hi(a) = std::min(hi(a), thi + margin);
    }
  }
  OrientedBox b;
  b.axes = A;
  b.centre = mean + A * (0.5 * (lo + hi));
  b.half_extents = 0.5 * (hi - lo);
  return b;
}

BoxFace box_face(const OrientedBox& box, int face) {
  if (face < 0 || face > 5) throw std::invalid_argument("box_face: face must be 0..5, got " + std::to_string(face));
  const int a = face / 2, u = (a + 1) % 3, v = (a + 2) % 3;
  const double side = face % 2 == 0 ? -1.0 : 1.0;
  BoxFace f;
  f.normal = side * box.axes.col(a);
  f.centre = box.centre + f.normal * box.half_extents(a);
  Eigen::Vector3d eu = box.axes.col(u) * box.half_extents(u), ev = box.axes.col(v) * box.half_extents(v);
  if (side < 0) std::swap(eu, ev);  // keep counter-clockwise seen from outside
  f.corners.row(0) = (f.centre - eu - ev).transpose();
  f.corners.row(1) = (f.centre + eu - ev).transpose();
  f.corners.row(2) = (f.centre + eu + ev).transpose();
  f.corners.row(3) = (f.centre - eu + ev).transpose();
  return f;
}

std::vector<int32_t> convex_hull_2d(const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>& P) {
  std::vector<int32_t> idx(P.rows());
  for (Eigen::Index i = 0; i < P.rows(); ++i) idx[i] = int32_t(i);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    return P(a, 0) < P(b, 0) || (P(a, 0) == P(b, 0) && P(a, 1) < P(b, 1));
  });
  if (idx.size() < 3) return idx;
  auto cross = [&](int o, int a, int b) {
    return (P(a, 0) - P(o, 0)) * (P(b, 1) - P(o, 1)) - (P(a, 1) - P(o, 1)) * (P(b, 0) - P(o, 0));
  };
  std::vector<int32_t> h(2 * idx.size());
  size_t k = 0;
  for (size_t i = 0; i < idx.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
    h[k++] = idx[i];
  }
  for (size_t i = idx.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
    h[k++] = idx[i];
  }
  h.resize(k - 1);
  return h;
}

namespace {

Eigen::Vector3d row3(const Eigen::Ref<const RowMatX3f>& P, Eigen::Index i) { return P.row(i).transpose().cast<double>(); }

// A convex polygon (counter-clockwise) in the plane's (u, v) coordinates.
bool inside_polygon(const std::vector<Eigen::Vector2d>& poly, double x, double y) {
  for (size_t k = 0; k < poly.size(); ++k) {
    const Eigen::Vector2d a = poly[k], b = poly[(k + 1) % poly.size()];
    if ((b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x()) < 0) return false;
  }
  return true;
}

// Nearest point of the polygon (the point itself when inside).
Eigen::Vector2d clamp_to_polygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
  if (inside_polygon(poly, q.x(), q.y())) return q;
  Eigen::Vector2d best = poly[0];
  double bd = 1e300;
  for (size_t k = 0; k < poly.size(); ++k) {
    const Eigen::Vector2d a = poly[k], e = poly[(k + 1) % poly.size()] - a;
    const double t = std::clamp((q - a).dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
    const Eigen::Vector2d c = a + t * e;
    if ((q - c).squaredNorm() < bd) { bd = (q - c).squaredNorm(); best = c; }
  }
  return best;
}

// One box face taken as far as the cells it would fill: registered plane, clipped hull, grid.
struct Candidate {
  int face = -1;
  BoxFace bf;
  int near_points = 0;
  Eigen::Matrix4d inv = Eigen::Matrix4d::Identity();
  double rmse = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero(), u = Eigen::Vector3d::Zero(),
                  v = Eigen::Vector3d::Zero();
  std::vector<int> proj_idx;
  int hull_vertices = 0;
  double margin = 0;
  std::vector<Eigen::Vector2d> poly;
  Eigen::Vector2d lo = Eigen::Vector2d::Zero();
  double cs = 0;
  int cu = 0, cv = 0;
  std::vector<uint8_t> keep;  // cells meeting the polygon
  std::vector<uint8_t> open;  // cells the insert fills (holes mode: not covered by the mesh)
  RowMatX3f centres;          // cell centres clamped onto the polygon
  std::vector<uint8_t> hiding;  // open cells through which a station saw the mesh
  int open_cells = 0, hiding_cells = 0;
  int facing = 0;  // +1 / -1: the mesh along the plane faces +n / -n; 0: no mesh along it
  int stations_in_front = 0;  // stations on the side of the plane most stand on (the test's)
};

// Registers box face `face` on the points near it and lays the insert's grid (the paper's steps
// up to the hull; in holes mode also which cells the mesh leaves open). Throws
// std::invalid_argument when the face sees too few points.
Candidate build_candidate(const Eigen::Ref<const RowMatX3f>& P, const OrientedBox& box, int face,
                          const PlanarFillOptions& o, double spacing, double near, double project, double coverage,
                          const MeshIndex* mesh, const Eigen::Ref<const RowMatX3f>& MV,
                          const Eigen::Ref<const RowMatX3i>& MF) {
  Candidate c;
  c.face = face;
  c.bf = box_face(box, face);
  const BoxFace& bf = c.bf;
  std::vector<int> near_idx;
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    if (std::abs((row3(P, i) - bf.centre).dot(bf.normal)) <= near) near_idx.push_back(int(i));
  c.near_points = int(near_idx.size());
  if (near_idx.size() < 3)
    throw std::invalid_argument("planar_fill: box face " + std::to_string(face) + " sees " +
                                std::to_string(near_idx.size()) + " points within " + std::to_string(near) +
                                " (need at least 3): choose another face or a larger near_distance");

  // The face as a dense plane mesh (the paper's subdivision), spacing capped to ~1e6 cells.
  const Eigen::Vector3d c0 = bf.corners.row(0).transpose(), eu = bf.corners.row(1).transpose() - c0,
                        ev = bf.corners.row(3).transpose() - c0;
  double gs = spacing;
  while ((eu.norm() / gs) * (ev.norm() / gs) > 1e6) gs *= 1.5;
  const int nu = std::max(1, int(std::ceil(eu.norm() / gs))), nv = std::max(1, int(std::ceil(ev.norm() / gs)));
  RowMatX3f GV((nu + 1) * (nv + 1), 3);
  RowMatX3i GF(2 * nu * nv, 3);
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i)
      GV.row(j * (nu + 1) + i) = (c0 + eu * (double(i) / nu) + ev * (double(j) / nv)).cast<float>().transpose();
  for (int j = 0, t = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      int a = j * (nu + 1) + i, b = a + 1, cc = a + nu + 2, d = a + nu + 1;
      GF.row(t++) << a, b, cc;
      GF.row(t++) << a, cc, d;
    }
  // Rigid ICP of the near points onto the plane mesh (trimmed: shelf edges are outliers); the
  // plane follows with the inverse motion.
  RowMatX3f NP(near_idx.size(), 3);
  for (size_t k = 0; k < near_idx.size(); ++k) NP.row(k) = P.row(near_idx[k]);
  IcpOptions io;
  io.method = IcpMethod::point_to_plane;
  io.max_iterations = o.icp_iterations;
  io.trim_fraction = o.icp_trim;
  io.max_correspondence_distance = float(2 * near);
  IcpResult ir = icp(NP, GV, GF, io);
  // Refine with a tight band (the projection threshold): objects standing near the wall (crania
  // against it) no longer pull the plane. Kept only if enough points remain.
  io.max_correspondence_distance = float(std::max(project, 1e-6));
  try {
    ir = icp(NP, GV, GF, io, ir.transform);
  } catch (const std::invalid_argument&) {
  }
  c.inv = ir.transform.inverse();
  c.rmse = ir.rmse;
  const Eigen::Matrix3d R = c.inv.topLeftCorner<3, 3>();
  c.n = (R * bf.normal).normalized();
  c.origin = R * bf.centre + c.inv.topRightCorner<3, 1>();
  c.u = (R * eu).normalized();
  c.v = c.n.cross(c.u).normalized();
  const Eigen::Vector3d origin = c.origin, n = c.n, u = c.u, v = c.v;

  // Project the points within the threshold; their 2D convex hull bounds the insert.
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    if (std::abs((row3(P, i) - origin).dot(n)) <= project) c.proj_idx.push_back(int(i));
  const std::vector<int>& proj_idx = c.proj_idx;
  if (proj_idx.size() < 3)
    throw std::invalid_argument("planar_fill: fewer than 3 points lie within " + std::to_string(project) +
                                " of the registered plane of box face " + std::to_string(face));
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> uv(proj_idx.size(), 2);
  for (size_t k = 0; k < proj_idx.size(); ++k) {
    Eigen::Vector3d d = row3(P, proj_idx[k]) - origin;
    uv(k, 0) = d.dot(u);
    uv(k, 1) = d.dot(v);
  }
  std::vector<int32_t> hull = convex_hull_2d(uv);
  c.hull_vertices = int(hull.size());
  if (hull.size() < 3)
    throw std::invalid_argument("planar_fill: the points projected onto box face " + std::to_string(face) +
                                " are collinear (no area to fill)");
  // The hull of noisy points lies outside the true outline by about the noise (its vertices are
  // the extremes): shrink it by a robust noise estimate so the insert does not overhang the
  // wall's real edge (into the floor, the vault).
  double margin = o.hull_margin;
  if (!std::isfinite(margin))
    throw std::invalid_argument("planar_fill: hull_margin must be finite (< 0 = from the noise), got " +
                                std::to_string(margin));
  if (margin < 0) {
    std::vector<double> ad(proj_idx.size());
    for (size_t k = 0; k < proj_idx.size(); ++k) ad[k] = std::abs((row3(P, proj_idx[k]) - origin).dot(n));
    std::nth_element(ad.begin(), ad.begin() + ad.size() / 2, ad.end());
    margin = std::min(2 * 1.4826 * ad[ad.size() / 2], spacing);
  }
  std::vector<Eigen::Vector2d>& poly = c.poly;
  for (int32_t h : hull) poly.emplace_back(uv(h, 0), uv(h, 1));
  if (margin > 0) {
    // Half-plane clipping (Sutherland-Hodgman) by each hull edge moved inward by the margin:
    // exact for a convex polygon, also when short edges vanish.
    std::vector<Eigen::Vector2d> cur = poly;
    for (size_t k = 0; k < poly.size() && cur.size() >= 3; ++k) {
      const Eigen::Vector2d a = poly[k], e = poly[(k + 1) % poly.size()] - a;
      const Eigen::Vector2d in = Eigen::Vector2d(-e.y(), e.x()).normalized();  // CCW: inward
      auto sd = [&](const Eigen::Vector2d& q) { return (q - a).dot(in) - margin; };
      std::vector<Eigen::Vector2d> next;
      for (size_t m = 0; m < cur.size(); ++m) {
        const Eigen::Vector2d p0 = cur[m], p1 = cur[(m + 1) % cur.size()];
        const double s0 = sd(p0), s1 = sd(p1);
        if (s0 >= 0) next.push_back(p0);
        if ((s0 >= 0) != (s1 >= 0)) next.push_back(p0 + (p1 - p0) * (s0 / (s0 - s1)));
      }
      cur.swap(next);
    }
    double area2 = 0;
    for (size_t m = 0; m < cur.size(); ++m) {
      const Eigen::Vector2d p0 = cur[m], p1 = cur[(m + 1) % cur.size()];
      area2 += p0.x() * p1.y() - p0.y() * p1.x();
    }
    if (cur.size() >= 3 && area2 > 0) poly.swap(cur);
    else margin = 0;  // thinner than the noise: keep the hull itself
  }
  c.margin = margin;
  Eigen::Vector2d lo = uv.colwise().minCoeff().transpose(), hi = uv.colwise().maxCoeff().transpose();
  double cs = spacing;
  while (((hi - lo).x() / cs) * ((hi - lo).y() / cs) > 4e6) cs *= 1.5;
  const int cu = std::max(1, int(std::ceil((hi - lo).x() / cs))), cv = std::max(1, int(std::ceil((hi - lo).y() / cs)));
  c.lo = lo;
  c.cs = cs;
  c.cu = cu;
  c.cv = cv;
  // A cell is kept when it meets the polygon (its centre or a corner inside); its vertices
  // outside are then moved onto the polygon, so the insert ends on the clipped outline.
  c.keep.assign(size_t(cu) * cv, 0);
  c.centres.resize(Eigen::Index(cu) * cv, 3);
  for (int j = 0; j < cv; ++j)
    for (int i = 0; i < cu; ++i) {
      const double x = lo.x() + (i + 0.5) * cs, y = lo.y() + (j + 0.5) * cs;
      bool meets = inside_polygon(poly, x, y);
      for (int k = 0; k < 4 && !meets; ++k)
        meets = inside_polygon(poly, x + (k % 2 ? 0.5 : -0.5) * cs, y + (k / 2 ? 0.5 : -0.5) * cs);
      c.keep[size_t(j) * cu + i] = meets;
      const Eigen::Vector2d q = clamp_to_polygon(poly, Eigen::Vector2d(x, y));
      c.centres.row(Eigen::Index(j) * cu + i) = (origin + u * q.x() + v * q.y()).cast<float>().transpose();
    }
  c.open = c.keep;
  if (mesh) {
    // Which side the surface along the plane faces (the insert is oriented the same way).
    ClosestPointOptions co;
    co.max_distance = float(coverage);
    ClosestPoints cp = mesh->closest_points(c.centres, co);
    double sum = 0;
    for (Eigen::Index k = 0; k < cp.triangles.size(); ++k) {
      const int t = cp.triangles(k);
      if (t < 0) continue;
      Eigen::Vector3d a = row3(MV, MF(t, 0)), b = row3(MV, MF(t, 1)), cc = row3(MV, MF(t, 2));
      Eigen::Vector3d m = (b - a).cross(cc - a);
      const double l = m.norm();
      if (l > 0 && std::abs(m.dot(n)) / l > 0.7) sum += m.dot(n) / l;
    }
    c.facing = sum > 0 ? 1 : (sum < 0 ? -1 : 0);
  }
  if (o.mode == PlanarFillMode::holes) {
    ClosestPointOptions co;
    co.max_distance = float(coverage);
    ClosestPoints cp = mesh->closest_points(c.centres, co);
    // Covered only by surface lying along the plane: a cranium or a shelf board in front of the
    // wall does not cover the wall behind it.
    const double cos_max = std::cos(30.0 * M_PI / 180.0);
    for (size_t k = 0; k < c.keep.size(); ++k) {
      const int t = cp.triangles(Eigen::Index(k));
      bool covered = false;
      if (t >= 0) {
        Eigen::Vector3d a = row3(MV, MF(t, 0)), b = row3(MV, MF(t, 1)), cc = row3(MV, MF(t, 2));
        Eigen::Vector3d m = (b - a).cross(cc - a);
        const double along = std::abs((cp.points.row(Eigen::Index(k)).transpose().cast<double>() - origin).dot(n));
        covered = m.norm() > 0 && std::abs(m.normalized().dot(n)) >= cos_max && along <= coverage;
      }
      c.open[k] = c.keep[k] && !covered;
    }
  }
  c.open_cells = int(std::count(c.open.begin(), c.open.end(), 1));
  c.hiding.assign(c.open.size(), 0);
  return c;
}

// The visibility test (free space seen by the scanners): the ray from each station S to the
// centre q of each open cell; when the mesh's first hit along it lies past the plane, farther
// than `tolerance` behind it, that station looked through q at scanned surface, so a solid
// insert at q would hide it. Counted per cell; progress from p0 to p1.
void test_visibility(Candidate& c, const MeshIndex& mesh, const Eigen::Ref<const RowMatX3f>& S, double tolerance,
                     const ProgressCallback& progress, float p0, float p1) {
  std::vector<int> cells;
  for (size_t k = 0; k < c.open.size(); ++k)
    if (c.open[k]) cells.push_back(int(k));
  // Only the stations on the side of the plane where most of them stand (the room): one behind
  // it (in a doorway's passage, beside the wall) would look at the insert through the solid the
  // surface bounds, which the component's mesh does not hold. (Not the mesh's orientation:
  // meshes from elsewhere need not be oriented.)
  std::vector<Eigen::Vector3d> plus, minus;
  for (Eigen::Index s = 0; s < S.rows(); ++s) {
    const Eigen::Vector3d p = S.row(s).transpose().cast<double>();
    const double side = (p - c.origin).dot(c.n);
    if (side > 0) plus.push_back(p);
    else if (side < 0) minus.push_back(p);
  }
  std::vector<Eigen::Vector3d> front = plus.size() >= minus.size() ? plus : minus;
  if (plus.size() == minus.size()) front.insert(front.end(), minus.begin(), minus.end());
  c.stations_in_front = int(front.size());
  const size_t batch = 4096;
  for (size_t b0 = 0; b0 < cells.size(); b0 += batch) {
    const size_t b1 = std::min(cells.size(), b0 + batch);
    tbb::parallel_for(tbb::blocked_range<size_t>(b0, b1), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t k = r.begin(); k < r.end(); ++k) {
        const int cell = cells[k];
        const Eigen::Vector3d q = c.centres.row(cell).transpose().cast<double>();
        for (const Eigen::Vector3d& o : front) {
          Eigen::Vector3d d = q - o;
          const double dist = d.norm();
          const double cosine = dist > 0 ? std::abs(d.dot(c.n)) / dist : 0;
          if (!(dist > 0) || cosine < 1e-3) continue;  // the station lies in the plane: no evidence
          d /= dist;
          // Only hits past the plane by more than the tolerance (measured along the normal).
          const double t_min = dist + tolerance / cosine;
          MeshIndex::Hit h = mesh.first_hit(o.cast<float>(), d.cast<float>(), 0.f);
          if (h.triangle >= 0 && double(h.distance) > t_min) {
            c.hiding[size_t(cell)] = 1;
            break;
          }
        }
      }
    });
    report_progress(progress, p0 + (p1 - p0) * float(b1) / float(cells.size()));
  }
  c.hiding_cells = int(std::count(c.hiding.begin(), c.hiding.end(), 1));
}

std::string percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100 * x);
  return buf;
}

}  // namespace

PlanarFillResult planar_fill(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const RowMatX3u8>& C,
                             const Eigen::Ref<const RowMatX3f>& MV, const Eigen::Ref<const RowMatX3i>& MF,
                             const PlanarFillOptions& o, const ProgressCallback& progress) {
  return planar_fill(P, C, MV, MF, RowMatX3f(0, 3), o, progress);
}

PlanarFillResult planar_fill(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const RowMatX3u8>& C,
                             const Eigen::Ref<const RowMatX3f>& MV, const Eigen::Ref<const RowMatX3i>& MF,
                             const Eigen::Ref<const RowMatX3f>& S, const PlanarFillOptions& o,
                             const ProgressCallback& progress) {
  if (P.rows() < 3) throw std::invalid_argument("planar_fill: expected at least 3 component points, got " + std::to_string(P.rows()));
  if (!P.allFinite()) throw std::invalid_argument("planar_fill: the component points are not all finite");
  if (C.rows() != 0 && C.rows() != P.rows())
    throw std::invalid_argument("planar_fill: " + std::to_string(C.rows()) + " colours for " + std::to_string(P.rows()) + " points");
  if (o.face < -1 || o.face > 5) throw std::invalid_argument("planar_fill: face must be -1 (auto) or 0..5, got " + std::to_string(o.face));
  if (!S.allFinite()) throw std::invalid_argument("planar_fill: the station positions are not all finite");
  if (!(o.max_hiding_fraction >= 0 && o.max_hiding_fraction <= 1))
    throw std::invalid_argument("planar_fill: max_hiding_fraction must be in [0, 1], got " + std::to_string(o.max_hiding_fraction));
  if (!(o.candidate_support >= 0 && o.candidate_support <= 1))
    throw std::invalid_argument("planar_fill: candidate_support must be in [0, 1], got " + std::to_string(o.candidate_support));
  if (o.hiding_dilation < 0)
    throw std::invalid_argument("planar_fill: hiding_dilation must be >= 0 cells, got " + std::to_string(o.hiding_dilation));
  for (Eigen::Index f = 0; f < MF.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (MF(f, k) < 0 || MF(f, k) >= MV.rows())
        throw std::invalid_argument("planar_fill: mesh face " + std::to_string(f) + " has an index out of range");
  const bool has_mesh = MV.rows() > 0 && MF.rows() > 0;
  if (o.mode == PlanarFillMode::holes && !has_mesh)
    throw std::invalid_argument("planar_fill: holes mode needs the component's mesh (got an empty mesh); use hull mode");

  PlanarFillResult res;
  const double spacing = o.spacing > 0 ? o.spacing : double(mean_spacing(P));
  if (!(spacing > 0)) throw std::invalid_argument("planar_fill: the point spacing is zero (coincident points?)");
  const OrientedBox box = oriented_bounding_box(P, o.box_trim);
  const double diagonal = 2 * box.half_extents.norm();
  const double near = o.near_distance > 0 ? o.near_distance : 0.02 * diagonal;
  const double project = o.project_distance > 0 ? o.project_distance : 3 * spacing;
  const double coverage = o.coverage_tolerance > 0 ? o.coverage_tolerance : 2 * spacing;
  const double colour_radius = o.colour_radius > 0 ? o.colour_radius : 2 * spacing;
  const double tolerance = o.visibility_tolerance > 0 ? o.visibility_tolerance : project;
  report_progress(progress, 0.05f);

  // Points near each face: the support of each face.
  for (int f = 0; f < 6; ++f) {
    BoxFace bf = box_face(box, f);
    int n = 0;
    for (Eigen::Index i = 0; i < P.rows(); ++i)
      if (std::abs((row3(P, i) - bf.centre).dot(bf.normal)) <= near) ++n;
    res.face_counts[f] = n;
  }
  std::unique_ptr<MeshIndex> mesh;
  if (has_mesh) mesh = std::make_unique<MeshIndex>(MV, MF);
  const bool visibility = o.visibility && has_mesh && S.rows() > 0;
  res.stations = visibility ? int(S.rows()) : 0;
  res.face_open_cells.fill(-1);
  res.face_hiding_cells.fill(-1);

  // The faces to build: the one asked for; in auto mode with stations every face with enough
  // support (most support first), else the face with most points near (the support alone).
  std::vector<int> order;
  if (o.face >= 0) {
    order.push_back(o.face);
  } else {
    std::vector<int> all = {0, 1, 2, 3, 4, 5};
    std::stable_sort(all.begin(), all.end(), [&](int a, int b) { return res.face_counts[a] > res.face_counts[b]; });
    const int best = res.face_counts[all[0]];
    for (int f : all) {
      if (!visibility && !order.empty()) {
        res.face_verdicts[f] = "not tested: no stations, the face with most points near is taken";
        continue;
      }
      if (visibility && (res.face_counts[f] < 3 || res.face_counts[f] < o.candidate_support * best)) {
        res.face_verdicts[f] = "skipped: " + std::to_string(res.face_counts[f]) + " points near, under " +
                               percent(o.candidate_support) + " of the best face's " + std::to_string(best);
        continue;
      }
      order.push_back(f);
    }
  }
  // Built in that order; in auto mode the first (best-supported) face whose insert would not hide
  // scanned surface (at most max_hiding_fraction of its cells seen through) is taken.
  std::unique_ptr<Candidate> chosen;
  for (size_t k = 0; k < order.size(); ++k) {
    const float p0 = 0.05f + 0.45f * float(k) / float(order.size()), p1 = 0.05f + 0.45f * float(k + 1) / float(order.size());
    const int f = order[k];
    if (chosen) {
      res.face_verdicts[f] = "not tested: a better-supported face was taken";
      continue;
    }
    std::unique_ptr<Candidate> c;
    try {
      c = std::make_unique<Candidate>(build_candidate(P, box, f, o, spacing, near, project, coverage, mesh.get(), MV, MF));
    } catch (const std::invalid_argument& e) {
      if (order.size() == 1) throw;
      res.face_verdicts[f] = std::string("failed: ") + e.what();
      continue;
    }
    report_progress(progress, p0 + 0.5f * (p1 - p0));
    res.face_open_cells[f] = c->open_cells;
    if (visibility) {
      test_visibility(*c, *mesh, S, tolerance, progress, p0 + 0.5f * (p1 - p0), p1);
      res.face_hiding_cells[f] = c->hiding_cells;
    }
    const double frac = c->open_cells > 0 ? double(c->hiding_cells) / c->open_cells : 0.0;
    std::string what = std::to_string(c->near_points) + " points near; " + std::to_string(c->open_cells) + " cells to fill";
    if (visibility)
      what += ", " + std::to_string(c->hiding_cells) + " (" + percent(frac) + ") seen through from the " +
              std::to_string(c->stations_in_front) + " stations in front of it";
    if (o.face >= 0) {
      res.face_verdicts[f] = "chosen (asked for): " + what;
    } else if (visibility && frac > o.max_hiding_fraction) {
      res.face_verdicts[f] = "rejected, would hide scanned surface: " + what + " (more than " +
                             percent(o.max_hiding_fraction) + ")";
      continue;
    } else {
      res.face_verdicts[f] = std::string(visibility ? "chosen: the best-supported face that hides no scanned surface: "
                                                    : "chosen: most points near (no stations: visibility not tested): ") + what;
    }
    chosen = std::move(c);
  }
  if (!chosen) {
    // Every face would hide what the scanners saw: no insert (the reason says why).
    res.face = -1;
    res.reason = "no insert: every box face with support would hide scanned surface (see face_verdicts)";
    res.vertices.resize(0, 3);
    res.faces.resize(0, 3);
    res.colors.resize(0, 3);
    report_progress(progress, 1.f);
    return res;
  }
  Candidate& cand = *chosen;
  res.face = cand.face;
  res.near_points = cand.near_points;
  res.icp_transform = cand.inv;
  res.icp_rmse = cand.rmse;
  res.plane_point = cand.origin;
  res.plane_normal = cand.n;
  res.projected_points = int(cand.proj_idx.size());
  res.hull_vertices = cand.hull_vertices;
  res.hull_margin = cand.margin;
  res.hiding_cells = cand.hiding_cells;
  const BoxFace bf = cand.bf;
  const Eigen::Vector3d origin = cand.origin, n = cand.n, u = cand.u, v = cand.v;
  std::vector<int> proj_idx = cand.proj_idx;
  const std::vector<Eigen::Vector2d>& poly = cand.poly;
  const Eigen::Vector2d lo = cand.lo;
  const double cs = cand.cs;
  const int cu = cand.cu, cv = cand.cv;
  std::vector<uint8_t>& keep = cand.keep;
  auto clamp = [&](const Eigen::Vector2d& q) { return clamp_to_polygon(poly, q); };
  auto to3 = [&](double x, double y) { return Eigen::Vector3d(origin + u * x + v * y); };
  // Trim: the cells seen through, grown by hiding_dilation cells, are not filled.
  std::vector<uint8_t> open = cand.open;
  if (cand.hiding_cells > 0) {
    const int g = o.hiding_dilation;
    for (int j = 0; j < cv; ++j)
      for (int i = 0; i < cu; ++i) {
        const size_t k = size_t(j) * cu + i;
        if (!open[k]) continue;
        bool near_hiding = false;
        for (int dj = -g; dj <= g && !near_hiding; ++dj)
          for (int di = -g; di <= g && !near_hiding; ++di) {
            const int a = i + di, b = j + dj;
            near_hiding = a >= 0 && b >= 0 && a < cu && b < cv && cand.hiding[size_t(b) * cu + a];
          }
        if (near_hiding) {
          open[k] = 0;
          ++res.trimmed_cells;
        }
      }
    res.trimmed_area = res.trimmed_cells * cs * cs;
  }
  if (o.mode == PlanarFillMode::holes) {
    // One cell of overlap with the existing surface: the insert's rim lies on the mesh, where
    // CSRBF can pull it tight.
    for (int j = 0; j < cv; ++j)
      for (int i = 0; i < cu; ++i) {
        bool any = false;
        for (int dj = -1; dj <= 1 && !any; ++dj)
          for (int di = -1; di <= 1 && !any; ++di) {
            int a = i + di, b = j + dj;
            any = a >= 0 && b >= 0 && a < cu && b < cv && open[size_t(b) * cu + a];
          }
        keep[size_t(j) * cu + i] = keep[size_t(j) * cu + i] && any;
      }
  } else {
    keep = open;
  }
  if (res.trimmed_cells > 0)
    res.reason = "trimmed " + std::to_string(res.trimmed_cells) + " cells (" + std::to_string(res.trimmed_area) +
                 " m^2) the stations saw scanned surface through";
  report_progress(progress, 0.5f);
  std::vector<int> vid(size_t(cu + 1) * (cv + 1), -1);
  std::vector<Eigen::Vector3d> verts;
  std::vector<Eigen::Vector2d> vuv;
  std::vector<std::array<int, 3>> tris;
  auto vertex = [&](int i, int j) {
    int& id = vid[size_t(j) * (cu + 1) + i];
    if (id < 0) {
      id = int(verts.size());
      const Eigen::Vector2d q = clamp(Eigen::Vector2d(lo.x() + i * cs, lo.y() + j * cs));
      verts.push_back(to3(q.x(), q.y()));
      vuv.push_back(q);
    }
    return id;
  };
  // Triangles squashed onto the outline by the clamping are dropped (counter-clockwise in uv).
  auto add = [&](int a, int b, int c) {
    const Eigen::Vector2d e1 = vuv[b] - vuv[a], e2 = vuv[c] - vuv[a];
    if (e1.x() * e2.y() - e1.y() * e2.x() > 1e-6 * cs * cs) tris.push_back({a, b, c});
  };
  for (int j = 0; j < cv; ++j)
    for (int i = 0; i < cu; ++i)
      if (keep[size_t(j) * cu + i]) {
        int a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
        add(a, b, c);
        add(a, c, d);
      }
  {  // drop the vertices only squashed triangles used
    std::vector<int> remap(verts.size(), -1);
    std::vector<Eigen::Vector3d> used;
    for (auto& t : tris)
      for (int& k : t) {
        if (remap[k] < 0) { remap[k] = int(used.size()); used.push_back(verts[k]); }
        k = remap[k];
      }
    verts.swap(used);
  }
  if (tris.empty()) {
    res.vertices.resize(0, 3);
    res.faces.resize(0, 3);
    res.colors.resize(0, 3);
    report_progress(progress, 1.f);
    return res;  // nothing missing
  }
  // (u, v, n) is right-handed, so (a, b, c) faces +n; face the insert like the mesh near it
  // (else towards the box inside, where the scanners stood; the mesh's side from build_candidate).
  double facing = -bf.normal.dot(n) >= 0 ? 1 : -1;
  if (cand.facing != 0) facing = cand.facing;
  res.vertices.resize(Eigen::Index(verts.size()), 3);
  for (size_t k = 0; k < verts.size(); ++k) res.vertices.row(Eigen::Index(k)) = verts[k].cast<float>().transpose();
  res.faces.resize(Eigen::Index(tris.size()), 3);
  for (size_t k = 0; k < tris.size(); ++k) {
    if (facing > 0) res.faces.row(Eigen::Index(k)) << tris[k][0], tris[k][1], tris[k][2];
    else res.faces.row(Eigen::Index(k)) << tris[k][0], tris[k][2], tris[k][1];
  }
  report_progress(progress, 0.6f);

  // Colour: inverse-distance mean of the projected points within colour_radius (the paper);
  // the rest by diffusion over the insert from the coloured vertices (Dirichlet constraints).
  if (C.rows() == P.rows()) {
    // Colour sources: points on the plane (a tighter band than the projection's, so objects
    // standing against the wall do not tint it).
    std::vector<int> col_idx;
    const double band = o.colour_band > 0 ? o.colour_band : 1.5 * spacing;
    for (int i : proj_idx)
      if (std::abs((row3(P, i) - origin).dot(n)) <= band) col_idx.push_back(i);
    // With a mesh, only points on surface along the plane: the ends of shelf boards and the
    // crania touching the wall lie in the band too.
    if (has_mesh && !col_idx.empty()) {
      RowMatX3f Q(col_idx.size(), 3);
      for (size_t k = 0; k < col_idx.size(); ++k) Q.row(k) = P.row(col_idx[k]);
      ClosestPointOptions co;
      co.max_distance = float(spacing);
      ClosestPoints cq = mesh->closest_points(Q, co);
      const double cos_max = std::cos(30.0 * M_PI / 180.0);
      std::vector<int> flat;
      for (size_t k = 0; k < col_idx.size(); ++k) {
        const int t = cq.triangles(Eigen::Index(k));
        if (t < 0) continue;
        Eigen::Vector3d a = row3(MV, MF(t, 0)), b = row3(MV, MF(t, 1)), cc = row3(MV, MF(t, 2));
        Eigen::Vector3d m = (b - a).cross(cc - a);
        if (m.norm() > 0 && std::abs(m.normalized().dot(n)) >= cos_max) flat.push_back(col_idx[k]);
      }
      if (!flat.empty()) col_idx.swap(flat);
    }
    if (col_idx.size() < 1) col_idx = proj_idx;
    proj_idx.swap(col_idx);
    RowMatX3f PP(proj_idx.size(), 3);
    for (size_t k = 0; k < proj_idx.size(); ++k) PP.row(k) = P.row(proj_idx[k]);
    PointIndex index(PP);
    const Eigen::Index nvtx = res.vertices.rows();
    Eigen::MatrixXd col(nvtx, 3);
    std::vector<uint8_t> known(nvtx, 0);
    const int k = std::min<int>(8, int(PP.rows()));
    std::vector<int32_t> ids(k);
    std::vector<float> ds(k);
    for (Eigen::Index i = 0; i < nvtx; ++i) {
      int got = index.knn(res.vertices.row(i).transpose(), k, ids.data(), ds.data());
      Eigen::Vector3d acc = Eigen::Vector3d::Zero();
      double wsum = 0;
      for (int q = 0; q < got; ++q) {
        if (ds[q] > colour_radius) break;
        double w = 1.0 / (ds[q] + 0.1 * spacing);
        acc += w * C.row(proj_idx[ids[q]]).transpose().cast<double>();
        wsum += w;
      }
      if (wsum > 0) { col.row(i) = (acc / wsum).transpose(); known[i] = 1; }
    }
    int n_known = int(std::count(known.begin(), known.end(), 1));
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < nvtx; ++i) if (known[i]) mean += col.row(i).transpose();
    if (n_known > 0) mean /= n_known;
    else for (size_t q = 0; q < proj_idx.size(); ++q) mean += C.row(proj_idx[q]).transpose().cast<double>() / double(proj_idx.size());
    const int n_unknown = int(nvtx) - n_known;
    if (n_unknown > 0 && o.diffuse_colour && n_known > 0) {
      std::vector<int> slot(nvtx, -1);
      int s = 0;
      for (Eigen::Index i = 0; i < nvtx; ++i) if (!known[i]) slot[i] = s++;
      std::vector<std::vector<int>> nb(nvtx);
      for (Eigen::Index f = 0; f < res.faces.rows(); ++f)
        for (int e = 0; e < 3; ++e) {
          int a = res.faces(f, e), b = res.faces(f, (e + 1) % 3);
          nb[a].push_back(b);
          nb[b].push_back(a);
        }
      // Graph Laplacian (unit weights, each undirected edge listed by its triangles) + a tiny
      // pull to the mean, so an unknown island with no coloured vertex is still defined.
      const double eps = 1e-6;
      std::vector<Eigen::Triplet<double>> trip;
      Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n_unknown, 3);
      for (Eigen::Index i = 0; i < nvtx; ++i) {
        if (known[i]) continue;
        std::sort(nb[i].begin(), nb[i].end());
        nb[i].erase(std::unique(nb[i].begin(), nb[i].end()), nb[i].end());
        double diag = eps;
        for (int j : nb[i]) {
          diag += 1;
          if (known[j]) rhs.row(slot[i]) += col.row(j);
          else if (slot[j] < slot[i]) trip.emplace_back(slot[i], slot[j], -1.0);
        }
        trip.emplace_back(slot[i], slot[i], diag);
        rhs.row(slot[i]) += eps * mean.transpose();
      }
      Eigen::SparseMatrix<double> A(n_unknown, n_unknown);
      A.setFromTriplets(trip.begin(), trip.end());
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt(A);
      Eigen::MatrixXd x = ldlt.info() == Eigen::Success ? Eigen::MatrixXd(ldlt.solve(rhs)) : Eigen::MatrixXd();
      for (Eigen::Index i = 0; i < nvtx; ++i)
        if (!known[i]) col.row(i) = (x.size() && x.allFinite()) ? Eigen::RowVector3d(x.row(slot[i])) : mean.transpose();
      res.diffused_vertices = n_unknown;
    } else {
      for (Eigen::Index i = 0; i < nvtx; ++i) if (!known[i]) col.row(i) = mean.transpose();
    }
    res.colors.resize(nvtx, 3);
    for (Eigen::Index i = 0; i < nvtx; ++i)
      for (int c = 0; c < 3; ++c) res.colors(i, c) = uint8_t(std::clamp(std::lround(col(i, c)), 0L, 255L));
  }
  report_progress(progress, 0.8f);

  if (o.csrbf && has_mesh) {
    CsrbfDeformOptions d;
    d.support = o.csrbf_support > 0 ? o.csrbf_support : (o.csrbf_rim_only ? 3 : 6) * spacing;
    d.max_distance = o.csrbf_max_distance > 0 ? o.csrbf_max_distance : 2 * spacing;
    d.boundary_only = o.csrbf_rim_only;
    // The insert's rim lies over covered cells (one cell of overlap): its closest points are on
    // the mesh, at most across the mesh's own small holes, so none is rejected for ending on a rim.
    d.reject_boundary = false;
    try {
      CsrbfDeformResult dr = csrbf_deform(res.vertices, res.faces, MV, MF, d);
      res.vertices = dr.vertices;
      res.csrbf_constraints = dr.constraints;
    } catch (const std::invalid_argument&) {
      res.csrbf_constraints = 0;  // no vertex near the mesh (hull mode far from it): nothing to close
    }
  }
  report_progress(progress, 1.f);
  return res;
}

}  // namespace rq
