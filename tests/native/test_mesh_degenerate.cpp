// drop_degenerate removes every zero-area triangle: slivers on T-junctions are flipped away (the
// face count stays), back-to-back slivers are collapsed, boundary ones dropped; bad input throws.
#include <gtest/gtest.h>

#include <stdexcept>

#include "reliquary/mesh_degenerate.h"
#include "test_helpers.h"

namespace {

using rq::RowMatX3f;
using rq::RowMatX3i;

// An n x n grid of unit quads in z = 0 (two triangles each).
RowMatX3f grid_vertices(int n) {
  RowMatX3f V((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) V.row(j * (n + 1) + i) << float(i), float(j), 0.f;
  return V;
}

int zero_area_count(const RowMatX3f& V, const RowMatX3i& F) {
  int n = 0;
  for (uint8_t z : rq::zero_area_mask(V, F)) n += z;
  return n;
}

// Splits face f's edge (corner k, k+1) at its midpoint m: (a, m, c), (m, b, c) and the sliver (a, b, m).
void t_junction(RowMatX3f& V, RowMatX3i& F, int f, int k) {
  const int a = F(f, k), b = F(f, (k + 1) % 3), c = F(f, (k + 2) % 3);
  V.conservativeResize(V.rows() + 1, 3);
  const int m = int(V.rows()) - 1;
  V.row(m) = 0.5f * (V.row(a) + V.row(b));
  F.row(f) << a, m, c;
  F.conservativeResize(F.rows() + 2, 3);
  F.row(F.rows() - 2) << m, b, c;
  F.row(F.rows() - 1) << a, b, m;
}

TEST(MeshDegenerate, SliversOnInteriorEdgesAreFlippedAway) {
  const int n = 6;
  RowMatX3f V = grid_vertices(n);
  RowMatX3i F = rq::test::grid_faces(n);
  const Eigen::Index faces = F.rows();
  for (int f : {14, 30, 40}) t_junction(V, F, f, 2);  // on quad diagonals (interior edges)
  ASSERT_EQ(zero_area_count(V, F), 3);
  const rq::DegenerateResult r = rq::drop_degenerate(V, F);
  EXPECT_EQ(zero_area_count(V, r.faces), 0);
  EXPECT_EQ(r.flipped + r.collapsed + r.dropped, r.fixed);
  EXPECT_EQ(r.flipped, 3);  // each sliver with the triangle across the diagonal: no face lost
  EXPECT_EQ(r.fixed, 3);
  EXPECT_EQ(r.faces.rows(), faces + 2 * 3);
}

TEST(MeshDegenerate, BoundarySliversAndRepeatedCornersAreDropped) {
  RowMatX3f V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 1, 1, 0;
  RowMatX3i F(3, 3);
  F << 0, 2, 1,   // collinear, on the boundary: nothing across
      0, 1, 3,    // a real triangle
      3, 3, 1;    // a repeated corner
  const rq::DegenerateResult r = rq::drop_degenerate(V, F);
  ASSERT_EQ(r.faces.rows(), 1);
  EXPECT_EQ(r.faces.row(0), (Eigen::RowVector3i(0, 1, 3)));
  EXPECT_EQ(r.dropped, 2);
  EXPECT_EQ(r.flipped, 0);
}

TEST(MeshDegenerate, BadInputThrows) {
  RowMatX3f V = grid_vertices(1);
  RowMatX3i F = rq::test::grid_faces(1);
  F(1, 2) = 9;
  EXPECT_THROW(rq::drop_degenerate(V, F), std::invalid_argument);
  EXPECT_THROW(rq::zero_area_mask(V, F), std::invalid_argument);
  rq::DegenerateOptions o;
  o.passes = -1;
  EXPECT_THROW(rq::drop_degenerate(V, rq::test::grid_faces(1), o), std::invalid_argument);
}

}  // namespace
