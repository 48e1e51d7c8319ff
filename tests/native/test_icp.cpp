// ICP recovers a known rigid motion: point-to-point and point-to-plane, onto clouds and meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "reliquary/icp.h"
#include "test_helpers.h"

namespace {

using rq::RowMatX3f;
using rq::RowMatX3i;

// A bumpy 2 m by 2 m height field (no sliding symmetry) as a grid mesh.
void bumpy_mesh(int n, RowMatX3f& V, RowMatX3i& F) {
  V.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      float x = -1.f + 2.f * i / n, y = -1.f + 2.f * j / n;
      V.row(j * (n + 1) + i) << x, y, 0.15f * std::sin(3 * x) * std::cos(2 * y) + 0.1f * x * x - 0.05f * y;
    }
  F = rq::test::grid_faces(n);
}

RowMatX3f sample_on(const RowMatX3f& V, const RowMatX3i& F, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> face(0, int(F.rows()) - 1);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  RowMatX3f P(count, 3);
  for (int i = 0; i < count; ++i) {
    int f = face(rng);
    float a = u(rng), b = u(rng);
    if (a + b > 1) { a = 1 - a; b = 1 - b; }
    P.row(i) = V.row(F(f, 0)) + a * (V.row(F(f, 1)) - V.row(F(f, 0))) + b * (V.row(F(f, 2)) - V.row(F(f, 0)));
  }
  return P;
}

Eigen::Matrix4d known_motion() {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(3.0 * M_PI / 180, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  M.topRightCorner<3, 1>() << 0.03, -0.02, 0.04;
  return M;
}

void expect_recovered(const Eigen::Matrix4d& found, const Eigen::Matrix4d& truth) {
  Eigen::Matrix3d dR = found.topLeftCorner<3, 3>() * truth.topLeftCorner<3, 3>().transpose();
  double angle_deg = Eigen::AngleAxisd(dR).angle() * 180 / M_PI;
  double shift = (found.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm();
  EXPECT_LT(angle_deg, 0.05);
  EXPECT_LT(shift, 1e-4);
}

struct Case {
  rq::IcpMethod method;
  bool mesh_target;
};

class IcpRecovers : public ::testing::TestWithParam<Case> {};

TEST_P(IcpRecovers, KnownRigidMotion) {
  RowMatX3f V;
  RowMatX3i F;
  bumpy_mesh(60, V, F);
  RowMatX3f on_surface = sample_on(V, F, 3000, 7);
  const Eigen::Matrix4d M = known_motion();
  // The source is the surface sample moved away by M^-1, so ICP must find M.
  RowMatX3f S = rq::transform_points(on_surface, M.inverse());
  rq::IcpOptions o;
  o.method = GetParam().method;
  // point-to-point converges linearly along the surface (about 900 steps here), point-to-plane
  // in about ten
  o.max_iterations = 1500;
  o.max_correspondence_distance = 0.5f;
  rq::IcpResult r;
  if (GetParam().mesh_target) {
    r = rq::icp(S, V, F, o);
  } else {
    RowMatX3i none(0, 3);
    r = rq::icp(S, on_surface, none, o);  // cloud target: the same points, unmoved
  }
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.fitness, 1.0, 1e-9);
  EXPECT_LT(r.rmse, 1e-4);
  expect_recovered(r.transform, M);
}

INSTANTIATE_TEST_SUITE_P(Variants, IcpRecovers,
                         ::testing::Values(Case{rq::IcpMethod::point_to_point, false},
                                           Case{rq::IcpMethod::point_to_point, true},
                                           Case{rq::IcpMethod::point_to_plane, false},
                                           Case{rq::IcpMethod::point_to_plane, true}));

// The bumpy mesh (V, F) and a source S = its samples moved by known_motion()^-1, every `every`-th
// of the first count * every samples lifted by dz off the surface.
struct LiftedCase {
  RowMatX3f V, S;
  RowMatX3i F;
  Eigen::Matrix4d M = known_motion();
};

LiftedCase lifted_case(unsigned seed, int count, int every, float dz) {
  LiftedCase c;
  bumpy_mesh(40, c.V, c.F);
  RowMatX3f on_surface = sample_on(c.V, c.F, 2000, seed);
  for (int i = 0; i < count; ++i) on_surface(i * every, 2) += dz;
  c.S = rq::transform_points(on_surface, c.M.inverse());
  return c;
}

rq::IcpOptions plane_options() {
  rq::IcpOptions o;
  o.method = rq::IcpMethod::point_to_plane;
  o.max_iterations = 200;
  return o;
}

TEST(Icp, TrimmingIgnoresOutliers) {
  const LiftedCase c = lifted_case(3, 200, 1, 0.03f);  // 10% outliers 3 cm off the surface
  rq::IcpOptions o = plane_options();
  o.trim_fraction = 0.15f;
  rq::IcpResult r = rq::icp(c.S, c.V, c.F, o);
  expect_recovered(r.transform, c.M);
}

// A quarter of the source 1.5 cm off the surface, inside the correspondence distance (points the
// target never saw, as between two scanner stations): they bias plain point-to-plane by mm;
// max_plane_distance rejects them and the motion is recovered.
TEST(Icp, PlaneDistanceRejectsPointsWithNoCounterpart) {
  const LiftedCase c = lifted_case(5, 500, 4, 0.015f);
  const Eigen::Matrix4d& M = c.M;
  rq::IcpOptions o = plane_options();
  o.max_correspondence_distance = 0.05f;
  const rq::IcpResult plain = rq::icp(c.S, c.V, c.F, o, M);
  EXPECT_GT((plain.transform.topRightCorner<3, 1>() - M.topRightCorner<3, 1>()).norm(), 1e-3);
  o.max_plane_distance = 0.01f;
  const rq::IcpResult gated = rq::icp(c.S, c.V, c.F, o, M);
  expect_recovered(gated.transform, M);
  EXPECT_EQ(gated.correspondences, 1500);
  o.max_plane_distance = 0.f;
  EXPECT_THROW(rq::icp(c.S, c.V, c.F, o), std::invalid_argument);
}

TEST(Icp, ClearErrors) {
  RowMatX3f V;
  RowMatX3i F;
  bumpy_mesh(10, V, F);
  RowMatX3f empty(0, 3);
  EXPECT_THROW(rq::icp(empty, V, F), std::invalid_argument);
  EXPECT_THROW(rq::icp(V, empty, RowMatX3i(0, 3)), std::invalid_argument);
  // far from the target: no pair within the distance
  RowMatX3f far = V;
  far.col(2).array() += 10.f;
  rq::IcpOptions o;
  o.max_correspondence_distance = 0.1f;
  EXPECT_THROW(rq::icp(far, V, F, o), std::invalid_argument);
  RowMatX3f nan = V;
  nan(3, 1) = std::nanf("");
  EXPECT_THROW(rq::icp(nan, V, F), std::invalid_argument);
  RowMatX3i bad = F;
  bad(0, 0) = 100000;
  EXPECT_THROW(rq::icp(V, V, bad), std::invalid_argument);
}

TEST(Icp, CancelStops) {
  RowMatX3f V;
  RowMatX3i F;
  bumpy_mesh(10, V, F);
  EXPECT_THROW(rq::icp(V, V, F, {}, Eigen::Matrix4d::Identity(), [](float) { return false; }), rq::Cancelled);
}

}  // namespace
