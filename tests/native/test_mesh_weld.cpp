// Welding pieces along seams: two halves of a grid, an insert over a hole, pinch rejection.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <utility>
#include <vector>

#include "reliquary/evaluate.h"
#include "reliquary/mesh_weld.h"

namespace {

using rq::RowMatX3f;
using rq::RowMatX3i;
using rq::VecXi;

struct Soup {
  std::vector<Eigen::Vector3f> v;
  std::vector<std::array<int32_t, 3>> f;
  std::vector<int32_t> piece;

  // cells [i0, i1) x [j0, j1) of a grid of spacing h in z = 0, as its own piece (own vertices)
  void grid(int i0, int i1, int j0, int j1, float h, int32_t id, float jitter = 0.f) {
    std::map<std::pair<int, int>, int32_t> index;
    auto vertex = [&](int i, int j) {
      auto it = index.find({i, j});
      if (it != index.end()) return it->second;
      const int32_t k = static_cast<int32_t>(v.size());
      const float e = jitter * static_cast<float>(((i * 7 + j * 13 + id * 5) % 5) - 2) / 2.f;
      v.emplace_back(i * h + e, j * h - e, 0.f);
      piece.push_back(id);
      index[{i, j}] = k;
      return k;
    };
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) {
        const int32_t a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
        f.push_back({a, b, c});
        f.push_back({a, c, d});
      }
  }
  RowMatX3f V() const {
    RowMatX3f m(v.size(), 3);
    for (size_t i = 0; i < v.size(); ++i) m.row(i) = v[i].transpose();
    return m;
  }
  RowMatX3i F() const {
    RowMatX3i m(f.size(), 3);
    for (size_t i = 0; i < f.size(); ++i) m.row(i) << f[i][0], f[i][1], f[i][2];
    return m;
  }
  VecXi P() const { return Eigen::Map<const VecXi>(piece.data(), piece.size()); }
};

// A soup given as its vertices, the piece of each vertex, and faces.
Soup soup(std::vector<Eigen::Vector3f> v, std::vector<int32_t> piece, std::vector<std::array<int32_t, 3>> f) {
  Soup s;
  s.v = std::move(v);
  s.piece = std::move(piece);
  s.f = std::move(f);
  return s;
}

// weld_pieces of the whole soup with an explicit weld distance.
rq::WeldResult weld(const Soup& s, double distance) {
  rq::WeldOptions o;
  o.distance = distance;
  return rq::weld_pieces(s.V(), s.F(), s.P(), o);
}

TEST(MeshWeld, TwoHalvesOfAGridBecomeOneSheet) {
  Soup s;
  s.grid(0, 5, 0, 10, 0.1f, 0, 0.002f);  // seam at x = 0.5, rims jittered by up to 2 mm
  s.grid(5, 10, 0, 10, 0.1f, 1, 0.002f);
  rq::WeldResult r = rq::weld_pieces(s.V(), s.F(), s.P());
  EXPECT_EQ(r.welded_vertices, 11);  // the 11 seam vertices of the second piece
  EXPECT_EQ(r.rejected_welds, 0);
  EXPECT_EQ(r.vertices.rows(), 11 * 11);
  EXPECT_EQ(r.faces.rows(), 200);
  rq::MeshTopology t = rq::mesh_topology(r.vertices, r.faces);
  EXPECT_EQ(t.boundary_edges, 40);  // the outer square only
  EXPECT_EQ(t.nonmanifold_edges, 0);
  EXPECT_EQ(t.components, 1);
  EXPECT_NEAR(r.distance, 0.05, 0.003);  // half the median boundary edge
}

TEST(MeshWeld, VerticesOfOnePieceAreNeverWeldedTogether) {
  Soup s;
  s.grid(0, 10, 0, 10, 0.01f, 0);
  rq::WeldResult r = weld(s, 0.5);  // far larger than the grid: still nothing to weld within one piece
  EXPECT_EQ(r.welded_vertices, 0);
  EXPECT_EQ(r.vertices.rows(), static_cast<Eigen::Index>(s.v.size()));
}

TEST(MeshWeld, InsertWithCopiedRimClosesTheHole) {
  // a grid with the cell (4, 4) missing ...
  Soup g;
  std::map<std::pair<int, int>, int32_t> idx;
  auto vert = [&](int i, int j, int32_t id) {
    g.v.emplace_back(i * 0.1f, j * 0.1f, 0.f);
    g.piece.push_back(id);
    return static_cast<int32_t>(g.v.size() - 1);
  };
  for (int j = 0; j <= 8; ++j)
    for (int i = 0; i <= 8; ++i) idx[{i, j}] = vert(i, j, 0);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) {
      if (i == 4 && j == 4) continue;
      g.f.push_back({idx[{i, j}], idx[{i + 1, j}], idx[{i + 1, j + 1}]});
      g.f.push_back({idx[{i, j}], idx[{i + 1, j + 1}], idx[{i, j + 1}]});
    }
  // ... and an insert (piece 1) over it, with copies of the rim vertices (what close_holes gives)
  std::map<std::pair<int, int>, int32_t> ins;
  for (int j = 4; j <= 5; ++j)
    for (int i = 4; i <= 5; ++i) ins[{i, j}] = vert(i, j, 1);
  g.f.push_back({ins[{4, 4}], ins[{5, 4}], ins[{5, 5}]});
  g.f.push_back({ins[{4, 4}], ins[{5, 5}], ins[{4, 5}]});
  rq::WeldResult r = rq::weld_pieces(g.V(), g.F(), g.P());
  EXPECT_EQ(r.welded_vertices, 4);
  EXPECT_EQ(r.removed_faces, 0);
  EXPECT_EQ(r.faces.rows(), 128);
  EXPECT_EQ(r.vertices.rows(), 81);
  rq::MeshTopology t = rq::mesh_topology(r.vertices, r.faces);
  EXPECT_EQ(t.boundary_edges, 32);  // the hole is gone
  EXPECT_EQ(t.nonmanifold_edges, 0);
}

TEST(MeshWeld, AFaceTwoPiecesBothCarryIsKeptOnce) {
  const Soup s = soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 0, 0, 1, 1, 1},
                      {{0, 1, 2}, {3, 4, 5}});
  rq::WeldResult r = weld(s, 0.01);
  EXPECT_EQ(r.welded_vertices, 3);
  EXPECT_EQ(r.removed_faces, 1);
  EXPECT_EQ(r.faces.rows(), 1);
}

TEST(MeshWeld, AWeldThatWouldPinchAVertexIsUndone) {
  // two squares touching at one corner only: welding that corner makes a bow-tie vertex
  Soup s;
  s.grid(0, 1, 0, 1, 1.f, 0);
  s.v.emplace_back(1.f, 1.f, 0.f), s.v.emplace_back(2.f, 1.f, 0.f), s.v.emplace_back(2.f, 2.f, 0.f),
      s.v.emplace_back(1.f, 2.f, 0.f);
  for (int k = 0; k < 4; ++k) s.piece.push_back(1);
  s.f.push_back({4, 5, 6});
  s.f.push_back({4, 6, 7});
  rq::WeldResult r = weld(s, 0.01);
  EXPECT_EQ(r.welded_vertices, 0);
  EXPECT_EQ(r.rejected_welds, 1);
  EXPECT_EQ(r.vertices.rows(), 8);
}

TEST(MeshWeld, ThreeSheetsOnOneEdgeStayManifold) {
  // pieces 1 and 2 both share piece 0's rim edge: welding both would give an edge with 3 faces
  const Soup s = soup({{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {0, 0, 0}, {1, 0, 0}, {0.5f, -1, 0}, {0, 0, 0}, {1, 0, 0},
                       {0.5f, 0, 1}},
                      {0, 0, 0, 1, 1, 1, 2, 2, 2}, {{0, 1, 2}, {4, 3, 5}, {6, 7, 8}});
  rq::WeldResult r = weld(s, 0.01);
  rq::MeshTopology t = rq::mesh_topology(r.vertices, r.faces);
  EXPECT_EQ(t.nonmanifold_edges, 0);
  EXPECT_GE(r.rejected_welds, 1);
}

TEST(MeshWeld, BadInputIsAnError) {
  Soup s;
  s.grid(0, 2, 0, 2, 0.1f, 0);
  VecXi short_piece = VecXi::Zero(3);
  EXPECT_THROW(rq::weld_pieces(s.V(), s.F(), short_piece), std::invalid_argument);
  RowMatX3f V = s.V();
  V(0, 0) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(rq::weld_pieces(V, s.F(), s.P()), std::invalid_argument);
  RowMatX3i F = s.F();
  F(0, 0) = 99;
  EXPECT_THROW(rq::weld_pieces(s.V(), F, s.P()), std::invalid_argument);
  rq::WeldOptions o;
  o.distance = -1;
  EXPECT_THROW(rq::weld_pieces(s.V(), s.F(), s.P(), o), std::invalid_argument);
  // an empty mesh is no error: nothing to weld
  rq::WeldResult r = rq::weld_pieces(RowMatX3f(0, 3), RowMatX3i(0, 3), VecXi(0));
  EXPECT_EQ(r.vertices.rows(), 0);
}

}  // namespace
