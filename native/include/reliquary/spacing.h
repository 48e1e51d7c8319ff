// Point spacing statistics: mean nearest-neighbour spacing and statistical outlier removal.
#pragma once
#include <vector>

#include "reliquary/types.h"

namespace rq {

class PointIndex;

struct SpacingOptions {
  int k = 1;  // neighbours (other than the point itself) averaged per point
  // 0: average over all points. Otherwise over at most this many, evenly strided over the rows
  // (deterministic; their neighbours are still searched among all points): a quick estimate
  // for large clouds that builds no search tree (a sparse grid around the queries instead).
  long long max_queries = 0;
  // Points within 1e-9 of the bounding-box diagonal of a query (exact duplicates) are not
  // counted as its neighbours; a point with fewer than k others then is left out of the mean.
  bool ignore_duplicates = false;
};

// Mean spacing r: the mean over all points (or the subsample) of the mean distance to their k
// nearest other points (same length unit as P). The unit of ball-pivoting radii (10r, 25r in
// the paper, 3.3). Robust to far outliers: points whose distance exceeds 10 times the median
// distance are left out of the mean (without outliers it is the plain mean).
//   P  #P by 3 positions, #P > k
// Throws std::invalid_argument on fewer than k + 1 points, non-finite rows, max_queries < 0,
// or (ignore_duplicates) when no point has k distinct others.
float mean_spacing(const Eigen::Ref<const RowMatX3f>& P, const SpacingOptions& options = {},
                   const ProgressCallback& progress = {});
// The same over an existing index of P.
float mean_spacing(const PointIndex& index, const Eigen::Ref<const RowMatX3f>& P,
                   const SpacingOptions& options = {}, const ProgressCallback& progress = {});

struct OutlierOptions {
  int k = 16;             // neighbours (other than the point itself) per point
  float std_ratio = 2.f;  // keep points whose mean neighbour distance <= mean + std_ratio * std
};

// Statistical outlier removal (as PCL's and Open3D's): d_i = mean distance of point i to its k
// nearest other points; mu and sigma (sample standard deviation) of d over all points; point i
// is kept when d_i <= mu + std_ratio * sigma.
//   P     #P by 3 positions, #P > k
//   keep  #P, 1 = keep, 0 = outlier
std::vector<uint8_t> statistical_outlier_mask(const Eigen::Ref<const RowMatX3f>& P,
                                              const OutlierOptions& options = {},
                                              const ProgressCallback& progress = {});

}  // namespace rq
