// Poisson-disk sampling: exact minimum distance, maximal coverage, determinism, target count.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reliquary/poisson_disk.h"

namespace {

// Points on a unit sphere (a surface, like a scan) plus a dense cluster (duplicates included).
rq::RowMatX3f cloud(int n) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0, 1);
  rq::RowMatX3f P(n, 3);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p(g(rng), g(rng), g(rng));
    P.row(i) = (i % 50 == 0 ? Eigen::Vector3d(0.01 * p) : Eigen::Vector3d(p.normalized())).cast<float>().transpose();
  }
  P.row(1) = P.row(0);
  return P;
}

double dist2(const rq::RowMatX3f& P, int64_t a, int64_t b) {
  const double dx = double(P(a, 0)) - P(b, 0), dy = double(P(a, 1)) - P(b, 1), dz = double(P(a, 2)) - P(b, 2);
  return dx * dx + dy * dy + dz * dz;
}

void check_poisson(const rq::RowMatX3f& P, const std::vector<int64_t>& s, double r) {
  ASSERT_FALSE(s.empty());
  for (size_t i = 1; i < s.size(); ++i) ASSERT_LT(s[i - 1], s[i]);  // ascending, unique
  double min2 = INFINITY;
  for (size_t i = 0; i < s.size(); ++i)
    for (size_t j = i + 1; j < s.size(); ++j) min2 = std::min(min2, dist2(P, s[i], s[j]));
  EXPECT_GE(min2, r * r) << "two samples closer than r";
  for (Eigen::Index p = 0; p < P.rows(); ++p) {  // maximal: every point within r of a sample
    bool covered = false;
    for (int64_t q : s)
      if (dist2(P, p, q) < r * r) {
        covered = true;
        break;
      }
    ASSERT_TRUE(covered) << "point " << p << " is farther than r from every sample";
  }
}

TEST(PoissonDisk, MinimumDistanceAndMaximalCoverage) {
  const rq::RowMatX3f P = cloud(6000);
  for (double r : {0.05, 0.2, 0.7}) {
    rq::PoissonDiskOptions o;
    o.radius = r;
    const auto res = rq::poisson_disk_sample(P, o);
    check_poisson(P, res.indices, r);
    EXPECT_EQ(res.radius, r);
  }
}

TEST(PoissonDisk, DeterministicForSeedAndSeedMatters) {
  const rq::RowMatX3f P = cloud(5000);
  rq::PoissonDiskOptions o;
  o.radius = 0.1;
  o.seed = 42;
  const auto a = rq::poisson_disk_sample(P, o).indices;
  const auto b = rq::poisson_disk_sample(P, o).indices;
  EXPECT_EQ(a, b);
  o.seed = 43;
  EXPECT_NE(rq::poisson_disk_sample(P, o).indices, a);
}

TEST(PoissonDisk, TargetCountWithinTolerance) {
  const rq::RowMatX3f P = cloud(20000);
  for (int64_t target : {int64_t(50), int64_t(500), int64_t(3000)}) {
    rq::PoissonDiskOptions o;
    o.target_count = target;
    const auto res = rq::poisson_disk_sample(P, o);
    EXPECT_NEAR(double(res.indices.size()), double(target), 0.03 * target) << "target " << target;
    EXPECT_GT(res.radius, 0);
    EXPECT_LE(res.iterations, o.max_iterations);
  }
  rq::PoissonDiskOptions all;
  all.target_count = P.rows();
  EXPECT_EQ(int64_t(rq::poisson_disk_sample(P, all).indices.size()), P.rows());
}

TEST(PoissonDisk, RejectsAbsurdParameters) {
  const rq::RowMatX3f P = cloud(100);
  auto throws = [&](double r, int64_t k) {
    rq::PoissonDiskOptions o;
    o.radius = r;
    o.target_count = k;
    EXPECT_THROW(rq::poisson_disk_sample(P, o), std::invalid_argument) << r << " " << k;
  };
  throws(0, 0);
  throws(-1, 0);
  throws(0.1, 10);
  throws(0, -5);
  throws(0, 101);
  throws(1e-20, 0);  // grid overflow
  rq::PoissonDiskOptions o;
  o.radius = 0.1;
  EXPECT_THROW(rq::poisson_disk_sample(rq::RowMatX3f(0, 3), o), std::invalid_argument);
}

TEST(PoissonDisk, ProgressAndCancel) {
  const rq::RowMatX3f P = cloud(100000);
  rq::PoissonDiskOptions o;
  o.radius = 0.001;
  float last = -1;
  bool monotone = true;
  rq::poisson_disk_sample(P, o, [&](float f) {
    monotone = monotone && f >= last;
    last = f;
    return true;
  });
  EXPECT_TRUE(monotone);
  EXPECT_EQ(last, 1.f);
  EXPECT_THROW(rq::poisson_disk_sample(P, o, [](float f) { return f < 0.3f; }), rq::Cancelled);
}

}  // namespace
