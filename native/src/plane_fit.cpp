#include "reliquary/plane_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace rq {

const char* to_string(PlaneFitMethod method) {
  return method == PlaneFitMethod::z ? "z" : "orthogonal";
}

PlaneFitMethod plane_fit_method(const std::string& name) {
  if (name == "orthogonal") return PlaneFitMethod::orthogonal;
  if (name == "z") return PlaneFitMethod::z;
  throw std::invalid_argument("plane fit method: expected 'orthogonal' or 'z', got '" + name + "'");
}

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

// n_z > 0; vertical: n_y > 0; then n_x > 0.
Eigen::Vector3d orient(Eigen::Vector3d n) {
  const double eps = 1e-12;
  const int k = std::fabs(n.z()) > eps ? 2 : (std::fabs(n.y()) > eps ? 1 : 0);
  return n[k] < 0 ? Eigen::Vector3d(-n) : n;
}

}  // namespace

PlaneFit fit_plane(const Eigen::Ref<const RowMatX3d>& Q, const PlaneFitOptions& o) {
  const Eigen::Index m = Q.rows();
  if (m < 3)
    throw std::invalid_argument("fit_plane: expected at least 3 landmarks, got " + std::to_string(m));
  for (Eigen::Index i = 0; i < m; ++i)
    if (!Q.row(i).allFinite())
      throw std::invalid_argument("fit_plane: landmark " + std::to_string(i) + " is not finite (" +
                                  fmt("%g, %g, %g", Q(i, 0), Q(i, 1), Q(i, 2)) + ")");
  if (!(o.collinear_tolerance >= 0) || !(o.coincident_tolerance >= 0))
    throw std::invalid_argument("fit_plane: tolerances must be >= 0");

  const Eigen::RowVector3d centroid = Q.colwise().mean();
  const RowMatX3d C = Q.rowwise() - centroid;
  // Singular values of the centred landmarks (from the 3x3 scatter for large sets).
  Eigen::Vector3d sv;      // descending
  Eigen::Matrix3d axes;    // columns: matching right singular vectors
  if (m <= 4096) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(C, Eigen::ComputeThinV);
    sv = svd.singularValues();
    axes = svd.matrixV();
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C.transpose() * C);
    for (int k = 0; k < 3; ++k) {
      sv[k] = std::sqrt(std::max(0.0, es.eigenvalues()[2 - k]));
      axes.col(k) = es.eigenvectors().col(2 - k);
    }
  }
  const double tol = o.coincident_tolerance + 1e-12 * Q.cwiseAbs().maxCoeff();
  const double spread = sv[0] / std::sqrt(double(m));  // RMS distance from the centroid
  if (spread <= tol)
    throw std::invalid_argument("fit_plane: coincident landmarks: all " + std::to_string(m) +
                                " landmarks are at the same point (" +
                                fmt("%g, %g, %g", centroid[0], centroid[1], centroid[2]) + ")");
  if (sv[1] <= o.collinear_tolerance * sv[0]) {
    // Duplicates leaving fewer than 3 distinct points are the more useful diagnosis.
    if (m <= 2048) {
      std::vector<Eigen::Index> distinct;
      Eigen::Index dup_a = -1, dup_b = -1;
      for (Eigen::Index i = 0; i < m; ++i) {
        bool seen = false;
        for (Eigen::Index j : distinct)
          if ((Q.row(i) - Q.row(j)).norm() <= tol) {
            seen = true;
            if (dup_a < 0) dup_a = j, dup_b = i;
            break;
          }
        if (!seen) distinct.push_back(i);
      }
      if (distinct.size() < 3)
        throw std::invalid_argument(
            "fit_plane: coincident landmarks: only " + std::to_string(distinct.size()) +
            " distinct points among " + std::to_string(m) + " landmarks (landmarks " +
            std::to_string(dup_a) + " and " + std::to_string(dup_b) +
            " coincide); a plane needs 3 that are not on one line");
    }
    throw std::invalid_argument(
        "fit_plane: collinear landmarks: their spread across the best-fit line is " +
        fmt("%.3g of their spread along it (tolerance %.3g), so the plane could turn about that "
            "line; pick a landmark away from the line",
            sv[1] / sv[0], o.collinear_tolerance));
  }

  PlaneFit f;
  f.method = o.method;
  f.point = centroid.transpose();
  Eigen::Vector3d n = orient(axes.col(2).normalized());
  if (o.method == PlaneFitMethod::z) {
    const double tilt = std::acos(std::min(1.0, std::fabs(n.z()))) * 180.0 / M_PI;
    if (tilt > o.max_z_tilt_degrees)
      throw std::invalid_argument(
          "fit_plane: method 'z' (z = a0*x + a1*y + a2) cannot represent this plane: it is " +
          fmt("%.2f degrees from horizontal (the z form is limited to %.1f); use method "
              "'orthogonal', which fits planes of any orientation",
              tilt, o.max_z_tilt_degrees));
    // Ordinary least squares on centred x, y: [sxx sxy; sxy syy] a = [sxz; syz].
    Eigen::Matrix2d A = C.leftCols<2>().transpose() * C.leftCols<2>();
    Eigen::Vector2d b = C.leftCols<2>().transpose() * C.col(2);
    const Eigen::Vector2d a = A.ldlt().solve(b);
    if (!a.allFinite())
      throw std::invalid_argument("fit_plane: method 'z': the landmarks' xy projection is degenerate; use 'orthogonal'");
    f.z_coefficients = Eigen::Vector3d(a[0], a[1], centroid[2] - a[0] * centroid[0] - a[1] * centroid[1]);
    n = Eigen::Vector3d(-a[0], -a[1], 1.0).normalized();
  }
  f.normal = n;
  f.residuals = C * n;
  f.rms = std::sqrt(f.residuals.squaredNorm() / double(m));
  return f;
}

}  // namespace rq
