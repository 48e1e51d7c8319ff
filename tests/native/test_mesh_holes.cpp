// Hole listing on meshes with known holes; Liepa closing of a sphere with a hole.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "../../native/src/detail/sphere_mesh.h"
#include "reliquary/evaluate.h"
#include "reliquary/mesh_holes.h"

namespace {

using rq::RowMatX3f;
using rq::RowMatX3i;

// n by n cells of size h in z = 0, minus the cells listed in `removed` (i, j).
void grid_with_holes(int n, float h, const std::set<std::pair<int, int>>& removed, RowMatX3f& V, RowMatX3i& F) {
  V.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) V.row(j * (n + 1) + i) << i * h, j * h, 0.f;
  std::vector<std::array<int, 3>> t;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (removed.count({i, j})) continue;
      int a = j * (n + 1) + i;
      t.push_back({a, a + 1, a + n + 2});
      t.push_back({a, a + n + 2, a + n + 1});
    }
  F.resize(t.size(), 3);
  for (size_t k = 0; k < t.size(); ++k) F.row(k) << t[k][0], t[k][1], t[k][2];
}

std::set<std::pair<int, int>> block(int i0, int j0, int k) {
  std::set<std::pair<int, int>> s;
  for (int j = j0; j < j0 + k; ++j)
    for (int i = i0; i < i0 + k; ++i) s.insert({i, j});
  return s;
}

TEST(MeshHoles, ListsKnownHoles) {
  auto removed = block(2, 2, 2);
  auto big = block(10, 8, 8);
  removed.insert(big.begin(), big.end());
  RowMatX3f V;
  RowMatX3i F;
  grid_with_holes(20, 0.1f, removed, V, F);
  auto holes = rq::find_holes(V, F);
  ASSERT_EQ(holes.size(), 3u);
  // sorted by perimeter: outline (80 edges, 8 m), the 8x8 hole (32 edges), the 2x2 hole (8)
  EXPECT_EQ(holes[0].kind, rq::HoleClass::outer);
  EXPECT_EQ(holes[0].edges, 80);
  EXPECT_NEAR(holes[0].perimeter, 8.0, 1e-5);
  EXPECT_EQ(holes[1].edges, 32);
  EXPECT_NEAR(holes[1].perimeter, 3.2, 1e-5);
  EXPECT_NEAR(holes[1].area, 0.64, 1e-5);
  EXPECT_NEAR(holes[1].planarity, 0.0, 1e-6);
  EXPECT_NEAR(std::abs(holes[1].normal.z()), 1.0, 1e-9);
  EXPECT_EQ(holes[1].kind, rq::HoleClass::small);  // 32 <= 60 edges
  EXPECT_EQ(holes[2].edges, 8);
  EXPECT_NEAR(holes[2].area, 0.04, 1e-6);
  rq::HoleOptions o;
  o.max_small_edges = 16;
  holes = rq::find_holes(V, F, o);
  EXPECT_EQ(holes[1].kind, rq::HoleClass::planar);
  EXPECT_EQ(holes[2].kind, rq::HoleClass::small);
}

TEST(MeshHoles, CurvedLoopIsCurved) {
  // a hemisphere-like bump: lift the vertices of a grid around a hole
  RowMatX3f V;
  RowMatX3i F;
  grid_with_holes(20, 0.1f, block(6, 6, 8), V, F);
  for (Eigen::Index i = 0; i < V.rows(); ++i) V(i, 2) = 0.5f * std::sin(3.f * V(i, 0)) * std::sin(2.f * V(i, 1));
  rq::HoleOptions o;
  o.max_small_edges = 16;
  auto holes = rq::find_holes(V, F, o);
  ASSERT_EQ(holes.size(), 2u);
  EXPECT_EQ(holes[1].kind, rq::HoleClass::curved);
}

// An icosphere of radius 1.
void icosphere(int levels, RowMatX3f& V, RowMatX3i& F) {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> f;
  rq::detail::icosahedron(v, f);
  rq::detail::subdivide_sphere(v, f, levels);
  V.resize(v.size(), 3);
  for (size_t i = 0; i < v.size(); ++i) V.row(i) = v[i].cast<float>().transpose();
  F.resize(f.size(), 3);
  for (size_t k = 0; k < f.size(); ++k) F.row(k) << f[k][0], f[k][1], f[k][2];
}

TEST(MeshHoles, LiepaClosesSphereHoleManifold) {
  RowMatX3f V;
  RowMatX3i F;
  icosphere(3, V, F);
  std::vector<std::array<int, 3>> kept;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    float z = (V(F(f, 0), 2) + V(F(f, 1), 2) + V(F(f, 2), 2)) / 3;
    if (z < 0.85f) kept.push_back({F(f, 0), F(f, 1), F(f, 2)});
  }
  RowMatX3i H(kept.size(), 3);
  for (size_t k = 0; k < kept.size(); ++k) H.row(k) << kept[k][0], kept[k][1], kept[k][2];
  auto holes = rq::find_holes(V, H);
  ASSERT_EQ(holes.size(), 1u);
  ASSERT_GT(holes[0].edges, 8);

  rq::CloseHolesResult r = rq::close_holes(V, H);
  EXPECT_EQ(r.closed, 1);
  EXPECT_GT(r.new_vertices, 0);  // refined
  // every undirected edge in exactly two faces, each directed edge once (consistent orientation)
  std::map<std::pair<int, int>, int> directed, undirected;
  for (Eigen::Index f = 0; f < r.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = r.faces(f, k), b = r.faces(f, (k + 1) % 3);
      ASSERT_NE(a, b);
      directed[{a, b}]++;
      undirected[{std::min(a, b), std::max(a, b)}]++;
    }
  for (auto& [e, n] : undirected) EXPECT_EQ(n, 2) << e.first << "-" << e.second;
  for (auto& [e, n] : directed) EXPECT_EQ(n, 1);
  EXPECT_TRUE(rq::find_holes(r.vertices, r.faces).empty());
  // fairing keeps the new vertices near the sphere (the cap is curved, not flat)
  double worst = 0;
  for (Eigen::Index i = V.rows(); i < r.vertices.rows(); ++i)
    worst = std::max(worst, std::abs(double(r.vertices.row(i).norm()) - 1.0));
  EXPECT_LT(worst, 0.05);  // uniform (not cotangent) weights: a few % off the sphere
  // a flat fill would sit at z ~ 0.87: the faired top is higher
  EXPECT_GT(r.vertices.col(2).maxCoeff(), 0.95f);
}

TEST(MeshHoles, RespectsMaxEdgesAndOuterAndErrors) {
  RowMatX3f V;
  RowMatX3i F;
  grid_with_holes(20, 0.1f, block(5, 5, 3), V, F);
  rq::CloseHolesOptions o;
  o.max_edges = 8;  // the 12-edge hole is too big
  auto r = rq::close_holes(V, F, o);
  EXPECT_EQ(r.closed, 0);
  EXPECT_EQ(r.skipped, 2);
  o.max_edges = 12;
  r = rq::close_holes(V, F, o);
  EXPECT_EQ(r.closed, 1);
  auto holes = rq::find_holes(r.vertices, r.faces);
  ASSERT_EQ(holes.size(), 1u);  // only the outline remains
  EXPECT_EQ(holes[0].edges, 80);
  // flat hole stays flat
  EXPECT_LT(r.vertices.col(2).cwiseAbs().maxCoeff(), 1e-6f);
  EXPECT_THROW(rq::close_holes(RowMatX3f(0, 3), RowMatX3i(0, 3)), std::invalid_argument);
  RowMatX3i bad = F;
  bad(0, 0) = -1;
  EXPECT_THROW(rq::find_holes(V, bad), std::invalid_argument);
}

// Faces with x below `x` turned over (a piece meshed with opposite normals, welded on).
RowMatX3i flip_left(const RowMatX3f& V, RowMatX3i F, float x) {
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    if ((V(F(f, 0), 0) + V(F(f, 1), 0) + V(F(f, 2), 0)) / 3 < x) std::swap(F(f, 1), F(f, 2));
  return F;
}

TEST(MeshHoles, LoopsNeedNoConsistentOrientation) {
  RowMatX3f V;
  RowMatX3i F;
  grid_with_holes(20, 0.1f, block(6, 6, 8), V, F);  // an 8 x 8 cell hole across x = 1
  const RowMatX3i G = flip_left(V, F, 1.0f);        // half of the hole's rim runs the other way
  auto holes = rq::find_holes(V, G);
  ASSERT_EQ(holes.size(), 2u);  // the outline and the hole: neither chain is dropped
  EXPECT_EQ(holes[0].edges, 80);
  EXPECT_EQ(holes[1].edges, 32);
  EXPECT_NEAR(holes[1].area, 0.64, 1e-5);
  rq::CloseHolesResult r = rq::close_holes(V, G);
  EXPECT_EQ(r.closed, 1);
  const rq::MeshTopology t = rq::mesh_topology(r.vertices, r.faces);
  EXPECT_EQ(t.boundary_edges, 80);  // only the outline is left
  EXPECT_EQ(t.nonmanifold_edges, 0);
  EXPECT_EQ(t.degenerate_triangles, 0);
  EXPECT_LT(r.vertices.col(2).cwiseAbs().maxCoeff(), 1e-6f);  // a flat hole stays flat
  EXPECT_EQ(r.face_hole.size(), r.new_faces);
  for (Eigen::Index f = 0; f < r.face_hole.size(); ++f) EXPECT_EQ(r.face_hole(f), 1);  // find_holes' order
}

TEST(MeshHoles, LongLoopIsCutByChordsAndClosed) {
  RowMatX3f V;
  RowMatX3i F;
  std::set<std::pair<int, int>> removed;
  for (int j = 10; j < 16; ++j)
    for (int i = 5; i < 55; ++i) removed.insert({i, j});  // a 50 x 6 cell slot: 112 edges
  grid_with_holes(60, 0.02f, removed, V, F);
  rq::CloseHolesOptions o;
  o.max_edges = 1000;
  o.max_polygon = 20;  // cut into pieces of at most 20 corners
  rq::CloseHolesResult r = rq::close_holes(V, F, o);
  EXPECT_EQ(r.closed, 1);
  const rq::MeshTopology t = rq::mesh_topology(r.vertices, r.faces);
  EXPECT_EQ(t.boundary_edges, 4 * 60);
  EXPECT_EQ(t.nonmanifold_edges, 0);
  EXPECT_EQ(t.degenerate_triangles, 0);  // the rim is straight: slivers were possible
  const rq::MeshTopology added = rq::mesh_topology(r.vertices, r.faces.bottomRows(r.new_faces));
  EXPECT_NEAR(added.area, 50 * 6 * 0.02 * 0.02, 1e-6);  // exactly the slot, flat
  EXPECT_LT(r.vertices.col(2).cwiseAbs().maxCoeff(), 1e-6f);
  o.max_polygon = 4;
  EXPECT_THROW(rq::close_holes(V, F, o), std::invalid_argument);
}

}  // namespace
