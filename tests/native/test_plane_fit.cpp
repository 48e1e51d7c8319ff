// Known answers for fit_plane: x + y + z + 1 = 0, vertical walls, degenerate landmarks.
#include <gtest/gtest.h>

#include <random>

#include "reliquary/plane_fit.h"

namespace {

std::string error_of(const rq::RowMatX3d& Q, rq::PlaneFitMethod m = rq::PlaneFitMethod::orthogonal) {
  rq::PlaneFitOptions o;
  o.method = m;
  try {
    rq::fit_plane(Q, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

// Points on x + y + z + 1 = 0 with optional noise along the normal.
rq::RowMatX3d tilted(int n, double noise) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5, 5);
  std::normal_distribution<double> g(0, 1);
  const Eigen::Vector3d normal = Eigen::Vector3d::Ones().normalized();
  rq::RowMatX3d Q(n, 3);
  for (int i = 0; i < n; ++i) {
    const double x = u(rng), y = u(rng);
    Eigen::Vector3d p(x, y, -x - y - 1);
    Q.row(i) = (p + noise * g(rng) * normal).transpose();
  }
  return Q;
}

TEST(PlaneFit, KnownPlaneBothMethods) {
  const rq::RowMatX3d Q = tilted(25, 0);
  const Eigen::Vector3d n = Eigen::Vector3d::Ones().normalized();
  for (auto m : {rq::PlaneFitMethod::orthogonal, rq::PlaneFitMethod::z}) {
    rq::PlaneFitOptions o;
    o.method = m;
    const rq::PlaneFit f = rq::fit_plane(Q, o);
    EXPECT_LT((f.normal - n).norm(), 1e-12) << rq::to_string(m);  // oriented n_z > 0
    EXPECT_NEAR(f.point.sum(), -1.0, 1e-12);  // point on the plane
    EXPECT_LT(f.rms, 1e-12);
    EXPECT_EQ(f.residuals.size(), 25);
    EXPECT_EQ(f.method, m);
  }
  rq::PlaneFitOptions o;
  o.method = rq::PlaneFitMethod::z;
  const rq::PlaneFit z = rq::fit_plane(Q, o);
  EXPECT_LT((z.z_coefficients - Eigen::Vector3d(-1, -1, -1)).norm(), 1e-12);
}

TEST(PlaneFit, NoisyResidualsAreSignedDistances) {
  const rq::RowMatX3d Q = tilted(2000, 0.01);
  const rq::PlaneFit f = rq::fit_plane(Q);
  EXPECT_NEAR(f.rms, 0.01, 0.001);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(f.residuals[i], (Q.row(i).transpose() - f.point).dot(f.normal), 1e-12);
  EXPECT_NEAR(f.residuals.mean(), 0, 1e-12);
}

TEST(PlaneFit, VerticalWallOrthogonalOkZRefused) {
  rq::RowMatX3d wall(5, 3);
  wall << 2, 0, 0, 2, 3, 0, 2, 0, 2.5, 2, 3, 2.5, 2, 1.5, 1;  // the wall x = 2
  const rq::PlaneFit f = rq::fit_plane(wall);
  EXPECT_LT((f.normal - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  EXPECT_NEAR(f.point.x(), 2, 1e-12);
  const std::string e = error_of(wall, rq::PlaneFitMethod::z);
  EXPECT_NE(e.find("method 'z'"), std::string::npos) << e;
  EXPECT_NE(e.find("90.00 degrees"), std::string::npos) << e;
  EXPECT_NE(e.find("orthogonal"), std::string::npos) << e;
  // 80 degrees is still allowed by the z form and agrees with the orthogonal fit.
  const double a = 80 * M_PI / 180;
  rq::RowMatX3d steep(4, 3);
  const Eigen::Vector3d n(std::sin(a), 0, std::cos(a));
  const Eigen::Vector3d u(std::cos(a), 0, -std::sin(a)), v(0, 1, 0);
  for (int i = 0; i < 4; ++i) steep.row(i) = ((i & 1) * u + (i >> 1) * v + 0.3 * (i == 3) * u).transpose();
  rq::PlaneFitOptions oz;
  oz.method = rq::PlaneFitMethod::z;
  EXPECT_LT((rq::fit_plane(steep, oz).normal - n).norm(), 1e-9);
}

TEST(PlaneFit, DegenerateLandmarksRefused) {
  rq::RowMatX3d two(2, 3);
  two << 0, 0, 0, 1, 0, 0;
  EXPECT_NE(error_of(two).find("at least 3 landmarks, got 2"), std::string::npos);
  rq::RowMatX3d same = rq::RowMatX3d::Constant(4, 3, 7.0);
  EXPECT_NE(error_of(same).find("coincident landmarks: all 4"), std::string::npos) << error_of(same);
  rq::RowMatX3d dup(3, 3);
  dup << 0, 0, 0, 1, 1, 0, 1, 1, 0;
  EXPECT_NE(error_of(dup).find("landmarks 1 and 2 coincide"), std::string::npos) << error_of(dup);
  rq::RowMatX3d line(4, 3);
  line << 0, 0, 0, 1, 2, 3, 2, 4, 6, 3, 6, 9.000001;
  EXPECT_NE(error_of(line).find("collinear landmarks"), std::string::npos) << error_of(line);
  EXPECT_NE(error_of(line, rq::PlaneFitMethod::z).find("collinear"), std::string::npos);
  rq::RowMatX3d bad(3, 3);
  bad << 0, 0, 0, 1, 0, 0, 0, INFINITY, 0;
  EXPECT_NE(error_of(bad).find("landmark 2 is not finite"), std::string::npos) << error_of(bad);
  // Survey coordinates: a clean triangle far from the origin is fine.
  rq::RowMatX3d far(3, 3);
  far << 512300, 5401200, 100, 512301, 5401200, 100, 512300, 5401201, 100.5;
  EXPECT_EQ(error_of(far), "no error");
  EXPECT_THROW(rq::plane_fit_method("svd"), std::invalid_argument);
}

}  // namespace
