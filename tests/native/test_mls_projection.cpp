// Robust MLS projection: noise off a plane and a sphere goes (the quadric keeps the radius), a
// crease is not rounded, an outlier stays, bad input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "reliquary/mls_projection.h"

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

TEST(MlsProjection, NoiseAlongTheNormalShrinks) {
  const RowMatX3f P = noisy_plane(40000, 0.001f, 1);  // 1 mm noise at 5 mm spacing
  const RowMatX3f Q = P.topRows(4000);
  rq::MlsProjectionResult r = rq::mls_project(P, Q);
  EXPECT_LT(rms_z(r.positions), 0.55 * rms_z(Q));  // a quadric over ~24 points keeps about half
  EXPECT_GT(r.moved, 3800);
  EXPECT_LT(r.plane_fallbacks, 40);
  // points move along the (locally tilted) normal: sideways much less than they move
  const double sideways = (r.positions.leftCols(2) - Q.leftCols(2)).rowwise().norm().mean();
  EXPECT_LT(sideways, 0.2 * r.mean_shift);
  EXPECT_NEAR(r.mean_shift, 0.0008, 0.0003);
}

TEST(MlsProjection, TheQuadricKeepsASpheresRadiusWhereAPlaneShrinksIt) {
  // a cranium-sized sphere (r 8 cm) sampled at about 6 mm with 1 mm of radial noise
  std::mt19937 rng(5);
  std::normal_distribution<float> g(0.f, 1.f);
  const double R = 0.08;
  RowMatX3f P(2000, 3);
  for (int i = 0; i < P.rows(); ++i) {
    Eigen::Vector3f d(g(rng), g(rng), g(rng));
    P.row(i) = (d.normalized() * static_cast<float>(R + 0.001 * g(rng))).transpose();
  }
  auto radial = [&](const RowMatX3f& X, double& bias, double& rms) {
    bias = rms = 0;
    for (int i = 0; i < X.rows(); ++i) {
      const double e = X.row(i).cast<double>().norm() - R;
      bias += e, rms += e * e;
    }
    bias /= X.rows(), rms = std::sqrt(rms / X.rows());
  };
  double bias0, rms0, bias2, rms2, bias1, rms1;
  radial(P, bias0, rms0);
  radial(rq::mls_project(P, P).positions, bias2, rms2);
  rq::MlsProjectionOptions plane;
  plane.degree = 1;
  radial(rq::mls_project(P, P, plane).positions, bias1, rms1);
  EXPECT_LT(rms2, 0.6 * rms0);
  EXPECT_LT(std::abs(bias2), 0.0002);  // within 0.2 mm of the true radius on average
  EXPECT_LT(bias1, -0.0004);           // the plane pulls every point inwards by the sagitta
  EXPECT_LT(rms2, rms1);
}

TEST(MlsProjection, ACreaseIsNotRounded) {
  // two noisy half-planes meeting at a right angle along x = 0.5: the floor z = 0 (x < 0.5) and a
  // wall x = 0.5 (z > 0). Points within 2 cm of the crease move towards their own plane.
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::normal_distribution<float> g(0.f, 0.001f);
  RowMatX3f P(40000, 3);
  for (int i = 0; i < 20000; ++i) P.row(i) << 0.5f * u(rng), u(rng), g(rng);
  for (int i = 20000; i < 40000; ++i) P.row(i) << 0.5f + g(rng), u(rng), 0.5f * u(rng);
  auto off_surface = [](const RowMatX3f& X, const std::vector<int>& rows) {
    double sum = 0;
    for (int i : rows) {
      const double d = i < 20000 ? std::abs(X(i, 2)) : std::abs(X(i, 0) - 0.5);  // to the point's own plane
      sum += d * d;
    }
    return std::sqrt(sum / rows.size());
  };
  std::vector<int> near;
  for (int i = 0; i < P.rows(); ++i)
    if (std::abs(P(i, 0) - 0.5f) < 0.02f && P(i, 2) < 0.02f) near.push_back(i);
  ASSERT_GT(near.size(), 300u);
  const double before = off_surface(P, near);
  const rq::MlsProjectionResult r = rq::mls_project(P, P);
  EXPECT_LT(off_surface(r.positions, near), 0.8 * before);
  // nothing is pulled onto a fillet: no point near the crease ends further from its own plane
  // than the noise put points (a rounded corner of 1 cm radius would leave them ~3 mm off)
  double worst_before = 0, worst_after = 0;
  for (int i : near) {
    auto own = [&](const RowMatX3f& X) { return i < 20000 ? std::abs(X(i, 2)) : std::abs(X(i, 0) - 0.5); };
    worst_before = std::max(worst_before, static_cast<double>(own(P)));
    worst_after = std::max(worst_after, static_cast<double>(own(r.positions)));
  }
  EXPECT_LT(worst_after, worst_before);
}

TEST(MlsProjection, AnOutlierFarOffThePlaneStays) {
  const RowMatX3f P = noisy_plane(20000, 0.001f, 3);
  RowMatX3f Q(1, 3);
  Q << 0.5f, 0.5f, 0.05f;  // 50 sigma off
  EXPECT_EQ(rq::mls_project(P, Q).moved, 0);
  rq::MlsProjectionOptions o;
  o.max_shift = 0.1;  // unless the caller allows it
  rq::MlsProjectionResult r = rq::mls_project(P, Q, o);
  EXPECT_EQ(r.moved, 1);
  EXPECT_NEAR(r.positions(0, 2), 0.0f, 0.002f);
}

TEST(MlsProjection, TooFewNeighboursWithinMaxRadiusLeaveThePointAlone) {
  const RowMatX3f P = noisy_plane(40000, 0.001f, 6);  // about 5 mm apart
  const RowMatX3f Q = P.topRows(1000);
  rq::MlsProjectionOptions o;
  o.max_radius = 0.012;  // about 18 neighbours within reach: all move
  EXPECT_GT(rq::mls_project(P, Q, o).moved, 950);
  o.max_radius = 0.004;  // about 2 within reach (< min_neighbours 10): none moves
  const rq::MlsProjectionResult r = rq::mls_project(P, Q, o);
  EXPECT_EQ(r.moved, 0);
  EXPECT_EQ(r.positions, Q);
}

TEST(MlsProjection, NoisyPointsMoveOntoACleanReference) {
  RowMatX3f P = noisy_plane(40000, 0.0f, 7);  // exact plane: every residual is 0
  const RowMatX3f Q = noisy_plane(1000, 0.001f, 8);
  const rq::MlsProjectionResult r = rq::mls_project(P, Q);
  EXPECT_GT(r.moved, 990);
  EXPECT_LT(rms_z(r.positions), 0.3 * rms_z(Q));  // all but the few beyond d_k / 5 lie on it
}

TEST(MlsProjection, ScanLinesFallBackToAPlaneInsteadOfAmplifyingNoise) {
  // TLS-like: lines 1 cm apart, points 1 mm apart along them, 1 mm noise; the queries lie
  // between the lines, where a quadric over two lines extrapolates
  std::mt19937 rng(9);
  std::normal_distribution<float> g(0.f, 0.001f);
  RowMatX3f P(20 * 1000, 3);
  for (int line = 0; line < 20; ++line)
    for (int i = 0; i < 1000; ++i) P.row(line * 1000 + i) << 0.001f * i, 0.01f * line, g(rng);
  RowMatX3f Q(500, 3);
  for (int i = 0; i < 500; ++i) Q.row(i) << 0.2f + 0.001f * i, 0.055f + 0.01f * (i % 10), g(rng);
  const rq::MlsProjectionResult r = rq::mls_project(P, Q);
  EXPECT_GT(r.plane_fallbacks, 250);
  EXPECT_LT(rms_z(r.positions), 0.6 * rms_z(Q));  // smoothed, not amplified
}

TEST(MlsProjection, CollinearNeighboursFallBackToAPlaneOrStay) {
  RowMatX3f P(50, 3);  // a line: no quadric, and no plane either
  for (int i = 0; i < 50; ++i) P.row(i) << 0.01f * i, 0.f, 0.f;
  rq::MlsProjectionResult r = rq::mls_project(P, P);
  ASSERT_TRUE(r.positions.allFinite());
  EXPECT_LT((r.positions - P).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(MlsProjection, BadInputIsAnError) {
  const RowMatX3f P = noisy_plane(100, 0.001f, 4);
  RowMatX3f Q = P.topRows(5);
  EXPECT_THROW(rq::mls_project(P.topRows(2), Q), std::invalid_argument);
  for (auto bad : {+[](rq::MlsProjectionOptions& o) { o.k = 2; }, +[](rq::MlsProjectionOptions& o) { o.degree = 3; },
                   +[](rq::MlsProjectionOptions& o) { o.robust_iterations = -1; },
                   +[](rq::MlsProjectionOptions& o) { o.kernel_scale = 0; },
                   +[](rq::MlsProjectionOptions& o) { o.max_shift = -1; },
                   +[](rq::MlsProjectionOptions& o) { o.max_radius = -1; },
                   +[](rq::MlsProjectionOptions& o) { o.min_neighbours = 2; }}) {
    rq::MlsProjectionOptions o;
    bad(o);
    EXPECT_THROW(rq::mls_project(P, Q, o), std::invalid_argument);
  }
  rq::MlsProjectionOptions few;
  few.k = 8;  // below min_neighbours 10: nothing could move, so it is an error
  try {
    rq::mls_project(P, Q, few);
    ADD_FAILURE() << "k < min_neighbours accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_neighbours (10) exceeds k (8)"), std::string::npos) << e.what();
  }
  rq::MlsProjectionOptions scale;
  scale.kernel_scale = std::numeric_limits<double>::quiet_NaN();
  try {
    rq::mls_project(P, Q, scale);
    ADD_FAILURE() << "NaN kernel_scale accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("got nan"), std::string::npos) << e.what();
  }
  RowMatX3f Pbad = P;
  Pbad(7, 2) = std::numeric_limits<float>::infinity();
  try {
    rq::mls_project(Pbad, Q);
    ADD_FAILURE() << "inf in the reference accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reference: row 7 is not finite"), std::string::npos) << e.what();
  }
  Q(1, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(rq::mls_project(P, Q), std::invalid_argument);
  // an empty set of points to move is fine
  EXPECT_EQ(rq::mls_project(P, RowMatX3f(0, 3)).positions.rows(), 0);
}

}  // namespace
