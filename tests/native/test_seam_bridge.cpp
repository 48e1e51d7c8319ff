// Seam bridging: two grids with a gap, a tube cut across, a wall in the gap, a flipped piece.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "reliquary/evaluate.h"
#include "reliquary/seam_bridge.h"
#include "test_helpers.h"

namespace {

using rq::RowMatX3f;
using rq::RowMatX3i;

struct Soup {
  std::vector<Eigen::Vector3f> v;
  std::vector<Eigen::Vector3i> f;
  // an nx by ny cell grid of spacing h in the plane z = z0 from (x0, y0), counter-clockwise from +z
  void grid(float x0, float y0, int nx, int ny, float h, bool flip = false) {
    const int base = int(v.size());
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) v.emplace_back(x0 + i * h, y0 + j * h, 0.f);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int a = base + j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
        f.push_back(flip ? Eigen::Vector3i(a, c, b) : Eigen::Vector3i(a, b, c));
        f.push_back(flip ? Eigen::Vector3i(a, d, c) : Eigen::Vector3i(a, c, d));
      }
  }
  // an open tube of radius r around z from z0 to z1: n segments around, m rings of cells, normals out
  void tube(float r, float z0, float z1, int n, int m) {
    const int base = int(v.size());
    for (int j = 0; j <= m; ++j)
      for (int i = 0; i < n; ++i) {
        const float t = 2.f * float(M_PI) * i / n;
        v.emplace_back(r * std::cos(t), r * std::sin(t), z0 + (z1 - z0) * j / m);
      }
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = base + j * n + i, b = base + j * n + (i + 1) % n, c = b + n, d = a + n;
        f.emplace_back(a, b, c);
        f.emplace_back(a, c, d);
      }
  }
  RowMatX3f V() const { return rq::test::stack_rows<RowMatX3f>(v); }
  RowMatX3i F() const { return rq::test::stack_rows<RowMatX3i>(f); }
};

double sum(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return s;
}

TEST(SeamBridge, TwoGridsAcrossAGapBecomeOneSurface) {
  Soup s;
  s.grid(0.f, 0.f, 20, 40, 0.01f);    // x 0..0.2
  s.grid(0.23f, 0.f, 20, 40, 0.01f);  // x 0.23..0.43: a 3 cm gap along y (0.4 m)
  const RowMatX3f V = s.V();
  const rq::MeshTopology before = rq::mesh_topology(V, s.F());
  ASSERT_EQ(before.boundary_edges, 2 * 2 * (20 + 40));
  rq::SeamResult r = rq::bridge_seams(V, s.F());
  const rq::MeshTopology after = rq::mesh_topology(V, r.faces);
  EXPECT_EQ(after.nonmanifold_edges, 0);
  EXPECT_EQ(r.flipped_faces, 0);
  EXPECT_GE(r.strips, 1);
  // the 40 + 40 facing edges became interior; the strip ends join the outer outline
  EXPECT_EQ(r.bridged_edges, 80);
  EXPECT_EQ(after.boundary_edges, before.boundary_edges - 80 + 2);
  EXPECT_EQ(after.components, 1);
  EXPECT_NEAR(sum(r.strip_area), 0.03 * 0.4, 1e-4);  // exactly the gap's area
  EXPECT_NEAR(r.strip_gap[0], 0.03, 1e-4);
  EXPECT_EQ(r.strip.size(), r.faces.rows() - s.F().rows());
}

TEST(SeamBridge, TubeCutAcrossIsClosedIntoARing) {
  Soup s;
  s.tube(0.2f, 0.f, 0.3f, 60, 15);     // segments ~2.1 cm
  s.tube(0.2f, 0.325f, 0.6f, 60, 14);  // a 2.5 cm cut
  const RowMatX3f V = s.V();
  rq::SeamResult r = rq::bridge_seams(V, s.F());
  const rq::MeshTopology after = rq::mesh_topology(V, r.faces);
  EXPECT_EQ(after.nonmanifold_edges, 0);
  EXPECT_EQ(after.components, 1);
  EXPECT_EQ(r.bridged_edges, 120);
  EXPECT_EQ(after.boundary_edges, 120);  // only the two ends of the tube stay open
  const double band = 2 * M_PI * 0.2 * 0.025 * std::sin(M_PI / 60) / (M_PI / 60);  // the 60-gon band
  EXPECT_NEAR(sum(r.strip_area), band, 1e-3 * band);
}

TEST(SeamBridge, NeverBridgesAcrossSurface) {
  Soup s;
  s.grid(0.f, 0.f, 20, 40, 0.01f);
  s.grid(0.23f, 0.f, 20, 40, 0.01f);
  // a wall standing in the gap (x = 0.215, z -0.1..0.1): scanned surface between the two borders
  const int base = int(s.v.size());
  for (float y : {-0.05f, 0.45f})
    for (float z : {-0.1f, 0.1f}) s.v.emplace_back(0.215f, y, z);
  s.f.emplace_back(base, base + 2, base + 3);
  s.f.emplace_back(base, base + 3, base + 1);
  rq::SeamResult r = rq::bridge_seams(s.V(), s.F());
  EXPECT_EQ(r.strips, 0);
  EXPECT_EQ(r.new_faces, 0);
  EXPECT_GT(r.refused_crossing, 0);
}

TEST(SeamBridge, GapsWiderThanTheLimitStayOpen) {
  Soup s;
  s.grid(0.f, 0.f, 20, 40, 0.01f);
  s.grid(0.28f, 0.f, 20, 40, 0.01f);  // 8 cm
  rq::SeamOptions o;
  o.gap = 0.05;
  EXPECT_EQ(rq::bridge_seams(s.V(), s.F(), o).new_faces, 0);
  o.gap = 0.1;
  EXPECT_EQ(rq::bridge_seams(s.V(), s.F(), o).bridged_edges, 80);
}

TEST(SeamBridge, AFlippedPieceIsReorientedFirst) {
  Soup s;
  s.grid(0.f, 0.f, 20, 40, 0.01f);
  s.grid(0.2f, 0.f, 10, 40, 0.01f, /*flip=*/true);  // shares the x = 0.2 column: welded, opposite normals
  // weld: the second grid's first column is the first grid's last column
  const int first = 21 * 41;
  for (auto& f : s.f)
    for (int k = 0; k < 3; ++k)
      if (f[k] >= first && (f[k] - first) % 11 == 0) f[k] = ((f[k] - first) / 11) * 21 + 20;
  rq::SeamResult r = rq::bridge_seams(s.V(), s.F());
  EXPECT_EQ(r.flipped_faces, 2 * 10 * 40);  // the smaller piece turns
  for (Eigen::Index i = 0; i < r.faces.rows(); ++i) {
    const Eigen::Vector3f a = s.v[r.faces(i, 0)], b = s.v[r.faces(i, 1)], c = s.v[r.faces(i, 2)];
    EXPECT_GT((b - a).cross(c - a).z(), 0.f) << "face " << i;
  }
}

TEST(SeamBridge, RejectsBadInput) {
  Soup s;
  s.grid(0.f, 0.f, 2, 2, 0.01f);
  RowMatX3i F = s.F();
  F(0, 1) = 99;
  EXPECT_EQ(rq::test::error_of([&] { rq::bridge_seams(s.V(), F); }),
            "bridge_seams: face 0 has vertex index 99, expected [0, 9)");
  rq::SeamOptions o;
  o.gap = 0;
  EXPECT_EQ(rq::test::error_of([&] { rq::bridge_seams(s.V(), s.F(), o); }),
            "bridge_seams: gap must be a positive distance, got 0.000000");
}

}  // namespace
