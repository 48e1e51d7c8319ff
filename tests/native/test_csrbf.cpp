// CSRBF: constraints reproduced at the centres, zero beyond the support; deformation of an insert.
#include <gtest/gtest.h>

#include <random>

#include "reliquary/csrbf.h"

namespace {

using rq::RowMatX3f;
using rq::RowMatX3i;

TEST(Csrbf, WendlandShape) {
  EXPECT_DOUBLE_EQ(rq::wendland_c2(0, 2), 1.0);
  EXPECT_DOUBLE_EQ(rq::wendland_c2(2, 2), 0.0);
  EXPECT_DOUBLE_EQ(rq::wendland_c2(5, 2), 0.0);
  // (1 - 1/2)^4 (4/2 + 1) = 3/16
  EXPECT_NEAR(rq::wendland_c2(1, 2), 3.0 / 16.0, 1e-15);
}

TEST(Csrbf, ReproducesConstraintsAndVanishesBeyondSupport) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.f, 1.f), d(-0.01f, 0.01f);
  const int n = 300;
  RowMatX3f C(n, 3), D(n, 3);
  for (int i = 0; i < n; ++i) {
    C.row(i) << u(rng), u(rng), u(rng);
    D.row(i) << d(rng), d(rng), d(rng);
  }
  rq::CsrbfOptions o;
  o.support = 0.3;
  rq::CsrbfField f = rq::csrbf_fit(C, D, o);
  RowMatX3f at = rq::csrbf_evaluate(f, C);
  EXPECT_LT((at - D).cwiseAbs().maxCoeff(), 1e-6f);
  // points farther than R from every centre (the cube is [0, 1]^3)
  RowMatX3f far(3, 3);
  far << 1.31f, 0.5f, 0.5f, -0.31f, -0.31f, 0.2f, 0.5f, 0.5f, 2.0f;
  RowMatX3f out = rq::csrbf_evaluate(f, far);
  EXPECT_EQ(out.cwiseAbs().maxCoeff(), 0.f);
  // regularised: no longer exact, still close and smooth
  o.regularization = 0.5;
  RowMatX3f smooth = rq::csrbf_evaluate(rq::csrbf_fit(C, D, o), C);
  EXPECT_GT((smooth - D).cwiseAbs().maxCoeff(), 1e-5f);
}

TEST(Csrbf, FitErrors) {
  RowMatX3f C(2, 3), D(3, 3);
  C.setZero();
  D.setZero();
  EXPECT_THROW(rq::csrbf_fit(C, D), std::invalid_argument);
  rq::CsrbfOptions o;
  o.support = 0;
  EXPECT_THROW(rq::csrbf_fit(C, C, o), std::invalid_argument);
  // coincident centres, no regularisation: singular
  o.support = 1;
  EXPECT_THROW(rq::csrbf_fit(C, C, o), std::invalid_argument);
}

void grid(int n, float h, float z, RowMatX3f& V, RowMatX3i& F) {
  V.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) V.row(j * (n + 1) + i) << i * h, j * h, z;
  F.resize(2 * n * n, 3);
  for (int j = 0, t = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      int a = j * (n + 1) + i;
      F.row(t++) << a, a + 1, a + n + 2;
      F.row(t++) << a, a + n + 2, a + n + 1;
    }
}

TEST(Csrbf, DeformPullsInsertOntoTheSurface) {
  // Original: a 1 m plane at z = 0. Insert: a smaller plane 5 mm above it, tilted a little.
  RowMatX3f Vo, Vi;
  RowMatX3i Fo, Fi;
  grid(50, 0.02f, 0.f, Vo, Fo);
  grid(20, 0.02f, 0.f, Vi, Fi);
  for (Eigen::Index i = 0; i < Vi.rows(); ++i) Vi(i, 2) = 0.005f + 0.01f * Vi(i, 0);
  Vi.col(0).array() += 0.3f;
  Vi.col(1).array() += 0.3f;
  rq::CsrbfDeformOptions o;
  o.support = 0.12;
  o.max_distance = 0.02;
  rq::CsrbfDeformResult r = rq::csrbf_deform(Vi, Fi, Vo, Fo, o);
  EXPECT_GT(r.constraints, 10);
  EXPECT_GT(r.gap_before.maxCoeff(), 0.004f);
  EXPECT_LT(r.gap_after.maxCoeff(), 0.0005f);
  // patch far from any surface: a clear error
  RowMatX3f far = Vi;
  far.col(2).array() += 1.f;
  EXPECT_THROW(rq::csrbf_deform(far, Fi, Vo, Fo, o), std::invalid_argument);
  EXPECT_THROW(rq::csrbf_deform(Vi, Fi, RowMatX3f(0, 3), RowMatX3i(0, 3), o), std::invalid_argument);
}

}  // namespace
