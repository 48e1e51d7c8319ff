// PointIndex: kNN and radius search equal brute force, for both engines; degenerate inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "reliquary/point_index.h"
#include "test_helpers.h"

namespace {

using rq::PointIndex;
using rq::PointIndexBackend;
using rq::RowMatX3f;

RowMatX3f random_points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  RowMatX3f p(n, 3);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) p(i, d) = u(rng);
  return p;
}

float d2(const RowMatX3f& P, int i, const Eigen::Vector3f& q) {
  const float dx = P(i, 0) - q[0], dy = P(i, 1) - q[1], dz = P(i, 2) - q[2];
  return dx * dx + dy * dy + dz * dz;
}

// Brute-force k nearest: indices sorted by (squared distance, index).
std::vector<int> brute_knn(const RowMatX3f& P, const Eigen::Vector3f& q, int k) {
  std::vector<int> id(P.rows());
  std::iota(id.begin(), id.end(), 0);
  std::partial_sort(id.begin(), id.begin() + k, id.end(), [&](int a, int b) {
    return d2(P, a, q) < d2(P, b, q) || (d2(P, a, q) == d2(P, b, q) && a < b);
  });
  id.resize(k);
  return id;
}

class Engines : public ::testing::TestWithParam<PointIndexBackend> {};

TEST_P(Engines, KnnEqualsBruteForce) {
  const RowMatX3f P = random_points(3000, 1);
  const RowMatX3f Q = random_points(400, 2) * 1.2f;  // some queries outside the cloud
  PointIndex index(P, {GetParam()});
  EXPECT_EQ(index.backend(), GetParam());
  const int k = 12;
  const rq::KnnResult r = index.knn(Q, k);
  ASSERT_EQ(r.indices.rows(), Q.rows());
  ASSERT_EQ(r.indices.cols(), k);
  for (int i = 0; i < Q.rows(); ++i) {
    const Eigen::Vector3f q = Q.row(i).transpose();
    const std::vector<int> want = brute_knn(P, q, k);
    for (int c = 0; c < k; ++c) {
      EXPECT_EQ(r.indices(i, c), want[c]) << "query " << i << " column " << c;
      EXPECT_FLOAT_EQ(r.distances(i, c), std::sqrt(d2(P, want[c], q)));
    }
  }
}

TEST_P(Engines, SingleQueryEqualsBatch) {
  const RowMatX3f P = random_points(5000, 3);
  const RowMatX3f Q = random_points(6000, 4);  // > 4096: the batch reorders queries
  PointIndex index(P, {GetParam()});
  const rq::KnnResult r = index.knn(Q, 5);
  int32_t idx[5];
  float dist[5];
  for (int i = 0; i < Q.rows(); i += 7) {
    ASSERT_EQ(index.knn(Q.row(i).transpose(), 5, idx, dist), 5);
    for (int c = 0; c < 5; ++c) {
      EXPECT_EQ(idx[c], r.indices(i, c));
      EXPECT_EQ(dist[c], r.distances(i, c));
    }
  }
}

TEST_P(Engines, SelfIsFirstNeighbour) {
  const RowMatX3f P = random_points(2000, 5);
  PointIndex index(P, {GetParam()});
  const rq::KnnResult r = index.knn(P, 4);
  for (int i = 0; i < P.rows(); ++i) {
    EXPECT_EQ(r.indices(i, 0), i);
    EXPECT_EQ(r.distances(i, 0), 0.f);
    EXPECT_GT(r.distances(i, 1), 0.f);
  }
}

TEST_P(Engines, RadiusSearchIsExact) {
  const RowMatX3f P = random_points(4000, 6);
  PointIndex index(P, {GetParam()});
  const RowMatX3f Q = random_points(50, 7);
  for (float r : {0.f, 0.05f, 0.2f, 0.5f}) {
    for (int i = 0; i < Q.rows(); ++i) {
      const Eigen::Vector3f q = Q.row(i).transpose();
      std::vector<int> want;
      for (int j = 0; j < P.rows(); ++j)
        if (d2(P, j, q) <= r * r) want.push_back(j);
      const rq::Neighbours nb = index.radius_search(q, r);
      ASSERT_EQ(nb.indices.size(), want.size()) << "r " << r << " query " << i;
      EXPECT_TRUE(std::is_sorted(nb.distances.begin(), nb.distances.end()));
      std::vector<int> got(nb.indices.begin(), nb.indices.end());
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, want);
    }
  }
  // A query on a point with r = 0 finds exactly that point.
  const rq::Neighbours self = index.radius_search(P.row(17).transpose(), 0.f);
  ASSERT_EQ(self.indices.size(), 1u);
  EXPECT_EQ(self.indices[0], 17);
}

TEST_P(Engines, NearestEqualsBruteForce) {
  const RowMatX3f P = random_points(1000, 8);
  const RowMatX3f Q = random_points(300, 9);
  PointIndex index(P, {GetParam()});
  const rq::NearestResult r = index.nearest(Q);
  ASSERT_EQ(r.indices.size(), 300);
  for (int i = 0; i < Q.rows(); ++i) {
    const Eigen::Vector3f q = Q.row(i).transpose();
    EXPECT_EQ(r.indices[i], brute_knn(P, q, 1)[0]);
    EXPECT_FLOAT_EQ(r.distances[i], std::sqrt(d2(P, r.indices[i], q)));
  }
}

TEST_P(Engines, DuplicatePoints) {
  RowMatX3f P = random_points(500, 10);
  for (int i = 0; i < 50; ++i) P.row(100 + i) = P.row(7);  // 51 copies of point 7
  PointIndex index(P, {GetParam()});
  const rq::KnnResult r = index.knn(P.row(7), 60);
  int zeros = 0;
  for (int c = 0; c < 60; ++c) zeros += r.distances(0, c) == 0.f;
  EXPECT_EQ(zeros, 51);
  EXPECT_GT(r.distances(0, 51), 0.f);
  EXPECT_EQ(index.radius_search(P.row(7).transpose(), 0.f).indices.size(), 51u);
}

INSTANTIATE_TEST_SUITE_P(PointIndex, Engines,
                         ::testing::Values(PointIndexBackend::nanoflann, PointIndexBackend::embree),
                         [](const auto& info) {
                           return std::string(info.param == PointIndexBackend::embree ? "embree" : "nanoflann");
                         });

using rq::test::error_of;

TEST(PointIndexErrors, NonFiniteRowsAreNamed) {
  RowMatX3f P = random_points(10, 11);
  P(3, 1) = std::nanf("");
  P(8, 0) = INFINITY;
  EXPECT_EQ(error_of([&] { PointIndex index(P); }),
            "positions: row 3 is not finite (NaN or inf); 2 such rows, drop them first");
  PointIndex ok(random_points(10, 12));
  EXPECT_NE(error_of([&] { ok.knn(P, 2); }).find("queries: row 3"), std::string::npos);
  EXPECT_NE(error_of([&] { ok.radius_search(Eigen::Vector3f(NAN, 0, 0), 1.f); }).find("not finite"), std::string::npos);
}

TEST(PointIndexErrors, BadKAndEmpty) {
  const RowMatX3f P = random_points(10, 13);
  PointIndex index(P);
  EXPECT_EQ(error_of([&] { index.knn(P, 11); }), "k: 11 neighbours asked but the index holds only 10 points");
  EXPECT_EQ(error_of([&] { index.knn(P, 0); }), "k: expected at least 1, got 0");
  EXPECT_NE(error_of([&] { index.radius_search(P.row(0).transpose(), -1.f); }).find("radius"), std::string::npos);
  EXPECT_EQ(index.knn(RowMatX3f(0, 3), 3).indices.rows(), 0);

  PointIndex empty{RowMatX3f(0, 3)};
  EXPECT_EQ(empty.size(), 0);
  EXPECT_TRUE(empty.radius_search(Eigen::Vector3f::Zero(), 1.f).indices.empty());
  EXPECT_EQ(error_of([&] { empty.nearest(P); }), "nearest: the index is empty");
  EXPECT_EQ(empty.nearest(RowMatX3f(0, 3)).indices.size(), 0);
  EXPECT_NE(error_of([&] { empty.knn(P, 1); }).find("holds only 0 points"), std::string::npos);
  PointIndex empty_embree{RowMatX3f(0, 3), {PointIndexBackend::embree}};
  EXPECT_TRUE(empty_embree.radius_search(Eigen::Vector3f::Zero(), 1.f).indices.empty());
}

TEST(PointIndexErrors, ProgressCanCancel) {
  const RowMatX3f P = random_points(70000, 14);
  PointIndex index(P);
  std::vector<float> seen;
  index.knn(P, 2, [&](float f) { seen.push_back(f); return true; });
  ASSERT_FALSE(seen.empty());
  EXPECT_FLOAT_EQ(seen.back(), 1.f);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_THROW(index.knn(P, 2, [](float) { return false; }), rq::Cancelled);
}

}  // namespace
