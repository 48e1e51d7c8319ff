// Known answers for pca_frame: a rotated box returns its axes; upright mode keeps z.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "reliquary/pca_frame.h"

namespace {

// Uniform points in a box with half-extents (4, 2, 1), rotated by R and moved to t.
rq::RowMatX3f box(const Eigen::Matrix3d& R, const Eigen::Vector3d& t, int n = 20000) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  rq::RowMatX3f P(n, 3);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p(4 * u(rng), 2 * u(rng), 1 * u(rng));
    P.row(i) = (R * p + t).cast<float>().transpose();
  }
  return P;
}

TEST(PcaFrame, RotatedBoxReturnsItsAxes) {
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  const Eigen::Vector3d t(10, -5, 3);
  const rq::PcaFrame f = rq::pca_frame(box(R, t));
  EXPECT_LT((f.center - t).norm(), 0.05);
  for (int a = 0; a < 3; ++a)  // row a of the frame is column a of R, up to sign
    EXPECT_GT(std::fabs(f.rotation.row(a).dot(R.col(a).transpose())), 0.999) << "axis " << a;
  EXPECT_NEAR(f.rotation.determinant(), 1.0, 1e-12);
  EXPECT_LT((f.rotation * f.rotation.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  // Uniform on [-h, h]: variance h^2 / 3.
  EXPECT_NEAR(f.eigenvalues[0], 16.0 / 3, 0.2);
  EXPECT_NEAR(f.eigenvalues[1], 4.0 / 3, 0.05);
  EXPECT_NEAR(f.eigenvalues[2], 1.0 / 3, 0.02);
  // Sign convention: each of x, y has its largest-magnitude component positive.
  for (int a = 0; a < 2; ++a) {
    Eigen::Index k;
    f.rotation.row(a).cwiseAbs().maxCoeff(&k);
    EXPECT_GT(f.rotation(a, k), 0);
  }
  // matrix maps p to rotation * (p - center).
  const Eigen::Vector3d p(1, 2, 3);
  const Eigen::Vector4d h = f.matrix * Eigen::Vector4d(1, 2, 3, 1);
  EXPECT_LT((h.head<3>() - f.rotation * (p - f.center)).norm(), 1e-9);
}

TEST(PcaFrame, UprightKeepsZ) {
  // Rotated about z by 0.4 and slightly tilted data: upright still keeps z exactly.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  rq::PcaFrameOptions o;
  o.upright = true;
  const rq::PcaFrame f = rq::pca_frame(box(R, Eigen::Vector3d(1, 1, 1)), o);
  EXPECT_EQ(f.rotation.row(2), Eigen::RowVector3d(0, 0, 1));
  EXPECT_DOUBLE_EQ(f.rotation(0, 2), 0.0);
  EXPECT_GT(std::fabs(f.rotation.row(0).dot(R.col(0).transpose())), 0.999);
  EXPECT_NEAR(f.rotation.determinant(), 1.0, 1e-12);
  // A box whose long axis is vertical: full PCA makes it x, upright mode does not.
  const Eigen::Matrix3d stand = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const rq::RowMatX3f tall = box(stand, Eigen::Vector3d::Zero());
  EXPECT_GT(std::fabs(rq::pca_frame(tall).rotation(0, 2)), 0.999);
  const rq::PcaFrame up = rq::pca_frame(tall, o);
  EXPECT_EQ(up.rotation.row(2), Eigen::RowVector3d(0, 0, 1));
  EXPECT_NEAR(up.eigenvalues[2], 16.0 / 3, 0.2);  // variance along z, reported as is
}

TEST(PcaFrame, LargeOffsetStaysAccurate) {
  // Double accumulation about the mean: a thin slab 1000 m away keeps its normal.
  const rq::PcaFrame f = rq::pca_frame(box(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1000, 1000, 0)));
  EXPECT_GT(std::fabs(f.rotation(2, 2)), 0.999);
}

TEST(PcaFrame, RejectsEmptyAndNonFinite) {
  EXPECT_THROW(rq::pca_frame(rq::RowMatX3f(0, 3)), std::invalid_argument);
  rq::RowMatX3f P = rq::RowMatX3f::Zero(10, 3);
  P(4, 1) = NAN;
  try {
    rq::pca_frame(P);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("point 4"), std::string::npos) << e.what();
  }
  // A single point is degenerate but valid.
  const rq::PcaFrame one = rq::pca_frame(rq::RowMatX3f::Ones(1, 3));
  EXPECT_NEAR(one.rotation.determinant(), 1.0, 1e-12);
}

TEST(PcaFrame, ProgressCancels) {
  rq::PcaFrameOptions o;
  int calls = 0;
  EXPECT_THROW(rq::pca_frame(box(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 100), o,
                             [&](float) { return ++calls < 2; }),
               rq::Cancelled);
}

}  // namespace
