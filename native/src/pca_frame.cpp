#include "reliquary/pca_frame.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rq {

namespace {

constexpr Eigen::Index kBlock = Eigen::Index(1) << 22;  // points between progress reports

struct Sums {
  Eigen::Matrix<double, 9, 1> s = Eigen::Matrix<double, 9, 1>::Zero();  // x y z xx xy xz yy yz zz
  Eigen::Index bad = -1;
};

Sums join(Sums a, const Sums& b) {
  a.s += b.s;
  if (b.bad >= 0 && (a.bad < 0 || b.bad < a.bad)) a.bad = b.bad;
  return a;
}

// Sums of (p - c) and of its products over [begin, end), in parallel.
Sums sums(const Eigen::Ref<const RowMatX3f>& P, Eigen::Index begin, Eigen::Index end,
          const Eigen::Vector3d& c, bool second) {
  return tbb::parallel_reduce(
      tbb::blocked_range<Eigen::Index>(begin, end, 1 << 14), Sums(),
      [&](const tbb::blocked_range<Eigen::Index>& r, Sums acc) {
        // Local double accumulators per range, added once (keeps the hot loop in registers).
        double x = 0, y = 0, z = 0, xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
        for (Eigen::Index i = r.begin(); i != r.end(); ++i) {
          const double px = double(P(i, 0)) - c[0], py = double(P(i, 1)) - c[1],
                       pz = double(P(i, 2)) - c[2];
          if (!std::isfinite(px + py + pz)) {
            if (acc.bad < 0) acc.bad = i;
            continue;
          }
          x += px; y += py; z += pz;
          if (second) {
            xx += px * px; xy += px * py; xz += px * pz;
            yy += py * py; yz += py * pz; zz += pz * pz;
          }
        }
        acc.s += (Eigen::Matrix<double, 9, 1>() << x, y, z, xx, xy, xz, yy, yz, zz).finished();
        return acc;
      },
      join);
}

// Largest-magnitude component positive (first index on an exact tie).
Eigen::Vector3d canonical_sign(const Eigen::Vector3d& v) {
  int k = 0;
  for (int a = 1; a < 3; ++a)
    if (std::fabs(v[a]) > std::fabs(v[k])) k = a;
  return v[k] < 0 ? Eigen::Vector3d(-v) : v;
}

}  // namespace

PcaFrame pca_frame(const Eigen::Ref<const RowMatX3f>& P, const PcaFrameOptions& options,
    const ProgressCallback& progress) {
  const Eigen::Index n = P.rows();
  if (n == 0) throw std::invalid_argument("pca_frame: expected at least 1 point, got an empty cloud");
  const Eigen::Index blocks = (n + kBlock - 1) / kBlock;
  const auto run = [&](const Eigen::Vector3d& c, bool second, int pass) {
    Sums total;
    for (Eigen::Index b = 0; b < blocks; ++b) {
      total = join(total, sums(P, b * kBlock, std::min(n, (b + 1) * kBlock), c, second));
      report_progress(progress, float(pass * blocks + b + 1) / float(2 * blocks));
    }
    if (total.bad >= 0)
      throw std::invalid_argument("pca_frame: positions: point " + std::to_string(total.bad) +
                                  " is not finite");
    return total.s;
  };
  report_progress(progress, 0.f);
  const Eigen::Vector3d mean = run(Eigen::Vector3d::Zero(), false, 0).head<3>() / double(n);
  // Second pass about the mean: no cancellation from large coordinates.
  const Eigen::Matrix<double, 9, 1> s = run(mean, true, 1);
  const Eigen::Vector3d d = s.head<3>() / double(n);  // ~0, corrects the mean's rounding
  Eigen::Matrix3d cov;
  cov << s[3], s[4], s[5], s[4], s[6], s[7], s[5], s[7], s[8];
  cov = cov / double(n) - d * d.transpose();

  PcaFrame f;
  f.center = mean + d;
  Eigen::Vector3d x, y, z;
  if (!options.upright) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);  // ascending eigenvalues
    x = canonical_sign(es.eigenvectors().col(2));
    y = canonical_sign(es.eigenvectors().col(1));
    z = x.cross(y).normalized();
    y = z.cross(x).normalized();  // exact orthogonality after the sign flips
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov.topLeftCorner<2, 2>());
    x = canonical_sign(Eigen::Vector3d(es.eigenvectors()(0, 1), es.eigenvectors()(1, 1), 0).normalized());
    z = Eigen::Vector3d::UnitZ();
    y = z.cross(x);
  }
  f.rotation.row(0) = x.transpose();
  f.rotation.row(1) = y.transpose();
  f.rotation.row(2) = z.transpose();
  for (int a = 0; a < 3; ++a) f.eigenvalues[a] = f.rotation.row(a) * cov * f.rotation.row(a).transpose();
  f.matrix.setIdentity();
  f.matrix.topLeftCorner<3, 3>() = f.rotation;
  f.matrix.topRightCorner<3, 1>() = -f.rotation * f.center;
  return f;
}

}  // namespace rq
