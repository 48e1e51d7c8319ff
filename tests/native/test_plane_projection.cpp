// Projection onto local planes: noise off a plane goes, a crease stays sharp, bad input errors.
#include <gtest/gtest.h>

#include <random>

#include "reliquary/plane_projection.h"

namespace {

using rq::RowMatX3f;

RowMatX3f noisy_plane(int n, float sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::normal_distribution<float> g(0.f, sigma);
  RowMatX3f P(n, 3);
  for (int i = 0; i < n; ++i) P.row(i) << u(rng), u(rng), g(rng);
  return P;
}

double rms_z(const RowMatX3f& P) { return std::sqrt(P.col(2).squaredNorm() / P.rows()); }

TEST(PlaneProjection, NoiseAlongTheNormalShrinks) {
  const RowMatX3f P = noisy_plane(40000, 0.001f, 1);  // 1 mm noise at 5 mm spacing
  const RowMatX3f Q = P.topRows(4000);
  rq::PlaneProjectionResult r = rq::project_to_local_planes(P, Q);
  EXPECT_LT(rms_z(r.positions), 0.35 * rms_z(Q));  // about 1/sqrt(k) of the noise remains
  EXPECT_GT(r.moved, 3500);
  // points move along the (locally tilted) normal: sideways much less than they move
  const double sideways = (r.positions.leftCols(2) - Q.leftCols(2)).rowwise().norm().mean();
  EXPECT_LT(sideways, 0.2 * r.mean_shift);
  EXPECT_NEAR(r.mean_shift, 0.0008, 0.0003);
}

TEST(PlaneProjection, ACreaseIsNotRounded) {
  // two half-planes meeting at a right angle along x = 0.5 (z = 0 for x < 0.5, a wall x = 0.5 above)
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  RowMatX3f P(40000, 3);
  for (int i = 0; i < 20000; ++i) P.row(i) << 0.5f * u(rng), u(rng), 0.f;
  for (int i = 20000; i < 40000; ++i) P.row(i) << 0.5f, u(rng), 0.5f * u(rng);
  RowMatX3f Q(1, 3);
  Q << 0.49f, 0.5f, 0.01f;  // a point right at the crease, 1 cm off both planes
  rq::PlaneProjectionResult r = rq::project_to_local_planes(P, Q);
  EXPECT_EQ(r.moved, 0);
  EXPECT_EQ(r.positions.row(0), Q.row(0));
}

TEST(PlaneProjection, AnOutlierFarOffThePlaneStays) {
  const RowMatX3f P = noisy_plane(20000, 0.001f, 3);
  RowMatX3f Q(1, 3);
  Q << 0.5f, 0.5f, 0.05f;  // 50 sigma off
  EXPECT_EQ(rq::project_to_local_planes(P, Q).moved, 0);
  rq::PlaneProjectionOptions o;
  o.max_shift = 0.1;  // unless the caller allows it
  rq::PlaneProjectionResult r = rq::project_to_local_planes(P, Q, o);
  EXPECT_EQ(r.moved, 1);
  EXPECT_NEAR(r.positions(0, 2), 0.0f, 0.002f);
}

TEST(PlaneProjection, BadInputIsAnError) {
  const RowMatX3f P = noisy_plane(100, 0.001f, 4);
  RowMatX3f Q = P.topRows(5);
  EXPECT_THROW(rq::project_to_local_planes(P.topRows(2), Q), std::invalid_argument);
  rq::PlaneProjectionOptions o;
  o.k = 2;
  EXPECT_THROW(rq::project_to_local_planes(P, Q, o), std::invalid_argument);
  o = {};
  o.max_planarity = -1;
  EXPECT_THROW(rq::project_to_local_planes(P, Q, o), std::invalid_argument);
  Q(1, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(rq::project_to_local_planes(P, Q), std::invalid_argument);
  // an empty set of points to move is fine
  EXPECT_EQ(rq::project_to_local_planes(P, RowMatX3f(0, 3)).positions.rows(), 0);
}

}  // namespace
