#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "reliquary/bounds.h"

namespace {

TEST(Bounds, MatchesALoopAndSkipsNonFiniteRows) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-50.f, 80.f);
  rq::RowMatX3f P(300001, 3);
  for (Eigen::Index i = 0; i < P.rows(); ++i) P.row(i) << u(rng), u(rng), u(rng);
  P.row(17) << std::numeric_limits<float>::quiet_NaN(), 1e9f, 1e9f;   // skipped, not the max
  P.row(99) << -std::numeric_limits<float>::infinity(), 0.f, 0.f;     // skipped, not the min
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    if (i == 17 || i == 99) continue;
    lo = lo.cwiseMin(P.row(i).transpose());
    hi = hi.cwiseMax(P.row(i).transpose());
  }
  const rq::Bounds b = rq::bounds(P);
  EXPECT_EQ(b.finite, P.rows() - 2);
  EXPECT_EQ(b.min, lo);
  EXPECT_EQ(b.max, hi);
}

TEST(Bounds, EmptyAndAllNonFinite) {
  EXPECT_EQ(rq::bounds(rq::RowMatX3f(0, 3)).finite, 0);
  rq::RowMatX3f P = rq::RowMatX3f::Constant(4, 3, std::numeric_limits<float>::quiet_NaN());
  const rq::Bounds b = rq::bounds(P);
  EXPECT_EQ(b.finite, 0);
  EXPECT_EQ(b.min, Eigen::Vector3f::Zero());
}

}  // namespace
