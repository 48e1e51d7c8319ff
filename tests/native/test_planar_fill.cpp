// Bounding-plane fill: a wall with a hole behind a box gets a coplanar insert over the hole,
// coloured like the wall; OBB faces and the 2D hull on known shapes; clear errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "reliquary/mesh_index.h"
#include "reliquary/planar_fill.h"

namespace {

using rq::RowMatX3f;
using rq::RowMatX3i;
using rq::RowMatX3u8;

struct Scene {
  RowMatX3f P, MV;
  RowMatX3u8 C;
  RowMatX3i MF;
};

// Wall in y = 0 (x in [0, 2], z in [0, 1.5], 1 cm grid) minus the shadow of a box standing in
// front of it (x in [0.7, 1.3], z in [0.3, 0.9], y in [0.05, 0.35]); the box's front and sides
// are seen. The mesh is the grid triangulation of the seen wall plus the box front.
Scene wall_and_box() {
  const float h = 0.01f;
  const int nx = 200, nz = 150;
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.f, 0.0003f);
  auto hidden = [](float x, float z) { return x > 0.75f && x < 1.25f && z > 0.35f && z < 0.85f; };
  std::vector<Eigen::Vector3f> pts;
  std::vector<Eigen::Matrix<uint8_t, 3, 1>> col;
  std::vector<int> id((nx + 1) * (nz + 1), -1);
  for (int j = 0; j <= nz; ++j)
    for (int i = 0; i <= nx; ++i) {
      float x = i * h, z = j * h;
      if (hidden(x, z)) continue;
      id[j * (nx + 1) + i] = int(pts.size());
      pts.push_back({x, noise(rng), z});
      col.push_back({200, 150, 100});
    }
  std::vector<std::array<int, 3>> tri;
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i) {
      int a = id[j * (nx + 1) + i], b = id[j * (nx + 1) + i + 1], c = id[(j + 1) * (nx + 1) + i + 1],
          d = id[(j + 1) * (nx + 1) + i];
      if (a < 0 || b < 0 || c < 0 || d < 0) continue;
      tri.push_back({a, b, c});  // facing -y (towards the room)
      tri.push_back({a, c, d});
    }
  // box front (y = 0.35) and two sides, 1 cm grid
  for (float x = 0.7f; x <= 1.3f + 1e-4f; x += h)
    for (float z = 0.3f; z <= 0.9f + 1e-4f; z += h) {
      pts.push_back({x, 0.35f, z});
      col.push_back({40, 40, 40});
    }
  for (float y = 0.05f; y <= 0.35f + 1e-4f; y += h)
    for (float z = 0.3f; z <= 0.9f + 1e-4f; z += h) {
      pts.push_back({0.7f, y, z});
      pts.push_back({1.3f, y, z});
      col.push_back({40, 40, 40});
      col.push_back({40, 40, 40});
    }
  Scene s;
  s.P.resize(pts.size(), 3);
  s.C.resize(pts.size(), 3);
  for (size_t k = 0; k < pts.size(); ++k) {
    s.P.row(k) = pts[k].transpose();
    s.C.row(k) = col[k].transpose();
  }
  s.MV = s.P;
  s.MF.resize(tri.size(), 3);
  for (size_t k = 0; k < tri.size(); ++k) s.MF.row(k) << tri[k][0], tri[k][1], tri[k][2];
  return s;
}

TEST(PlanarFill, FillsTheHoleBehindABoxCoplanar) {
  Scene s = wall_and_box();
  rq::PlanarFillOptions o;  // auto face, holes mode
  rq::PlanarFillResult r = rq::planar_fill(s.P, s.C, s.MV, s.MF, o);
  ASSERT_GT(r.faces.rows(), 0);
  EXPECT_NEAR(std::abs(r.plane_normal.y()), 1.0, 1e-4);  // the wall's plane, not the box front
  EXPECT_LT(std::abs(r.plane_point.y()), 0.002);
  // coplanar with the wall
  EXPECT_LT(r.vertices.col(1).cwiseAbs().maxCoeff(), 0.002f);
  // covers the hole: its centre and corners are on the insert
  rq::MeshIndex insert(r.vertices, r.faces);
  RowMatX3f q(5, 3);
  q << 1.0f, 0, 0.6f, 0.77f, 0, 0.37f, 1.23f, 0, 0.37f, 0.77f, 0, 0.83f, 1.23f, 0, 0.83f;
  auto cp = insert.closest_points(q);
  EXPECT_LT(cp.distances.maxCoeff(), 0.003f);
  // but not the seen wall far from the hole (holes mode)
  RowMatX3f seen(2, 3);
  seen << 0.2f, 0, 0.2f, 1.8f, 0, 1.3f;
  EXPECT_GT(insert.closest_points(seen).distances.minCoeff(), 0.2f);
  // faces the room like the wall mesh (-y)
  Eigen::Vector3f a = r.vertices.row(r.faces(0, 0)), b = r.vertices.row(r.faces(0, 1)), c = r.vertices.row(r.faces(0, 2));
  EXPECT_LT((b - a).cross(c - a).y(), 0.f);
  // CSRBF pulled only the rim: vertices farther than its support (3 spacings) from the insert's
  // boundary are exactly on the fitted plane, the boundary is on the mesh
  {
    std::map<std::pair<int, int>, int> edges;
    for (Eigen::Index f = 0; f < r.faces.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        int p = r.faces(f, k), q = r.faces(f, (k + 1) % 3);
        edges[{std::min(p, q), std::max(p, q)}]++;
      }
    std::set<int> rim;
    for (auto& [e, c] : edges)
      if (c == 1) rim.insert(e.first), rim.insert(e.second);
    RowMatX3f B(Eigen::Index(rim.size()), 3);
    int k = 0;
    for (int i : rim) B.row(k++) = r.vertices.row(i);
    EXPECT_GT(r.csrbf_constraints, 0);
    int far = 0;
    for (Eigen::Index i = 0; i < r.vertices.rows(); ++i) {
      const float to_rim = (B.rowwise() - r.vertices.row(i)).rowwise().norm().minCoeff();
      if (to_rim < 0.035f) continue;  // support 3 * ~1 cm
      ++far;
      const double off = (r.vertices.row(i).transpose().cast<double>() - r.plane_point).dot(r.plane_normal);
      ASSERT_LT(std::abs(off), 1e-6) << i;
    }
    EXPECT_GT(far, 100);
    rq::MeshIndex original(s.MV, s.MF);
    auto g = original.closest_points(B);
    std::vector<float> gd(g.distances.data(), g.distances.data() + g.distances.size());
    std::sort(gd.begin(), gd.end());
    EXPECT_LT(gd[gd.size() * 95 / 100], 1e-4f);
  }
  // wall colour inside the hole, not the box's
  ASSERT_EQ(r.colors.rows(), r.vertices.rows());
  EXPECT_GT(r.diffused_vertices, 0);
  for (Eigen::Index i = 0; i < r.colors.rows(); ++i) {
    ASSERT_NEAR(int(r.colors(i, 0)), 200, 3);
    ASSERT_NEAR(int(r.colors(i, 1)), 150, 3);
  }
}

TEST(PlanarFill, HullModeCoversTheWholeWall) {
  Scene s = wall_and_box();
  rq::PlanarFillOptions o;
  o.mode = rq::PlanarFillMode::hull;
  o.face = -1;
  rq::PlanarFillResult r = rq::planar_fill(s.P, s.C, RowMatX3f(0, 3), RowMatX3i(0, 3), o);
  double area = 0;
  for (Eigen::Index f = 0; f < r.faces.rows(); ++f) {
    Eigen::Vector3f a = r.vertices.row(r.faces(f, 0)), b = r.vertices.row(r.faces(f, 1)), c = r.vertices.row(r.faces(f, 2));
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  EXPECT_NEAR(area, 3.0, 0.01);  // 2 m x 1.5 m
  EXPECT_EQ(r.csrbf_constraints, 0);
  // clipped to the hull shrunk by the noise (0.3 mm here): no cell overhangs the wall's edge
  EXPECT_GT(r.hull_margin, 0.0002);
  EXPECT_LT(r.hull_margin, 0.002);
  EXPECT_GT(r.vertices.col(0).minCoeff(), 0.f);
  EXPECT_LT(r.vertices.col(0).maxCoeff(), 2.f);
  EXPECT_GT(r.vertices.col(2).minCoeff(), 0.f);
  EXPECT_LT(r.vertices.col(2).maxCoeff(), 1.5f);
  // no vertex left unused by the clipping
  std::vector<int> used(r.vertices.rows(), 0);
  for (Eigen::Index f = 0; f < r.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) used[r.faces(f, k)] = 1;
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0);
  // margin 0: the hull itself, still no overhang beyond the points
  o.hull_margin = 0;
  r = rq::planar_fill(s.P, s.C, RowMatX3f(0, 3), RowMatX3i(0, 3), o);
  EXPECT_EQ(r.hull_margin, 0.0);
  EXPECT_LT(r.vertices.col(0).maxCoeff(), 2.f + 1e-5f);
  EXPECT_LT(r.vertices.col(2).maxCoeff(), 1.5f + 1e-5f);
}

TEST(PlanarFill, ClearErrors) {
  Scene s = wall_and_box();
  rq::PlanarFillOptions o;
  // one stray point in front of the wall: the box face through it sees only that point
  RowMatX3f P2(s.P.rows() + 1, 3);
  P2 << s.P, Eigen::RowVector3f(1.f, -0.5f, 0.7f);
  RowMatX3u8 C2(s.C.rows() + 1, 3);
  C2 << s.C, Eigen::Matrix<uint8_t, 1, 3>(0, 0, 0);
  rq::OrientedBox box = rq::oriented_bounding_box(P2);  // exact box: its face runs through the point
  int lonely = -1;
  for (int f = 0; f < 6; ++f) {
    rq::BoxFace bf = rq::box_face(box, f);
    if (std::abs((Eigen::Vector3d(1, -0.5, 0.7) - bf.centre).dot(bf.normal)) < 1e-4) lonely = f;
  }
  ASSERT_GE(lonely, 0);
  o.face = lonely;
  o.box_trim = 0;  // (the default trim would keep the face on the wall, see StrayPointsDoNotMoveTheBox)
  o.near_distance = 0.01;
  try {
    rq::planar_fill(P2, C2, s.MV, s.MF, o);
    ADD_FAILURE() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sees 1 points"), std::string::npos) << e.what();
  }
  o = {};
  EXPECT_THROW(rq::planar_fill(s.P, s.C, RowMatX3f(0, 3), RowMatX3i(0, 3), o), std::invalid_argument);  // holes mode, no mesh
  EXPECT_THROW(rq::planar_fill(RowMatX3f(0, 3), RowMatX3u8(0, 3), s.MV, s.MF, o), std::invalid_argument);
  o.face = 9;
  EXPECT_THROW(rq::planar_fill(s.P, s.C, s.MV, s.MF, o), std::invalid_argument);
}

TEST(PlanarFill, StrayPointsDoNotMoveTheBox) {
  // a 4 x 2 x 1 block of 20 000 points, and 3 strays 2 m behind its -y face
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  RowMatX3f P(20003, 3);
  for (int i = 0; i < 20000; ++i) P.row(i) << 4 * u(rng), 2 * u(rng), u(rng);
  for (int i = 0; i < 3; ++i) P.row(20000 + i) << 1.f + i, -2.f, 0.5f;
  const rq::OrientedBox exact = rq::oriented_bounding_box(P), trimmed = rq::oriented_bounding_box(P, 0.001);
  auto min_y = [](const rq::OrientedBox& b) {
    double y = 1e9;
    for (int f = 0; f < 6; ++f) y = std::min(y, rq::box_face(b, f).corners.col(1).minCoeff());
    return y;
  };
  EXPECT_NEAR(min_y(exact), -2.0, 0.05);
  EXPECT_NEAR(min_y(trimmed), 0.0, 0.06);  // on the block's face (within the 2 % margin)
  EXPECT_NEAR(trimmed.half_extents.x(), 2.0, 0.1);  // the other axes keep their extent
  EXPECT_THROW(rq::oriented_bounding_box(P, 0.6), std::invalid_argument);
}

TEST(PlanarFill, BoxAndHull) {
  RowMatX3f P(8, 3);
  P << 0, 0, 0, 4, 0, 0, 0, 2, 0, 4, 2, 0, 0, 0, 1, 4, 0, 1, 0, 2, 1, 4, 2, 1;
  rq::OrientedBox b = rq::oriented_bounding_box(P);
  EXPECT_NEAR(b.half_extents.x(), 2.0, 1e-9);
  EXPECT_NEAR(b.half_extents.y(), 1.0, 1e-9);
  EXPECT_NEAR(b.half_extents.z(), 0.5, 1e-9);
  EXPECT_NEAR((b.centre - Eigen::Vector3d(2, 1, 0.5)).norm(), 0, 1e-9);
  for (int f = 0; f < 6; ++f) {
    rq::BoxFace face = rq::box_face(b, f);
    Eigen::Vector3d n = (Eigen::Vector3d(face.corners.row(1) - face.corners.row(0)))
                            .cross(Eigen::Vector3d(face.corners.row(2) - face.corners.row(0)));
    EXPECT_GT(n.dot(face.normal), 0) << f;  // counter-clockwise seen from outside
    EXPECT_GT((face.centre - b.centre).dot(face.normal), 0);
  }
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> Q(6, 2);
  Q << 0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5, 0.5, 0;  // a square, an inner and an edge point
  auto h = rq::convex_hull_2d(Q);
  ASSERT_EQ(h.size(), 4u);
  std::set<int> s(h.begin(), h.end());
  EXPECT_EQ(s, (std::set<int>{0, 1, 2, 3}));
}

}  // namespace
