// The web walkthrough's codec: the GPU order keeps every triangle (as vertex triples) and drops
// only unused vertices; vertex and index streams decode (meshoptimizer's decoders, what three.js
// runs as WebAssembly) to what was encoded (triangles possibly rotated); bad input is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>
#include <stdexcept>

#include <meshoptimizer.h>

#include "reliquary/meshopt_codec.h"

namespace {

using rq::RowMatX3i;

// A shuffled n by n grid of triangles, plus one vertex no triangle uses.
RowMatX3i shuffled_grid(int n, int& vertex_count) {
  RowMatX3i F(2 * n * n, 3);
  for (int j = 0, t = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      int a = j * (n + 1) + i;
      F.row(t++) << a, a + 1, a + n + 2;
      F.row(t++) << a, a + n + 2, a + n + 1;
    }
  std::vector<int> perm(F.rows());
  for (size_t k = 0; k < perm.size(); ++k) perm[k] = int(k);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(3));
  RowMatX3i G(F.rows(), 3);
  for (size_t k = 0; k < perm.size(); ++k) G.row(k) = F.row(perm[k]);
  vertex_count = (n + 1) * (n + 1) + 1;
  return G;
}

// A triangle as its rotation starting at its smallest vertex (orientation kept).
std::array<int, 3> canonical(int a, int b, int c) {
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

TEST(MeshoptCodec, OrderKeepsTrianglesDropsUnusedVertices) {
  int nv = 0;
  RowMatX3i F = shuffled_grid(40, nv);
  rq::MeshoptOrderResult r = rq::meshopt_order(F, nv);
  ASSERT_EQ(r.faces.rows(), F.rows());
  ASSERT_EQ(r.vertex_order.size(), nv - 1);  // the unused vertex is left out
  std::set<std::array<int, 3>> in, out;
  for (int i = 0; i < F.rows(); ++i) in.insert(canonical(F(i, 0), F(i, 1), F(i, 2)));
  for (int i = 0; i < r.faces.rows(); ++i) {
    const auto& o = r.vertex_order;
    out.insert(canonical(o[r.faces(i, 0)], o[r.faces(i, 1)], o[r.faces(i, 2)]));
  }
  EXPECT_EQ(in, out);
  // vertices in first-use order: the first triangle uses 0, 1, 2
  EXPECT_EQ(std::max({r.faces(0, 0), r.faces(0, 1), r.faces(0, 2)}), 2);
}

TEST(MeshoptCodec, StreamsDecodeExactly) {
  int nv = 0;
  RowMatX3i F = shuffled_grid(30, nv);
  rq::MeshoptOrderResult r = rq::meshopt_order(F, nv);
  const int n = int(r.vertex_order.size());
  rq::RowMatXu8 rows(n, 8);
  std::mt19937 rng(5);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 8; ++j) rows(i, j) = uint8_t(j < 6 ? (i * 7 + j * 13 + rng() % 3) : 0);
  std::vector<uint8_t> vbuf = rq::meshopt_encode_vertices(rows);
  EXPECT_LT(vbuf.size(), size_t(n) * 8);  // it compresses
  rq::RowMatXu8 back(n, 8);
  ASSERT_EQ(meshopt_decodeVertexBuffer(back.data(), n, 8, vbuf.data(), vbuf.size()), 0);
  EXPECT_EQ(back, rows);
  std::vector<uint8_t> ibuf = rq::meshopt_encode_triangles(r.faces, n);
  EXPECT_LT(ibuf.size(), size_t(r.faces.size()) * 2);
  std::vector<uint32_t> idx(r.faces.size());
  ASSERT_EQ(meshopt_decodeIndexBuffer(idx.data(), idx.size(), 4, ibuf.data(), ibuf.size()), 0);
  // triangle by triangle, the same corners in the same cyclic order (the codec may rotate one)
  for (Eigen::Index t = 0; t < r.faces.rows(); ++t)
    ASSERT_EQ(canonical(int(idx[3 * t]), int(idx[3 * t + 1]), int(idx[3 * t + 2])),
              canonical(r.faces(t, 0), r.faces(t, 1), r.faces(t, 2))) << t;
}

TEST(MeshoptCodec, RefusesBadInput) {
  RowMatX3i F(1, 3);
  F << 0, 1, 5;
  EXPECT_THROW(rq::meshopt_order(F, 3), std::invalid_argument);
  EXPECT_THROW(rq::meshopt_order(RowMatX3i(0, 3), 3), std::invalid_argument);
  EXPECT_THROW(rq::meshopt_encode_triangles(F, 0), std::invalid_argument);
  EXPECT_THROW(rq::meshopt_encode_vertices(rq::RowMatXu8(4, 6)), std::invalid_argument);  // not a multiple of 4
  try {
    rq::meshopt_encode_vertices(rq::RowMatXu8(4, 6));
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("got 6"), std::string::npos) << e.what();
  }
  bool cancelled = false;
  try {
    F << 0, 1, 2;
    rq::meshopt_order(F, 3, [](float) { return false; });
  } catch (const rq::Cancelled&) {
    cancelled = true;
  }
  EXPECT_TRUE(cancelled);
}

}  // namespace
