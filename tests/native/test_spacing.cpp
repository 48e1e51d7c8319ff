// Mean spacing and statistical outlier removal on grids with known answers.
#include <gtest/gtest.h>

#include "reliquary/point_index.h"
#include "reliquary/spacing.h"

namespace {

using rq::RowMatX3f;

RowMatX3f grid(int n, float h) {
  RowMatX3f p(n * n, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) p.row(i * n + j) << i * h, j * h, 0.f;
  return p;
}

TEST(MeanSpacing, GridSpacing) {
  const RowMatX3f P = grid(30, 0.25f);
  EXPECT_NEAR(rq::mean_spacing(P), 0.25f, 1e-6f);
  // k = 4: interior points have 4 neighbours at h; border/corner ones farther on average.
  const float r4 = rq::mean_spacing(P, {4});
  EXPECT_GT(r4, 0.25f);
  EXPECT_LT(r4, 0.25f * 1.1f);
  rq::PointIndex index(P);
  EXPECT_FLOAT_EQ(rq::mean_spacing(index, P), rq::mean_spacing(P));
}

TEST(MeanSpacing, SubsampleAndDuplicates) {
  const RowMatX3f P = grid(40, 0.25f);
  const float all = rq::mean_spacing(P);
  rq::SpacingOptions o;
  o.max_queries = 100;  // every 16th point: the same grid spacing (border points too have one at h)
  EXPECT_NEAR(rq::mean_spacing(P, o), 0.25f, 1e-6f);
  o.max_queries = 1 << 20;  // more than the points: all of them, the exact value
  EXPECT_NEAR(rq::mean_spacing(P, o), all, 1e-6f);
  o.k = 4;
  o.max_queries = 0;
  o.ignore_duplicates = true;  // the sparse grid over all points agrees with the k-d tree
  EXPECT_NEAR(rq::mean_spacing(P, o), rq::mean_spacing(P, {4}), 1e-6f);
  rq::PointIndex index(P);
  o.max_queries = 50;
  EXPECT_NEAR(rq::mean_spacing(index, P, o), rq::mean_spacing(P, o), 1e-6f);
  // Exact duplicates of every other row: counted as neighbours at 0 by default, skipped on request.
  RowMatX3f D(P.rows() + P.rows() / 2, 3);
  D.topRows(P.rows()) = P;
  for (Eigen::Index i = 0; i < P.rows() / 2; ++i) D.row(P.rows() + i) = P.row(2 * i);
  EXPECT_LT(rq::mean_spacing(D), 0.2f);
  rq::SpacingOptions d;
  d.ignore_duplicates = true;
  EXPECT_NEAR(rq::mean_spacing(D, d), 0.25f, 1e-6f);
  d.max_queries = 77;
  EXPECT_NEAR(rq::mean_spacing(D, d), 0.25f, 1e-6f);
  rq::SpacingOptions plain;
  plain.max_queries = int(D.rows());  // the sampled path with every row: the same as the tree
  EXPECT_NEAR(rq::mean_spacing(D, plain), rq::mean_spacing(D), 1e-6f);
  // Far apart points: their neighbour lies beyond the 27 cells, found by the index fallback.
  RowMatX3f F(4, 3);
  F << 0, 0, 0, 10, 0, 0, 0, 1, 0, 10, 3, 0;
  rq::SpacingOptions f;
  f.max_queries = 4;
  EXPECT_NEAR(rq::mean_spacing(F, f), 2.f, 1e-6f);
  EXPECT_NEAR(rq::mean_spacing(F), 2.f, 1e-6f);
}

TEST(MeanSpacing, Errors) {
  EXPECT_THROW(rq::mean_spacing(RowMatX3f(1, 3)), std::invalid_argument);
  EXPECT_THROW(rq::mean_spacing(grid(3, 1.f), {0}), std::invalid_argument);
  EXPECT_THROW(rq::mean_spacing(grid(2, 1.f), {4}), std::invalid_argument);  // 4 points, 4 others needed
  rq::SpacingOptions o;
  o.max_queries = -1;
  EXPECT_THROW(rq::mean_spacing(grid(3, 1.f), o), std::invalid_argument);
  o.max_queries = 5;
  EXPECT_EQ(rq::mean_spacing(RowMatX3f::Ones(9, 3), o), 0.f);  // coincident points: spacing 0, as the tree says
  RowMatX3f P = grid(5, 1.f);
  P(2, 2) = NAN;
  EXPECT_THROW(rq::mean_spacing(P), std::invalid_argument);
  EXPECT_THROW(rq::mean_spacing(P, o), std::invalid_argument);
  rq::SpacingOptions d;
  d.ignore_duplicates = true;
  EXPECT_THROW(rq::mean_spacing(RowMatX3f::Ones(9, 3), d), std::invalid_argument);  // all coincide
}

TEST(OutlierMask, FarPointsAreDropped) {
  RowMatX3f P = grid(40, 0.1f);
  const int n = int(P.rows());
  RowMatX3f Q(n + 5, 3);
  Q.topRows(n) = P;
  for (int i = 0; i < 5; ++i) Q.row(n + i) << 2.f + i, -3.f, 1.f + 0.5f * i;
  const std::vector<uint8_t> keep = rq::statistical_outlier_mask(Q, {8, 2.f});
  ASSERT_EQ(int(keep.size()), n + 5);
  for (int i = 0; i < n; ++i) EXPECT_EQ(keep[i], 1) << i;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(keep[n + i], 0) << i;
  // std_ratio large keeps everything.
  const std::vector<uint8_t> all = rq::statistical_outlier_mask(Q, {8, 1000.f});
  EXPECT_EQ(std::count(all.begin(), all.end(), 1), n + 5);
  EXPECT_THROW(rq::statistical_outlier_mask(Q, {8, -1.f}), std::invalid_argument);
}

}  // namespace
