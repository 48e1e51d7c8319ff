// CSRBF: constraints reproduced at the centres, zero beyond the support; deformation of an insert.
#include <gtest/gtest.h>

#include <random>

#include "reliquary/csrbf.h"
#include "test_helpers.h"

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
  F = rq::test::grid_faces(n);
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

TEST(Csrbf, PairsEndingOnTheHolesRimAreRejected) {
  // Original: a 1 m plane at z = 0 with a 0.4 m square hole in the middle. Insert: a flat patch
  // over the hole and its rim, 5 mm above. Every true partner is straight below, so the field
  // must move vertices along z only; the closest point of a vertex over the hole is the hole's
  // rim, sideways, and would drag the patch in x and y if kept.
  RowMatX3f Vo, Vi;
  RowMatX3i Fo, Fi, Fh;
  grid(50, 0.02f, 0.f, Vo, Fo);
  std::vector<int> kept;
  for (Eigen::Index f = 0; f < Fo.rows(); ++f) {
    Eigen::Vector3f c = (Vo.row(Fo(f, 0)) + Vo.row(Fo(f, 1)) + Vo.row(Fo(f, 2))).transpose() / 3.f;
    if (!(c.x() > 0.3f && c.x() < 0.7f && c.y() > 0.3f && c.y() < 0.7f)) kept.push_back(int(f));
  }
  Fh.resize(Eigen::Index(kept.size()), 3);
  for (size_t k = 0; k < kept.size(); ++k) Fh.row(Eigen::Index(k)) = Fo.row(kept[k]);
  grid(30, 0.02f, 0.005f, Vi, Fi);  // x, y in [0.2, 0.8]
  Vi.col(0).array() += 0.2f;
  Vi.col(1).array() += 0.2f;
  rq::CsrbfDeformOptions o;
  o.support = 0.06;
  o.max_distance = 0.05;  // reaches 5 cm into the hole
  o.rim_tolerance = 0.001;  // the insert's edges are as long as the hole is wide here
  rq::CsrbfDeformResult r = rq::csrbf_deform(Vi, Fi, Vo, Fh, o);
  const RowMatX3f moved = r.vertices - Vi;
  EXPECT_LT(moved.leftCols(2).cwiseAbs().maxCoeff(), 1e-5f);
  EXPECT_GT(moved.col(2).cwiseAbs().maxCoeff(), 0.004f);  // the rim came down onto the plane
  // off: vertices over the hole near its rim are pulled sideways onto it
  o.reject_boundary = false;
  rq::CsrbfDeformResult bad = rq::csrbf_deform(Vi, Fi, Vo, Fh, o);
  EXPECT_GT((bad.vertices - Vi).leftCols(2).cwiseAbs().maxCoeff(), 0.005f);
}

TEST(Csrbf, RimOnlyLeavesTheInteriorUnmoved) {
  // boundary_only: vertices farther than the support from the insert's boundary keep their place.
  RowMatX3f Vo, Vi;
  RowMatX3i Fo, Fi;
  grid(50, 0.02f, 0.f, Vo, Fo);
  grid(20, 0.02f, 0.f, Vi, Fi);
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.f, 0.002f);
  for (Eigen::Index i = 0; i < Vo.rows(); ++i) Vo(i, 2) = noise(rng);  // a noisy scanned surface
  Vi.col(0).array() += 0.3f;
  Vi.col(1).array() += 0.3f;
  rq::CsrbfDeformOptions o;
  o.support = 0.05;
  o.max_distance = 0.02;
  o.boundary_only = true;
  rq::CsrbfDeformResult r = rq::csrbf_deform(Vi, Fi, Vo, Fo, o);
  int interior = 0, rim_closed = 0, rim = 0;
  for (Eigen::Index i = 0; i < Vi.rows(); ++i) {
    const float x = Vi(i, 0) - 0.3f, y = Vi(i, 1) - 0.3f;
    const float to_edge = std::min(std::min(x, 0.4f - x), std::min(y, 0.4f - y));
    if (to_edge > 0.05f + 1e-4f) {
      ++interior;
      ASSERT_EQ(r.vertices(i, 2), 0.f) << i;
    } else if (to_edge < 1e-4f) {
      ++rim;
      rim_closed += r.gap_after(i) < 1e-4f;
    }
  }
  EXPECT_GT(interior, 50);
  EXPECT_GT(rim_closed, rim * 9 / 10);  // the noisy surface met at (nearly) every rim vertex
  // all vertices pulling: the interior takes on the surface's noise
  o.boundary_only = false;
  rq::CsrbfDeformResult all = rq::csrbf_deform(Vi, Fi, Vo, Fo, o);
  EXPECT_GT(all.vertices.col(2).cwiseAbs().maxCoeff(), 0.002f);
}

}  // namespace
