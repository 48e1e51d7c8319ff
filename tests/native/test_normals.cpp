// Normals: PCA on known surfaces; orientation toward stations, toward a point, MST propagation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "reliquary/normals.h"
#include "test_helpers.h"

namespace {

using rq::NormalOptions;
using rq::NormalOrientation;
using rq::RowMatX3f;

RowMatX3f sphere(int n, const Eigen::Vector3f& centre, float radius, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  RowMatX3f p(n, 3);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3f d(g(rng), g(rng), g(rng));
    p.row(i) = (centre + radius * d.normalized()).transpose();
  }
  return p;
}

NormalOptions with(NormalOrientation o) {
  NormalOptions opt;
  opt.orientation = o;
  return opt;
}

TEST(Normals, PlaneNormalsArePerpendicular) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  const Eigen::Vector3f a = Eigen::Vector3f(1, 0, 0.3f).normalized(), b = Eigen::Vector3f(0, 1, -0.5f).normalized();
  const Eigen::Vector3f normal = a.cross(b).normalized();
  RowMatX3f P(2000, 3);
  for (int i = 0; i < P.rows(); ++i) P.row(i) = (u(rng) * a + u(rng) * b).transpose();
  const RowMatX3f N = rq::estimate_normals(P, with(NormalOrientation::none));
  for (int i = 0; i < P.rows(); ++i) {
    EXPECT_NEAR(N.row(i).norm(), 1.f, 1e-5f);
    EXPECT_GT(std::abs(N.row(i).dot(normal)), 0.9999f) << i;
  }
}

TEST(Normals, MstOnSphereIsOutward) {
  const RowMatX3f P = sphere(4000, Eigen::Vector3f(0, 0, 0), 1.f, 2);
  const RowMatX3f N = rq::estimate_normals(P, with(NormalOrientation::mst));
  for (int i = 0; i < P.rows(); ++i) EXPECT_GT(N.row(i).dot(P.row(i)), 0.9f) << i;
  // automatic without stations or a point is mst too.
  EXPECT_EQ(rq::estimate_normals(P), N);
}

TEST(Normals, MstHandlesComponents) {
  RowMatX3f P(6000, 3);
  const Eigen::Vector3f c1(0, 0, 0), c2(5, 0, -1), c3(0, 6, 2);
  P.topRows(2000) = sphere(2000, c1, 1.f, 3);
  P.middleRows(2000, 2000) = sphere(2000, c2, 0.5f, 4);
  P.bottomRows(2000) = sphere(2000, c3, 2.f, 5);
  RowMatX3f N = rq::estimate_normals(P, with(NormalOrientation::none));
  for (int i = 0; i < 6000; i += 2) N.row(i) = -N.row(i);  // scramble signs
  rq::PointIndex index(P);
  const int components = rq::orient_normals_mst(P, N, index.knn(P, 12).indices);
  EXPECT_EQ(components, 3);
  for (int i = 0; i < 6000; ++i) {
    const Eigen::Vector3f c = i < 2000 ? c1 : (i < 4000 ? c2 : c3);
    EXPECT_GT(N.row(i).dot(P.row(i) - c.transpose()), 0.f) << i;
  }
}

TEST(Normals, TowardCentrePointsInward) {
  const Eigen::Vector3f c(3, -2, 1);
  const RowMatX3f P = sphere(3000, c, 2.f, 6);
  NormalOptions o;
  o.toward = c;
  const RowMatX3f N = rq::estimate_normals(P, o);  // automatic: toward
  for (int i = 0; i < P.rows(); ++i) EXPECT_LT(N.row(i).dot(P.row(i) - c.transpose()), -0.9f * 2.f) << i;
  o.orientation = NormalOrientation::toward;
  EXPECT_EQ(rq::estimate_normals(P, o), N);
}

TEST(Normals, RadiusNeighbourhoods) {
  const RowMatX3f P = sphere(5000, Eigen::Vector3f::Zero(), 1.f, 7);
  NormalOptions o;
  o.k = 0;
  o.radius = 0.15f;
  o.toward = Eigen::Vector3f(0, 0, 0);
  const RowMatX3f N = rq::estimate_normals(P, o);
  for (int i = 0; i < P.rows(); ++i) EXPECT_LT(N.row(i).dot(P.row(i)), -0.95f) << i;
  // A radius holding no other point gives zero normals.
  o.radius = 1e-6f;
  const RowMatX3f Z = rq::estimate_normals(P, o);
  EXPECT_EQ(Z.cwiseAbs().maxCoeff(), 0.f);
}

TEST(Normals, StationsOrientEachPointTowardItsScanner) {
  // Floor z=0 seen from a station above, and a ceiling z=3 seen from the same station.
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(0.f, 4.f);
  const int n = 3000;
  RowMatX3f P(n, 3);
  rq::VecXi station(n);
  for (int i = 0; i < n; ++i) {
    const bool floor = i % 2 == 0;
    P.row(i) << u(rng), u(rng), floor ? 0.f : 3.f;
    station[i] = i % 3 == 0 ? 1 : 0;
  }
  RowMatX3f S(2, 3);
  S << 2, 2, 1.5f, 1, 1, 1.0f;
  const RowMatX3f N = rq::estimate_normals(P, station, S);  // automatic: stations
  for (int i = 0; i < n; ++i) EXPECT_FLOAT_EQ(N(i, 2), i % 2 == 0 ? 1.f : -1.f) << i;
  EXPECT_EQ(rq::estimate_normals(P, station, S, with(NormalOrientation::stations)), N);
  // Explicit mst ignores the stations: both planes seeded +z at the top (the ceiling's first point).
  const RowMatX3f M = rq::estimate_normals(P, station, S, with(NormalOrientation::mst));
  for (int i = 1; i < n; i += 2) EXPECT_GT(M(i, 2), 0.99f) << i;
}

using rq::test::error_of;

TEST(Normals, DegenerateInputs) {
  EXPECT_EQ(rq::estimate_normals(RowMatX3f(0, 3)).rows(), 0);
  EXPECT_EQ(error_of([] { rq::estimate_normals(RowMatX3f::Zero(2, 3)); }),
            "positions: normals need at least 3 points, got 2");
  // Fewer points than k: k is capped.
  RowMatX3f tri(4, 3);
  tri << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  const RowMatX3f Nt = rq::estimate_normals(tri);
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(Nt(i, 2), 1.f);  // mst seed turned +z
  // All points coincide: zero normals, no NaN.
  const RowMatX3f same = RowMatX3f::Ones(20, 3);
  EXPECT_EQ(rq::estimate_normals(same).cwiseAbs().maxCoeff(), 0.f);
  // Duplicates among regular points do not break PCA.
  RowMatX3f dup = sphere(500, Eigen::Vector3f::Zero(), 1.f, 9);
  dup.bottomRows(100) = dup.topRows(100);
  const RowMatX3f Nd = rq::estimate_normals(dup);
  EXPECT_TRUE(Nd.allFinite());
  for (int i = 0; i < dup.rows(); ++i) EXPECT_GT(Nd.row(i).dot(dup.row(i)), 0.8f) << i;

  RowMatX3f bad = sphere(50, Eigen::Vector3f::Zero(), 1.f, 10);
  bad(12, 0) = NAN;
  EXPECT_EQ(error_of([&] { rq::estimate_normals(bad); }),
            "positions: row 12 is not finite (NaN or inf); 1 such rows, drop them first");
  const RowMatX3f P = sphere(50, Eigen::Vector3f::Zero(), 1.f, 11);
  EXPECT_NE(error_of([&] { rq::estimate_normals(P, with(NormalOrientation::stations)); }).find("needs station"),
            std::string::npos);
  EXPECT_NE(error_of([&] { rq::estimate_normals(P, with(NormalOrientation::toward)); }).find("needs a toward"),
            std::string::npos);
  rq::VecXi st = rq::VecXi::Zero(50);
  st[7] = 3;
  EXPECT_EQ(error_of([&] { rq::estimate_normals(P, st, RowMatX3f::Zero(2, 3)); }),
            "station: point 7 names station 3 but there are 2 station positions");
  EXPECT_NE(error_of([&] { rq::estimate_normals(P, rq::VecXi::Zero(10), RowMatX3f::Zero(1, 3)); }).find("one index per point"),
            std::string::npos);
  NormalOptions o;
  o.k = 2;
  EXPECT_NE(error_of([&] { rq::estimate_normals(P, o); }).find("k >= 3"), std::string::npos);
}

TEST(Normals, ProgressAndCancel) {
  const RowMatX3f P = sphere(100000, Eigen::Vector3f::Zero(), 1.f, 12);
  std::vector<float> seen;
  rq::estimate_normals(P, {}, [&](float f) { seen.push_back(f); return true; });
  ASSERT_GT(seen.size(), 2u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_FLOAT_EQ(seen.back(), 1.f);
  int calls = 0;
  EXPECT_THROW(rq::estimate_normals(P, {}, [&](float f) { return ++calls < 3; }), rq::Cancelled);
}

}  // namespace
