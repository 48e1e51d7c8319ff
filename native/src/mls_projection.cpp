#include "reliquary/mls_projection.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>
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

// Weighted least-squares height field of `Terms` monomials over the frame. False when the
// normal equations are singular, or when the fit would amplify noise at the query (uq, vq): its
// value there has standard deviation gain * sigma for independent noise sigma on the heights,
// gain^2 = a^T M^-1 (A^T W^2 A) M^-1 a. A quadric over neighbours lined up along scan lines has
// gain > 1 (it extrapolates across the gaps); a plane over the same points does not.
template <int Terms>
bool fit_height(const std::vector<Eigen::Vector3d>& uvz, const std::vector<double>& w, double uq, double vq,
                Vec6& c) {
  using Mat = Eigen::Matrix<double, Terms, Terms>;
  using Vec = Eigen::Matrix<double, Terms, 1>;
  Mat M = Mat::Zero(), B = Mat::Zero();
  Vec Atz = Vec::Zero();
  for (size_t j = 0; j < uvz.size(); ++j) {
    if (w[j] <= 0) continue;
    const Vec a = monomials(uvz[j](0), uvz[j](1)).template head<Terms>();
    M.noalias() += w[j] * a * a.transpose();
    B.noalias() += w[j] * w[j] * a * a.transpose();
    Atz.noalias() += w[j] * uvz[j](2) * a;
  }
  const Eigen::LDLT<Mat> ldlt(M);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return false;
  const auto D = ldlt.vectorD();
  if (!(D.minCoeff() > 1e-10 * D.maxCoeff())) return false;  // rank-deficient (LDLT pivots through)
  const Vec aq = monomials(uq, vq).template head<Terms>();
  const Vec g = ldlt.solve(aq);
  if (!(g.dot(B * g) <= 1.0)) return false;
  c.setZero();
  c.template head<Terms>() = ldlt.solve(Atz);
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
  if (got < o.min_neighbours) return false;
  const double dk = s.dist[got - 1];  // the farthest neighbour kept
  if (!(dk > 0)) return false;        // all neighbours coincide with q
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
  double uq = 0, vq = 0, sigma = 0;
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
    uq = -m.dot(t1) / h, vq = -m.dot(t2) / h;  // q itself sits at the origin of X
    const bool quadric = o.degree == 2 && fit_height<6>(s.uvz, s.w, uq, vq, c);
    plane = o.degree == 2 && !quadric;
    if (!quadric && !fit_height<3>(s.uvz, s.w, uq, vq, c)) return false;
    // robust sigma: 1.4826 x the median absolute residual, at least 1e-3 h (exact or quantised
    // data would otherwise give 0 and weight every neighbour out)
    for (int j = 0; j < got; ++j) s.r[j] = std::abs(s.uvz[j](2) - monomials(s.uvz[j](0), s.uvz[j](1)).dot(c));
    s.sorted = s.r;
    std::nth_element(s.sorted.begin(), s.sorted.begin() + got / 2, s.sorted.end());
    sigma = std::max(1.4826 * s.sorted[got / 2], 1e-3 * h);
    if (it == o.robust_iterations) break;
    for (int j = 0; j < got; ++j) {  // Tukey's biweight at 4.685 sigma
      const double t = s.r[j] / (4.685 * sigma);
      s.w[j] = t < 1 ? s.w0[j] * (1 - t * t) * (1 - t * t) : 0.0;
    }
  }
  const double z = monomials(uq, vq).dot(c);
  const Eigen::Vector3d shift = m + uq * h * t1 + vq * h * t2 + z * n;
  // q is judged like its neighbours: beyond the biweight cut-off it is not on this surface. The
  // cut-off is at least a fifth of the neighbourhood, so a noisy q over a clean reference moves.
  const double cap = o.max_shift > 0 ? o.max_shift : std::max(4.685 * sigma, 0.2 * dk);
  if (!shift.allFinite() || shift.norm() > cap) return false;
  out = qd + shift;
  return true;
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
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
    throw std::invalid_argument(name + "kernel_scale must be a finite number > 0, got " + number(o.kernel_scale));
  if (o.min_neighbours < 3)
    throw std::invalid_argument(name + "min_neighbours must be at least 3, got " + std::to_string(o.min_neighbours));
  if (o.min_neighbours > o.k)
    throw std::invalid_argument(name + "min_neighbours (" + std::to_string(o.min_neighbours) + ") exceeds k (" +
                                std::to_string(o.k) + "): no point could ever move");
  if (!(o.max_radius >= 0) || !std::isfinite(o.max_radius))
    throw std::invalid_argument(name + "max_radius must be a finite number >= 0, got " + number(o.max_radius));
  if (!(o.max_shift >= 0) || !std::isfinite(o.max_shift))
    throw std::invalid_argument(name + "max_shift must be a finite number >= 0, got " + number(o.max_shift));
  for (const auto& [X, what] : {std::pair{&P, "reference"}, std::pair{&Q, "points"}})
    if (!X->allFinite())
      for (Eigen::Index i = 0; i < X->rows(); ++i)
        if (!X->row(i).allFinite())
          throw std::invalid_argument(name + what + ": row " + std::to_string(i) + " is not finite (NaN or inf)");
  const PointIndex index(P);
  const int k = static_cast<int>(std::min<Eigen::Index>(o.k, P.rows()));

  MlsProjectionResult r;
  r.positions = Q;
  int64_t moved = 0, fallbacks = 0;
  double total = 0;
  const Eigen::Index batch = 1 << 15;
  std::vector<double> shift(static_cast<size_t>(std::min<Eigen::Index>(batch, Q.rows())));
  for (Eigen::Index start = 0; start < Q.rows(); start += batch) {
    const Eigen::Index end = std::min(Q.rows(), start + batch);
    std::fill(shift.begin(), shift.end(), 0.0);
    std::atomic<int64_t> batch_moved{0}, batch_fallbacks{0};
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(start, end, 256), [&](const auto& range) {
      Scratch s;
      s.idx.resize(k), s.dist.resize(k);
      int64_t local = 0, local_fallbacks = 0;
      for (Eigen::Index i = range.begin(); i != range.end(); ++i) {
        const Eigen::Vector3f q = Q.row(i).transpose();
        Eigen::Vector3d p;
        bool plane = false;
        if (!project_one(index, P, q, o, k, s, p, plane)) continue;
        const Eigen::Vector3f pf = p.cast<float>();
        if (pf == q) continue;  // a shift below float32 resolution is no move
        r.positions.row(i) = pf.transpose();
        shift[static_cast<size_t>(i - start)] = (pf - q).cast<double>().norm();
        ++local;
        local_fallbacks += plane;
      }
      batch_moved += local;
      batch_fallbacks += local_fallbacks;
    });
    moved += batch_moved, fallbacks += batch_fallbacks;
    for (Eigen::Index i = start; i < end; ++i) total += shift[static_cast<size_t>(i - start)];  // in order
    report_progress(progress, static_cast<float>(end) / static_cast<float>(std::max<Eigen::Index>(Q.rows(), 1)));
  }
  r.moved = moved;
  r.plane_fallbacks = fallbacks;
  r.mean_shift = r.moved ? total / static_cast<double>(r.moved) : 0.0;
  return r;
}

}  // namespace rq
