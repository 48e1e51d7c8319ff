// Simplification: reaches the target on a closed surface, stays close to it, keeps input
// vertices (so colours carry over), keeps an open boundary, rejects bad input.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "reliquary/mesh_simplify.h"

namespace {

using rq::RowMatX3f;
using rq::RowMatX3i;

// a UV sphere of radius 1 (rings x segments), or its upper half (an open cap) when half
void sphere(int rings, int segments, bool half, RowMatX3f& V, RowMatX3i& F) {
  const int last_ring = half ? rings / 2 : rings;
  V.resize((last_ring - 1) * segments + (half ? segments : 0) + 2, 3);
  int n = 0;
  V.row(n++) << 0, 0, 1;
  for (int r = 1; r < last_ring + (half ? 1 : 0); ++r) {
    const double t = M_PI * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double p = 2 * M_PI * s / segments;
      V.row(n++) << std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t);
    }
  }
  if (!half) V.row(n++) << 0, 0, -1;
  V.conservativeResize(n, 3);
  std::vector<std::array<int, 3>> f;
  auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) f.push_back({0, ring(1, s), ring(1, s + 1)});
  const int bands = half ? rings / 2 : rings - 1;
  for (int r = 1; r < bands; ++r)
    for (int s = 0; s < segments; ++s) {
      f.push_back({ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
      f.push_back({ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
    }
  if (!half)
    for (int s = 0; s < segments; ++s) f.push_back({ring(rings - 1, s), n - 1, ring(rings - 1, s + 1)});
  F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i) F.row(static_cast<Eigen::Index>(i)) << f[i][0], f[i][1], f[i][2];
}

// triangles per undirected edge (smaller index first)
std::map<std::pair<int, int>, int> edge_counts(const RowMatX3i& F) {
  std::map<std::pair<int, int>, int> count;
  for (Eigen::Index i = 0; i < F.rows(); ++i)
    for (int j = 0; j < 3; ++j) {
      int a = F(i, j), b = F(i, (j + 1) % 3);
      ++count[{std::min(a, b), std::max(a, b)}];
    }
  return count;
}

// edges with one triangle (over = false) or with three or more (over = true)
int edges_with(const RowMatX3i& F, bool over) {
  int n = 0;
  for (auto& [e, c] : edge_counts(F)) n += over ? c > 2 : c == 1;
  return n;
}
int boundary_edges(const RowMatX3i& F) { return edges_with(F, false); }
int nonmanifold_edges(const RowMatX3i& F) { return edges_with(F, true); }

// simplify_mesh to target_faces, with an error limit when max_error > 0.
rq::SimplifyResult simplify(const RowMatX3f& V, const RowMatX3i& F, int64_t target_faces, double max_error = 0.0) {
  rq::SimplifyOptions o;
  o.target_faces = target_faces;
  o.max_error = max_error;
  return rq::simplify_mesh(V, F, o);
}

TEST(MeshSimplify, ReachesTheTargetAndStaysOnTheSphere) {
  RowMatX3f V;
  RowMatX3i F;
  sphere(200, 400, false, V, F);  // ~160 k triangles
  const rq::SimplifyResult r = simplify(V, F, 8000);
  EXPECT_TRUE(r.reached_target);
  EXPECT_LE(r.faces.rows(), 8000);
  EXPECT_GT(r.faces.rows(), 7000);
  // closed but for the few triangles dropped where a collapse left an edge with three
  EXPECT_EQ(nonmanifold_edges(r.faces), 0);
  EXPECT_LT(r.nonmanifold_faces_dropped, 80);  // under 1 % of the triangles
  EXPECT_LE(boundary_edges(r.faces), 3 * r.nonmanifold_faces_dropped);
  ASSERT_EQ(r.vertex_map.size(), r.vertices.rows());
  for (Eigen::Index k = 0; k < r.vertices.rows(); ++k) {
    EXPECT_EQ(r.vertices.row(k), V.row(r.vertex_map(k)));  // input vertices, not moved
    EXPECT_NEAR(r.vertices.row(k).norm(), 1.0f, 1e-5);
  }
  // the triangles' centres stay near the surface (a 8 k-triangle sphere's chord sag is ~1e-3)
  double worst = 0;
  for (Eigen::Index i = 0; i < r.faces.rows(); ++i) {
    const Eigen::Vector3f c = (r.vertices.row(r.faces(i, 0)) + r.vertices.row(r.faces(i, 1)) +
                               r.vertices.row(r.faces(i, 2))) / 3.0f;
    worst = std::max(worst, 1.0 - c.norm());
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(r.error, 0.0);
  EXPECT_LT(r.error, 0.01);
}

TEST(MeshSimplify, TheErrorLimitScalesWithTheMesh) {
  RowMatX3f V;
  RowMatX3i F;
  sphere(100, 200, false, V, F);
  const rq::SimplifyResult a = simplify(V, F, 100, 1e-3);
  const RowMatX3f V100 = 100.0f * V;
  const rq::SimplifyResult b = simplify(V100, F, 100, 0.1);  // the same limit on a sphere 100 times larger
  EXPECT_NEAR(static_cast<double>(b.faces.rows()), static_cast<double>(a.faces.rows()), 0.02 * a.faces.rows());
  EXPECT_NEAR(b.error, 100 * a.error, 2 * a.error);
}

TEST(MeshSimplify, FoldsAndStackedTrianglesAreDropped) {
  // a "book": four triangles on the edge 0-1, and the first repeated with the other orientation
  RowMatX3f V(6, 3);
  V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1, 0.5, 0, -1;
  RowMatX3i F(5, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4, 1, 0, 5, 1, 0, 2;
  const rq::SimplifyResult r = simplify(V, F, 100);  // no collapse: only the clean-up acts
  EXPECT_EQ(nonmanifold_edges(r.faces), 0);
  EXPECT_EQ(r.faces.rows(), 2);  // two pages remain, of opposite orientation along 0-1
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index i = 0; i < r.faces.rows(); ++i)
    for (int j = 0; j < 3; ++j) {
      const std::pair<int, int> e{r.faces(i, j), r.faces(i, (j + 1) % 3)};
      EXPECT_EQ(++directed[e], 1);
    }
}

TEST(MeshSimplify, MaxErrorStopsEarly) {
  RowMatX3f V;
  RowMatX3i F;
  sphere(100, 200, false, V, F);
  const rq::SimplifyResult r = simplify(V, F, 100, 1e-4);  // far tighter than 100 triangles allow
  EXPECT_FALSE(r.reached_target);
  EXPECT_GT(r.faces.rows(), 100);
  EXPECT_LE(r.error, 1e-4 * 1.01);
}

TEST(MeshSimplify, AnOpenCapKeepsItsRim) {
  RowMatX3f V;
  RowMatX3i F;
  sphere(200, 400, true, V, F);  // upper hemisphere: a rim of 400 edges at z = 0
  ASSERT_EQ(boundary_edges(F), 400);
  rq::SimplifyOptions o;
  o.target_faces = 4000;
  rq::SimplifyResult r = rq::simplify_mesh(V, F, o);
  EXPECT_GT(boundary_edges(r.faces), 0);
  EXPECT_EQ(nonmanifold_edges(r.faces), 0);
  // the rim slid along itself: the boundary edges that remain from the rim lie at z = 0, and
  // every rim vertex kept is still on the rim
  int rim = 0;
  for (auto& [e, c] : edge_counts(r.faces))
    if (c == 1 && std::abs(r.vertices(e.first, 2)) < 1e-6 && std::abs(r.vertices(e.second, 2)) < 1e-6) ++rim;
  EXPECT_GT(rim, 20);
  for (Eigen::Index k = 0; k < r.vertices.rows(); ++k)
    if (std::abs(V(r.vertex_map(k), 2)) < 1e-6) EXPECT_NEAR(r.vertices.row(k).head<2>().norm(), 1.0f, 1e-5);
  o.lock_border = true;
  r = rq::simplify_mesh(V, F, o);
  EXPECT_EQ(boundary_edges(r.faces), 400);  // every rim vertex kept
}

TEST(MeshSimplify, BadInputIsAnError) {
  RowMatX3f V;
  RowMatX3i F;
  sphere(10, 20, false, V, F);
  rq::SimplifyOptions o;
  EXPECT_THROW(rq::simplify_mesh(RowMatX3f(0, 3), RowMatX3i(0, 3), o), std::invalid_argument);
  o.target_faces = 0;
  EXPECT_THROW(rq::simplify_mesh(V, F, o), std::invalid_argument);
  o = {};
  o.max_error = -1;
  EXPECT_THROW(rq::simplify_mesh(V, F, o), std::invalid_argument);
  o = {};
  RowMatX3i bad = F;
  bad(3, 1) = static_cast<int>(V.rows());
  EXPECT_THROW(rq::simplify_mesh(V, bad, o), std::invalid_argument);
  RowMatX3f nan = V;
  nan(2, 0) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(rq::simplify_mesh(nan, F, o), std::invalid_argument);
  // a target above the mesh's size returns the mesh
  o.target_faces = 1000000;
  EXPECT_EQ(rq::simplify_mesh(V, F, o).faces.rows(), F.rows());
}

}  // namespace
