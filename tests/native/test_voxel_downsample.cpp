// Known answers for voxel_downsample: one output per occupied voxel, exact centroids, averages.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <tuple>

#include "reliquary/voxel_downsample.h"

namespace {

TEST(VoxelDownsample, CountsAndCentroidsMatchBruteForce) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-3.f, 7.f);
  const int n = 50000;
  rq::RowMatX3f P(n, 3);
  rq::RowMatX3u8 C(n, 3);
  rq::VecXf I(n);
  for (int i = 0; i < n; ++i) {
    P.row(i) << u(rng), u(rng), 0.1f * u(rng);
    C.row(i) << uint8_t(i % 256), uint8_t(7), uint8_t(200);
    I[i] = float(i % 10);
  }
  const double h = 0.5;
  std::map<std::tuple<long, long, long>, std::pair<Eigen::Vector3d, int>> voxels;
  for (int i = 0; i < n; ++i) {
    auto key = std::make_tuple(long(std::floor(P(i, 2) / h)), long(std::floor(P(i, 1) / h)),
                               long(std::floor(P(i, 0) / h)));  // z-major order, as the output
    auto it = voxels.find(key);
    if (it == voxels.end()) it = voxels.emplace(key, std::make_pair(Eigen::Vector3d::Zero().eval(), 0)).first;
    auto& v = it->second;
    v.first += P.row(i).transpose().cast<double>();
    ++v.second;
  }
  rq::VoxelDownsampleOptions o;
  o.voxel_size = h;
  const rq::VoxelDownsampleResult r = rq::voxel_downsample(P, C, I, rq::RowMatX3f(), o);
  ASSERT_EQ(r.positions.rows(), Eigen::Index(voxels.size()));
  EXPECT_EQ(r.colors.rows(), r.positions.rows());
  EXPECT_EQ(r.intensity.size(), r.positions.rows());
  EXPECT_EQ(r.normals.rows(), 0);
  Eigen::Index v = 0;
  for (const auto& [key, acc] : voxels) {
    const Eigen::Vector3d want = acc.first / acc.second;
    EXPECT_LT((r.positions.row(v).transpose().cast<double>() - want).norm(), 1e-5) << v;
    EXPECT_EQ(r.colors(v, 1), 7);
    EXPECT_EQ(r.colors(v, 2), 200);
    ++v;
  }
}

TEST(VoxelDownsample, AveragesAttributesAndRenormalisesNormals) {
  rq::RowMatX3f P(4, 3);
  P << 0.1f, 0.1f, 0.1f, 0.3f, 0.3f, 0.3f,  // voxel (0,0,0)
      1.5f, 0.5f, 0.5f, 1.6f, 0.5f, 0.5f;   // voxel (1,0,0)
  rq::RowMatX3u8 C(4, 3);
  C << 0, 0, 0, 255, 100, 1, 10, 10, 10, 20, 20, 20;
  rq::VecXf I(4);
  I << 1, 2, 3, 5;
  rq::RowMatX3f N(4, 3);
  N << 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1;  // the second voxel's normals cancel
  rq::VoxelDownsampleOptions o;
  o.voxel_size = 1.0;
  const auto r = rq::voxel_downsample(P, C, I, N, o);
  ASSERT_EQ(r.positions.rows(), 2);
  EXPECT_NEAR(r.positions(0, 0), 0.2f, 1e-6);
  EXPECT_NEAR(r.positions(1, 0), 1.55f, 1e-6);
  EXPECT_EQ(int(r.colors(0, 0)), 128);  // 127.5 rounds up
  EXPECT_EQ(int(r.colors(0, 1)), 50);
  EXPECT_EQ(int(r.colors(1, 0)), 15);
  EXPECT_FLOAT_EQ(r.intensity[0], 1.5f);
  EXPECT_FLOAT_EQ(r.intensity[1], 4.f);
  EXPECT_NEAR(r.normals(0, 0), std::sqrt(0.5f), 1e-6);
  EXPECT_NEAR(r.normals(0, 1), std::sqrt(0.5f), 1e-6);
  EXPECT_EQ(r.normals.row(1).norm(), 0.f);
}

TEST(VoxelDownsample, DeterministicAndNegativeCoordinates) {
  rq::RowMatX3f P(3, 3);
  P << -0.5f, -0.5f, -0.5f, 0.5f, 0.5f, 0.5f, -0.4f, -0.6f, -0.1f;
  rq::VoxelDownsampleOptions o;
  o.voxel_size = 1.0;
  const auto r = rq::voxel_downsample(P, o);
  ASSERT_EQ(r.positions.rows(), 2);
  EXPECT_NEAR(r.positions(0, 0), -0.45f, 1e-6);  // voxel (-1,-1,-1) first
  EXPECT_NEAR(r.positions(1, 0), 0.5f, 1e-6);
}

TEST(VoxelDownsample, RejectsAbsurdParameters) {
  rq::RowMatX3f P(2, 3);
  P << 0, 0, 0, 1000, 1000, 1000;
  rq::VoxelDownsampleOptions o;
  for (double bad : {0.0, -1.0, double(NAN)}) {
    o.voxel_size = bad;
    EXPECT_THROW(rq::voxel_downsample(P, o), std::invalid_argument) << bad;
  }
  o.voxel_size = 1e-15;  // (10^18)^3 cells
  try {
    rq::voxel_downsample(P, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("too small"), std::string::npos) << e.what();
  }
  o.voxel_size = 0.1;
  EXPECT_THROW(rq::voxel_downsample(P, rq::RowMatX3u8(3, 3), rq::VecXf(), rq::RowMatX3f(), o), std::invalid_argument);
  EXPECT_EQ(rq::voxel_downsample(rq::RowMatX3f(0, 3), o).positions.rows(), 0);
}

}  // namespace
