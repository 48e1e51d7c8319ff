#include "reliquary/plane_projection.h"

#include <Eigen/Eigenvalues>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "reliquary/point_index.h"

namespace rq {

PlaneProjectionResult project_to_local_planes(const Eigen::Ref<const RowMatX3f>& P,
                                              const Eigen::Ref<const RowMatX3f>& Q,
                                              const PlaneProjectionOptions& o,
                                              const ProgressCallback& progress) {
  if (P.rows() < 3)
    throw std::invalid_argument("project_to_local_planes: expected at least 3 reference points, got " +
                                std::to_string(P.rows()));
  if (o.k < 3) throw std::invalid_argument("project_to_local_planes: k must be at least 3, got " + std::to_string(o.k));
  if (!(o.max_planarity >= 0) || !std::isfinite(o.max_planarity))
    throw std::invalid_argument("project_to_local_planes: max_planarity must be a finite number >= 0");
  if (!(o.max_shift >= 0) || !std::isfinite(o.max_shift))
    throw std::invalid_argument("project_to_local_planes: max_shift must be a finite number >= 0");
  if (!Q.allFinite()) throw std::invalid_argument("project_to_local_planes: the points to move contain NaN or inf");
  const PointIndex index(P);  // names a non-finite reference row
  const int k = static_cast<int>(std::min<Eigen::Index>(o.k, P.rows()));

  PlaneProjectionResult r;
  r.positions = Q;
  std::atomic<int64_t> moved{0};
  std::vector<double> shift(Q.rows(), 0.0);
  const Eigen::Index batch = 1 << 15;
  for (Eigen::Index start = 0; start < Q.rows(); start += batch) {
    const Eigen::Index end = std::min(Q.rows(), start + batch);
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(start, end, 512), [&](const auto& range) {
      std::vector<int32_t> idx(k);
      std::vector<float> dist(k);
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
      int64_t local = 0;
      for (Eigen::Index i = range.begin(); i != range.end(); ++i) {
        const Eigen::Vector3f q = Q.row(i).transpose();
        const int got = index.knn(q, k, idx.data(), dist.data());
        if (got < 3) continue;
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (int j = 0; j < got; ++j) mean += P.row(idx[j]).transpose().cast<double>();
        mean /= got;
        Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
        for (int j = 0; j < got; ++j) {
          const Eigen::Vector3d d = P.row(idx[j]).transpose().cast<double>() - mean;
          c.noalias() += d * d.transpose();
        }
        c /= got;
        es.computeDirect(c);
        const Eigen::Vector3d lambda = es.eigenvalues();  // ascending
        if (!(lambda(1) > 0) || lambda(0) > o.max_planarity * lambda(1)) continue;  // not flat
        const Eigen::Vector3d n = es.eigenvectors().col(0).normalized();
        const double s = (q.cast<double>() - mean).dot(n);
        const double cap = o.max_shift > 0 ? o.max_shift : 3.0 * std::sqrt(std::max(lambda(0), 0.0));
        if (std::abs(s) > cap || s == 0) continue;  // an outlier, or already on the plane
        r.positions.row(i) = (q.cast<double>() - s * n).cast<float>().transpose();
        shift[i] = std::abs(s);
        ++local;
      }
      moved += local;
    });
    report_progress(progress, static_cast<float>(end) / static_cast<float>(std::max<Eigen::Index>(Q.rows(), 1)));
  }
  r.moved = moved;
  double total = 0;
  for (double s : shift) total += s;
  r.mean_shift = r.moved ? total / static_cast<double>(r.moved) : 0.0;
  return r;
}

}  // namespace rq
