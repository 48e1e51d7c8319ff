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

TEST(MeanSpacing, Errors) {
  EXPECT_THROW(rq::mean_spacing(RowMatX3f(1, 3)), std::invalid_argument);
  EXPECT_THROW(rq::mean_spacing(grid(3, 1.f), {0}), std::invalid_argument);
  EXPECT_THROW(rq::mean_spacing(grid(2, 1.f), {4}), std::invalid_argument);  // 4 points, 4 others needed
  RowMatX3f P = grid(5, 1.f);
  P(2, 2) = NAN;
  EXPECT_THROW(rq::mean_spacing(P), std::invalid_argument);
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
