#include "reliquary/spacing.h"

#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <string>

#include "reliquary/point_index.h"

namespace rq {

namespace {

void check_counts(int k, Eigen::Index n) {
  if (k < 1) throw std::invalid_argument("k: expected at least 1, got " + std::to_string(k));
  if (n <= k)
    throw std::invalid_argument("positions: " + std::to_string(k) + " neighbours per point need at least " +
                                std::to_string(k + 1) + " points, got " + std::to_string(n));
}

// Mean distance of each point to its k nearest others (column 0, the point itself, dropped;
// with exact duplicates column 0 is a twin at distance 0 instead: the same distances).
VecXf mean_neighbour_distances(const PointIndex& index, const Eigen::Ref<const RowMatX3f>& P, int k,
                               const ProgressCallback& progress) {
  const Eigen::Index n = P.rows();
  VecXf mean(n);
  const Eigen::Index batch = std::max<Eigen::Index>(1 << 16, n / 32);
  for (Eigen::Index start = 0; start < n; start += batch) {
    const Eigen::Index end = std::min(n, start + batch);
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(start, end, 512), [&](const auto& r) {
      std::vector<int32_t> idx(k + 1);
      std::vector<float> dist(k + 1);
      for (Eigen::Index j = r.begin(); j < r.end(); ++j) {
        // Walk the index's memory order: neighbouring queries touch the same tree nodes.
        const Eigen::Index i = index.order()[j];
        index.knn(P.row(i).transpose(), k + 1, idx.data(), dist.data());
        double s = 0;
        for (int c = 1; c <= k; ++c) s += dist[c];
        mean[i] = float(s / k);
      }
    });
    report_progress(progress, float(end) / float(n));
  }
  return mean;
}

}  // namespace

float mean_spacing(const PointIndex& index, const Eigen::Ref<const RowMatX3f>& P, const SpacingOptions& options,
                   const ProgressCallback& progress) {
  check_counts(options.k, P.rows());
  if (index.size() != P.rows())
    throw std::invalid_argument("mean_spacing: the index holds " + std::to_string(index.size()) +
                                " points but P has " + std::to_string(P.rows()));
  const VecXf d = mean_neighbour_distances(index, P, options.k, progress);
  return float(d.cast<double>().mean());
}

float mean_spacing(const Eigen::Ref<const RowMatX3f>& P, const SpacingOptions& options,
                   const ProgressCallback& progress) {
  check_counts(options.k, P.rows());
  PointIndex index(P);
  return mean_spacing(index, P, options, progress);
}

std::vector<uint8_t> statistical_outlier_mask(const Eigen::Ref<const RowMatX3f>& P, const OutlierOptions& options,
                                              const ProgressCallback& progress) {
  check_counts(options.k, P.rows());
  if (!(options.std_ratio >= 0.f) || !std::isfinite(options.std_ratio))
    throw std::invalid_argument("std_ratio: expected a finite value >= 0, got " + std::to_string(options.std_ratio));
  PointIndex index(P);
  const VecXf d = mean_neighbour_distances(index, P, options.k, progress);
  const Eigen::Index n = P.rows();
  const Eigen::VectorXd dd = d.cast<double>();
  const double mu = dd.mean();
  const double sigma = n > 1 ? std::sqrt((dd.array() - mu).square().sum() / double(n - 1)) : 0.0;
  const double threshold = mu + double(options.std_ratio) * sigma;
  std::vector<uint8_t> keep(n);
  for (Eigen::Index i = 0; i < n; ++i) keep[i] = double(d[i]) <= threshold ? 1 : 0;
  return keep;
}

}  // namespace rq
