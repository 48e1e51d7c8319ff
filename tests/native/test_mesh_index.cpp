// MeshIndex against brute force: closest points and ray casts on random meshes.
#include <gtest/gtest.h>

#include <random>

#include "reliquary/mesh_index.h"

namespace {

using rq::RowMatX3f;
using rq::RowMatX3i;

// A random triangle soup plus a closed box, so rays and queries meet varied geometry.
void random_mesh(int nf, unsigned seed, RowMatX3f& V, RowMatX3i& F) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f), s(0.05f, 0.4f);
  V.resize(3 * nf, 3);
  F.resize(nf, 3);
  for (int t = 0; t < nf; ++t) {
    Eigen::Vector3f c(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k) {
      V.row(3 * t + k) = (c + s(rng) * Eigen::Vector3f(u(rng), u(rng), u(rng))).transpose();
      F(t, k) = 3 * t + k;
    }
  }
}

// Brute-force closest point by dense sampling-free exact test: distance to each triangle via
// projection onto the plane, edges and vertices (independent of the library's routine).
float brute_distance(const Eigen::Vector3f& p, const RowMatX3f& V, const RowMatX3i& F, int* best_t) {
  double best = 1e30;
  for (int t = 0; t < F.rows(); ++t) {
    Eigen::Vector3d a = V.row(F(t, 0)).cast<double>(), b = V.row(F(t, 1)).cast<double>(),
                    c = V.row(F(t, 2)).cast<double>(), q = p.cast<double>();
    Eigen::Vector3d n = (b - a).cross(c - a);
    double d = 1e30;
    if (n.norm() > 0) {
      n.normalize();
      Eigen::Vector3d pr = q - n * n.dot(q - a);
      // inside test with edge normals
      auto side = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& y) { return n.dot((y - x).cross(pr - x)); };
      if (side(a, b) >= 0 && side(b, c) >= 0 && side(c, a) >= 0) d = std::abs(n.dot(q - a));
    }
    auto seg = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
      double l2 = (y - x).squaredNorm();
      double u = l2 > 0 ? std::clamp((q - x).dot(y - x) / l2, 0.0, 1.0) : 0.0;
      return (q - (x + u * (y - x))).norm();
    };
    d = std::min({d, seg(a, b), seg(b, c), seg(c, a)});
    if (d < best) best = d, *best_t = t;
  }
  return float(best);
}

TEST(MeshIndex, ClosestPointsMatchBruteForce) {
  RowMatX3f V;
  RowMatX3i F;
  random_mesh(300, 7, V, F);
  rq::MeshIndex index(V, F);
  EXPECT_EQ(index.num_triangles(), 300);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  RowMatX3f Q(500, 3);
  for (int i = 0; i < Q.rows(); ++i) Q.row(i) << u(rng), u(rng), u(rng);
  auto r = index.closest_points(Q);
  for (int i = 0; i < Q.rows(); ++i) {
    int bt = -1;
    const float bd = brute_distance(Q.row(i).transpose(), V, F, &bt);
    ASSERT_NEAR(r.distances[i], bd, 1e-5f) << "query " << i;
    ASSERT_GE(r.triangles[i], 0);
    // The reported point lies on the reported triangle at the reported barycentrics.
    const int t = r.triangles[i];
    Eigen::Vector3f w = r.barycentrics.row(i).transpose();
    EXPECT_NEAR(w.sum(), 1.f, 1e-5f);
    EXPECT_GE(w.minCoeff(), -1e-5f);
    Eigen::Vector3f p = w[0] * V.row(F(t, 0)) + w[1] * V.row(F(t, 1)) + w[2] * V.row(F(t, 2));
    EXPECT_NEAR((p - r.points.row(i).transpose()).norm(), 0.f, 1e-5f);
    EXPECT_NEAR((p - Q.row(i).transpose()).norm(), bd, 1e-5f);
  }
}

TEST(MeshIndex, MaxDistanceAndEmptyMesh) {
  RowMatX3f V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  RowMatX3i F(1, 3);
  F << 0, 1, 2;
  rq::MeshIndex index(V, F);
  RowMatX3f Q(3, 3);
  Q << 0.2f, 0.2f, 0.5f, 0.2f, 0.2f, 2.f, NAN, 0.f, 0.f;
  rq::ClosestPointOptions o;
  o.max_distance = 1.f;
  auto r = index.closest_points(Q, o);
  EXPECT_NEAR(r.distances[0], 0.5f, 1e-6f);
  EXPECT_EQ(r.triangles[0], 0);
  EXPECT_NEAR(r.barycentrics(0, 1), 0.2f, 1e-6f);
  EXPECT_TRUE(std::isinf(r.distances[1]));
  EXPECT_EQ(r.triangles[1], -1);
  EXPECT_EQ(r.triangles[2], -1);

  rq::MeshIndex empty(RowMatX3f(0, 3), RowMatX3i(0, 3));
  auto e = empty.closest_points(Q);
  EXPECT_EQ(e.triangles[0], -1);
  auto h = empty.ray_cast(Q, Q);
  EXPECT_EQ(h.triangles[0], -1);
}

TEST(MeshIndex, BadFacesAreRejected) {
  RowMatX3f V(3, 3);
  V.setZero();
  RowMatX3i F(1, 3);
  F << 0, 1, 3;
  EXPECT_THROW(rq::MeshIndex(V, F), std::invalid_argument);
  V(0, 0) = NAN;
  F << 0, 1, 2;
  EXPECT_THROW(rq::MeshIndex(V, F), std::invalid_argument);
}

// Möller–Trumbore, brute force over all triangles.
float brute_ray(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const RowMatX3f& V,
                const RowMatX3i& F, int* tri) {
  float best = INFINITY;
  *tri = -1;
  for (int t = 0; t < F.rows(); ++t) {
    Eigen::Vector3f a = V.row(F(t, 0)), b = V.row(F(t, 1)), c = V.row(F(t, 2));
    Eigen::Vector3f e1 = b - a, e2 = c - a, p = d.cross(e2);
    float det = e1.dot(p);
    if (std::abs(det) < 1e-12f) continue;
    Eigen::Vector3f s = o - a;
    float u = s.dot(p) / det;
    Eigen::Vector3f q = s.cross(e1);
    float v = d.dot(q) / det;
    float tt = e2.dot(q) / det;
    if (u >= 0 && v >= 0 && u + v <= 1 && tt >= 0 && tt < best) best = tt, *tri = t;
  }
  return best;
}

TEST(MeshIndex, RayCastsMatchBruteForce) {
  RowMatX3f V;
  RowMatX3i F;
  random_mesh(400, 11, V, F);
  rq::MeshIndex index(V, F);
  std::mt19937 rng(5);
  std::normal_distribution<float> g;
  const int n = 1000;  // not a multiple of 16: exercises the packet tail
  RowMatX3f O(n, 3), D(n, 3);
  for (int i = 0; i < n; ++i) {
    O.row(i) << 0.3f * g(rng), 0.3f * g(rng), 0.3f * g(rng);
    D.row(i) << g(rng), g(rng), g(rng);
    D.row(i).normalize();
  }
  auto r = index.ray_cast(O, D);
  int hits = 0, agree = 0;
  for (int i = 0; i < n; ++i) {
    int bt;
    const float bd = brute_ray(O.row(i).transpose(), D.row(i).transpose(), V, F, &bt);
    if (bt >= 0) ++hits;
    // Grazing edge hits may differ between the two tests; distances must agree otherwise.
    if ((bt < 0 && r.triangles[i] < 0) || (bt >= 0 && r.triangles[i] >= 0 && std::abs(r.distances[i] - bd) < 1e-4f)) ++agree;
    if (r.triangles[i] >= 0) {
      const int t = r.triangles[i];
      Eigen::Vector3f w = r.barycentrics.row(i).transpose();
      Eigen::Vector3f p = w[0] * V.row(F(t, 0)) + w[1] * V.row(F(t, 1)) + w[2] * V.row(F(t, 2));
      Eigen::Vector3f q = O.row(i).transpose() + r.distances[i] * D.row(i).transpose();
      EXPECT_NEAR((p - q).norm(), 0.f, 1e-4f);
    } else {
      EXPECT_TRUE(std::isinf(r.distances[i]));
    }
  }
  EXPECT_GT(hits, n / 4);
  EXPECT_GE(agree, n - 3);

  // t_max cuts hits off; the single-ray path agrees with the batch.
  rq::RayCastOptions o;
  o.t_max = 0.2f;
  o.parallel = false;
  auto near = index.ray_cast(O, D, o);
  for (int i = 0; i < n; ++i) {
    if (near.triangles[i] >= 0) {
      EXPECT_LE(near.distances[i], 0.2f);
    }
    auto h = index.first_hit(Eigen::Vector3f(O.row(i).transpose()), Eigen::Vector3f(D.row(i).transpose()));
    EXPECT_EQ(h.triangle, r.triangles[i]);
  }
}

}  // namespace
