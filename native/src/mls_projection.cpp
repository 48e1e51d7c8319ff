#include "reliquary/mls_projection.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "reliquary/point_index.h"

namespace rq {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

// The monomials of the height field at (u, v): 1, u, v (plane) then u^2, uv, v^2 (quadric).
Vec6 monomials(double u, double v) {
  Vec6 a;
  a << 1.0, u, v, u * u, u * v, v * v;
  return a;
}

// Weighted least-squares height field over the frame; false when the system is singular.
bool fit_height(const std::vector<Eigen::Vector3d>& uvz, const std::vector<double>& w, int terms, Vec6& c) {
  Eigen::Matrix<double, 6, 6> AtA = Eigen::Matrix<double, 6, 6>::Zero();
  Vec6 Atz = Vec6::Zero();
  for (size_t j = 0; j < uvz.size(); ++j) {
    if (w[j] <= 0) continue;
    const Vec6 a = monomials(uvz[j](0), uvz[j](1));
    AtA.noalias() += w[j] * a * a.transpose();
    Atz.noalias() += w[j] * uvz[j](2) * a;
  }
  const Eigen::MatrixXd M = AtA.topLeftCorner(terms, terms);
  Eigen::LDLT<Eigen::MatrixXd> ldlt(M);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || !(ldlt.rcond() > 1e-10)) return false;
  c.setZero();
  c.head(terms) = ldlt.solve(Atz.head(terms));
  return c.allFinite();
}

struct Scratch {
  std::vector<int32_t> idx;
  std::vector<float> dist;
  std::vector<Eigen::Vector3d> X, uvz;
  std::vector<double> w0, w, r, sorted;
};

// Projects q; returns false to leave it where it is. `plane` is set when degree 2 fell back.
bool project_one(const PointIndex& index, const Eigen::Ref<const RowMatX3f>& P, const Eigen::Vector3f& q,
                 const MlsProjectionOptions& o, int k, Scratch& s, Eigen::Vector3d& out, bool& plane) {
  int got = index.knn(q, k, s.idx.data(), s.dist.data());
  if (o.max_radius > 0)
    while (got > 0 && s.dist[got - 1] > o.max_radius) --got;
  if (got < std::max(3, o.min_neighbours)) return false;
  const double dk = s.dist[got - 1];
  if (!(dk > 0)) return false;  // all neighbours coincide with q
  const double h = o.kernel_scale * dk;
  const Eigen::Vector3d qd = q.cast<double>();
  s.X.resize(got), s.uvz.resize(got), s.w0.resize(got), s.w.resize(got), s.r.resize(got);
  for (int j = 0; j < got; ++j) {
    s.X[j] = P.row(s.idx[j]).transpose().cast<double>() - qd;  // relative to q: no cancellation
    s.w0[j] = s.w[j] = std::exp(-(s.dist[j] / h) * (s.dist[j] / h));
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  Eigen::Vector3d m, n, t1, t2;
  Vec6 c;
  double cutoff = 0;
  plane = false;
  for (int it = 0;; ++it) {
    double sw = 0;
    m.setZero();
    for (int j = 0; j < got; ++j) sw += s.w[j], m += s.w[j] * s.X[j];
    if (!(sw > 0)) return false;
    m /= sw;
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (int j = 0; j < got; ++j) {
      const Eigen::Vector3d d = s.X[j] - m;
      C.noalias() += s.w[j] * d * d.transpose();
    }
    es.computeDirect(C / sw);
    n = es.eigenvectors().col(0).normalized();
    t1 = es.eigenvectors().col(2).normalized();
    t2 = n.cross(t1);
    for (int j = 0; j < got; ++j) {  // (u, v) in units of h keep the normal equations conditioned
      const Eigen::Vector3d d = s.X[j] - m;
      s.uvz[j] << d.dot(t1) / h, d.dot(t2) / h, d.dot(n);
    }
    bool ok = o.degree == 2 && fit_height(s.uvz, s.w, 6, c);
    plane = o.degree == 2 && !ok;
    if (!ok && !fit_height(s.uvz, s.w, 3, c)) return false;
    // Tukey's biweight cut-off: 4.685 robust sigmas (median absolute residual, all neighbours)
    for (int j = 0; j < got; ++j) s.r[j] = std::abs(s.uvz[j](2) - monomials(s.uvz[j](0), s.uvz[j](1)).dot(c));
    s.sorted = s.r;
    std::nth_element(s.sorted.begin(), s.sorted.begin() + got / 2, s.sorted.end());
    cutoff = 4.685 * (1.4826 * s.sorted[got / 2] + 1e-6 * h);
    if (it == o.robust_iterations) break;
    const double scale = cutoff;
    for (int j = 0; j < got; ++j) {
      const double t = s.r[j] / scale;
      s.w[j] = t < 1 ? s.w0[j] * (1 - t * t) * (1 - t * t) : 0.0;
    }
  }
  const double u = -m.dot(t1), v = -m.dot(t2);  // q itself sits at the origin of X
  const double z = monomials(u / h, v / h).dot(c);
  const Eigen::Vector3d shift = m + u * t1 + v * t2 + z * n;
  // q is judged like its neighbours: beyond the biweight cut-off it is not on this surface
  const double cap = o.max_shift > 0 ? o.max_shift : cutoff;
  if (!shift.allFinite() || shift.norm() > cap || shift.squaredNorm() == 0) return false;
  out = qd + shift;
  return true;
}

}  // namespace

MlsProjectionResult mls_project(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const RowMatX3f>& Q,
                                const MlsProjectionOptions& o, const ProgressCallback& progress) {
  const std::string name = "mls_project: ";
  if (P.rows() < 3)
    throw std::invalid_argument(name + "expected at least 3 reference points, got " + std::to_string(P.rows()));
  if (o.k < 3) throw std::invalid_argument(name + "k must be at least 3, got " + std::to_string(o.k));
  if (o.degree != 1 && o.degree != 2)
    throw std::invalid_argument(name + "degree must be 1 (plane) or 2 (quadric), got " + std::to_string(o.degree));
  if (o.robust_iterations < 0 || o.robust_iterations > 20)
    throw std::invalid_argument(name + "robust_iterations must be in 0..20, got " +
                                std::to_string(o.robust_iterations));
  if (!(o.kernel_scale > 0) || !std::isfinite(o.kernel_scale))
    throw std::invalid_argument(name + "kernel_scale must be a finite number > 0");
  if (o.min_neighbours < 3)
    throw std::invalid_argument(name + "min_neighbours must be at least 3, got " + std::to_string(o.min_neighbours));
  if (!(o.max_radius >= 0) || !std::isfinite(o.max_radius))
    throw std::invalid_argument(name + "max_radius must be a finite number >= 0");
  if (!(o.max_shift >= 0) || !std::isfinite(o.max_shift))
    throw std::invalid_argument(name + "max_shift must be a finite number >= 0");
  if (!Q.allFinite()) throw std::invalid_argument(name + "the points to move contain NaN or inf");
  const PointIndex index(P);  // names a non-finite reference row
  const int k = static_cast<int>(std::min<Eigen::Index>(o.k, P.rows()));

  MlsProjectionResult r;
  r.positions = Q;
  std::atomic<int64_t> moved{0}, fallbacks{0};
  std::vector<double> shift(Q.rows(), 0.0);
  const Eigen::Index batch = 1 << 15;
  for (Eigen::Index start = 0; start < Q.rows(); start += batch) {
    const Eigen::Index end = std::min(Q.rows(), start + batch);
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(start, end, 256), [&](const auto& range) {
      Scratch s;
      s.idx.resize(k), s.dist.resize(k);
      int64_t local = 0, local_fallbacks = 0;
      for (Eigen::Index i = range.begin(); i != range.end(); ++i) {
        const Eigen::Vector3f q = Q.row(i).transpose();
        Eigen::Vector3d p;
        bool plane = false;
        if (!project_one(index, P, q, o, k, s, p, plane)) continue;
        r.positions.row(i) = p.cast<float>().transpose();
        shift[i] = (p - q.cast<double>()).norm();
        ++local;
        local_fallbacks += plane;
      }
      moved += local;
      fallbacks += local_fallbacks;
    });
    report_progress(progress, static_cast<float>(end) / static_cast<float>(std::max<Eigen::Index>(Q.rows(), 1)));
  }
  r.moved = moved;
  r.plane_fallbacks = fallbacks;
  double total = 0;
  for (double v : shift) total += v;
  r.mean_shift = r.moved ? total / static_cast<double>(r.moved) : 0.0;
  return r;
}

}  // namespace rq
