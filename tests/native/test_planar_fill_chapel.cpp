// The plane fill on simulated chapels (issue 20): whatever the seed and the shelf depth, the
// auto face is the wall behind the shelves, and no insert hides scanned surface, i.e. no scan
// point lies behind an insert as seen from the station that measured it. The same scenes also
// show that the support-only rule (most points near, the auto face without stations) does pick
// the shelves' front on some of them, so these tests can fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "reliquary/mesh_index.h"
#include "reliquary/planar_fill.h"
#include "reliquary/tls_simulator.h"

namespace {

using rq::RowMatX3f;
using rq::RowMatX3i;
using rq::RowMatX3u8;

struct ChapelCase {
  uint64_t seed;
  double shelf_depth;  // m
  int part;            // a wall-shelf part (3..7)
};

std::string name_of(const ChapelCase& c) {
  return "seed " + std::to_string(c.seed) + ", shelf depth " + std::to_string(c.shelf_depth) + ", part " +
         rq::chapel_part_name(c.part);
}

// One wall-shelf component of a small simulated chapel: its scan points (with each point's
// station), the stations, and as its "mesh" the true triangles a scan point of the part hit
// (the seen surface; the wall behind the crania stays a hole).
struct Component {
  RowMatX3f P, S, MV;
  RowMatX3u8 C;
  RowMatX3i MF;
  std::vector<int> station;  // per point
  double wall_y = 0;         // the wall's plane y = wall_y
};

Component component(const ChapelCase& c) {
  rq::ChapelParameters p;
  p.bones_per_box = 120;
  p.crania_per_box = 10;
  p.cranium_subdivisions = 1;
  p.grid = 0.15;
  p.shelf_depth = c.shelf_depth;
  const rq::ChapelScene scene = rq::generate_chapel(p, c.seed);
  rq::ScannerOptions so;
  so.total_points = 600000;
  so.seed = c.seed;
  const rq::TlsScan scan = rq::simulate_tls_scan(scene.mesh, scene.default_stations, so);
  const rq::VecXi& part = scan.cloud.labels.at("part");
  Component out;
  std::vector<int> idx;
  for (Eigen::Index i = 0; i < part.size(); ++i)
    if (part(i) == c.part) idx.push_back(int(i));
  out.P.resize(Eigen::Index(idx.size()), 3);
  out.C.resize(Eigen::Index(idx.size()), 3);
  for (size_t k = 0; k < idx.size(); ++k) {
    out.P.row(Eigen::Index(k)) = scan.cloud.positions.row(idx[k]);
    out.C.row(Eigen::Index(k)) = scan.cloud.colors.row(idx[k]);
    out.station.push_back(scan.cloud.station(idx[k]));
  }
  out.S.resize(Eigen::Index(scan.stations.size()), 3);
  for (size_t s = 0; s < scan.stations.size(); ++s) out.S.row(Eigen::Index(s)) = scan.stations[s].position.cast<float>().transpose();
  // the part's true triangles, and which of them a scan point lies on
  const rq::LabelledMesh& m = scene.mesh;
  std::vector<int> tris;
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
    if (m.face_part(f) == c.part) tris.push_back(int(f));
  RowMatX3i TF(Eigen::Index(tris.size()), 3);
  for (size_t k = 0; k < tris.size(); ++k) TF.row(Eigen::Index(k)) = m.faces.row(tris[k]);
  rq::MeshIndex truth(m.vertices, TF);
  rq::ClosestPointOptions co;
  co.max_distance = 0.02f;
  const rq::ClosestPoints cp = truth.closest_points(out.P, co);
  std::vector<uint8_t> seen(tris.size(), 0);
  for (Eigen::Index i = 0; i < cp.triangles.size(); ++i)
    if (cp.triangles(i) >= 0) seen[size_t(cp.triangles(i))] = 1;
  std::vector<int> used(size_t(m.vertices.rows()), -1);
  std::vector<Eigen::Vector3f> verts;
  std::vector<Eigen::Vector3i> faces;
  for (size_t k = 0; k < tris.size(); ++k) {
    if (!seen[k]) continue;
    Eigen::Vector3i f;
    for (int j = 0; j < 3; ++j) {
      int& u = used[size_t(TF(Eigen::Index(k), j))];
      if (u < 0) {
        u = int(verts.size());
        verts.push_back(m.vertices.row(TF(Eigen::Index(k), j)).transpose());
      }
      f(j) = u;
    }
    faces.push_back(f);
  }
  out.MV.resize(Eigen::Index(verts.size()), 3);
  for (size_t k = 0; k < verts.size(); ++k) out.MV.row(Eigen::Index(k)) = verts[k].transpose();
  out.MF.resize(Eigen::Index(faces.size()), 3);
  for (size_t k = 0; k < faces.size(); ++k) out.MF.row(Eigen::Index(k)) = faces[k].transpose();
  out.wall_y = c.part == 6 || c.part == 7 ? 0.0 : p.width;  // parts 6, 7 on the south wall (y = 0)
  return out;
}

rq::PlanarFillOptions fill_options() {
  rq::PlanarFillOptions o;  // auto face, holes mode
  o.spacing = 0.02;         // the mesh's scale (the scan's own spacing is finer)
  return o;
}

// Scan points that lie behind the insert seen from their own station: the segment from the
// station to the point crosses the insert more than 3 cm before the point.
int hidden_points(const Component& c, const rq::PlanarFillResult& r) {
  if (r.faces.rows() == 0) return 0;
  rq::MeshIndex insert(r.vertices, r.faces);
  int hidden = 0;
  for (Eigen::Index i = 0; i < c.P.rows(); ++i) {
    const Eigen::Vector3f o = c.S.row(c.station[size_t(i)]).transpose();
    Eigen::Vector3f d = c.P.row(i).transpose() - o;
    const float dist = d.norm();
    d /= dist;
    if (insert.first_hit(o, d, 0.f, dist - 0.03f).triangle >= 0) ++hidden;
  }
  return hidden;
}

// Insert vertices farther than 3 cm from the wall's plane.
int off_wall_vertices(const Component& c, const rq::PlanarFillResult& r) {
  int off = 0;
  for (Eigen::Index i = 0; i < r.vertices.rows(); ++i)
    if (std::abs(r.vertices(i, 1) - c.wall_y) > 0.03) ++off;
  return off;
}

const std::vector<ChapelCase>& cases() {
  static const std::vector<ChapelCase> c = {
      {2, 0.40, 6}, {3, 0.30, 6}, {4, 0.55, 6}, {5, 0.45, 4}, {6, 0.35, 3},
  };
  return c;
}

std::vector<Component>& components() {
  static std::vector<Component> all = [] {
    std::vector<Component> v;
    for (const ChapelCase& c : cases()) v.push_back(component(c));
    return v;
  }();
  return all;
}

TEST(PlanarFillChapel, AutoFaceIsTheWallAndHidesNoScannedSurface) {
  for (size_t k = 0; k < cases().size(); ++k) {
    const Component& c = components()[k];
    SCOPED_TRACE(name_of(cases()[k]));
    ASSERT_GT(c.P.rows(), 1000);
    const rq::PlanarFillResult r = rq::planar_fill(c.P, c.C, c.MV, c.MF, c.S, fill_options());
    std::string verdicts;
    for (int f = 0; f < 6; ++f) verdicts += "\n  face " + std::to_string(f) + ": " + r.face_verdicts[size_t(f)];
    SCOPED_TRACE(verdicts);
    EXPECT_EQ(r.stations, int(c.S.rows()));
    ASSERT_GE(r.face, 0) << r.reason;
    EXPECT_NE(r.face_verdicts[size_t(r.face)].find("chosen"), std::string::npos) << r.face_verdicts[size_t(r.face)];
    EXPECT_GT(std::abs(r.plane_normal.y()), 0.99);
    EXPECT_LT(std::abs(r.plane_point.y() - c.wall_y), 0.03);
    ASSERT_GT(r.faces.rows(), 500);  // something of the hidden wall is filled
    EXPECT_EQ(off_wall_vertices(c, r), 0);
    const int hidden = hidden_points(c, r);
    EXPECT_LE(hidden, int(c.P.rows() / 1000)) << hidden << " of " << c.P.rows() << " scan points hidden";
    std::printf("  %s: face %d, %lld insert triangles, %d of %lld scan points hidden, %d cells trimmed\n",
                name_of(cases()[k]).c_str(), r.face, (long long)r.faces.rows(), hidden, (long long)c.P.rows(),
                r.trimmed_cells);
  }
}

TEST(PlanarFillChapel, SupportAloneHidesTheShelvesOnSomeChapels) {
  // Without stations the auto face is the one with most points near (the rule before the
  // visibility test): on these scenes it takes the shelves' front at least once, hiding
  // scanned crania. This is what the test above would catch.
  int wrong = 0;
  for (size_t k = 0; k < cases().size(); ++k) {
    const Component& c = components()[k];
    const rq::PlanarFillResult r = rq::planar_fill(c.P, c.C, c.MV, c.MF, fill_options());
    EXPECT_EQ(r.stations, 0);
    const int off = off_wall_vertices(c, r), hidden = hidden_points(c, r);
    if (off > 0 || hidden > c.P.rows() / 1000) ++wrong;
    std::printf("  %s, no stations: face %d, %d insert vertices off the wall, %d of %lld scan points hidden\n",
                name_of(cases()[k]).c_str(), r.face, off, hidden, (long long)c.P.rows());
  }
  EXPECT_GE(wrong, 1);
}

TEST(PlanarFillChapel, AskedForFrontFaceIsTrimmedToNothingHidden) {
  // The face asked for is kept, but the cells through which the stations saw the crania are
  // trimmed: what remains hides no scanned surface, and the result says how much was cut.
  const Component& c = components()[0];
  rq::PlanarFillOptions o = fill_options();
  rq::PlanarFillResult wall = rq::planar_fill(c.P, c.C, c.MV, c.MF, c.S, o);
  ASSERT_GE(wall.face, 0);
  ASSERT_LT(std::abs(wall.plane_point.y() - c.wall_y), 0.03);
  o.face = wall.face ^ 1;  // the opposite side of the box: the shelves' front
  rq::PlanarFillResult front = rq::planar_fill(c.P, c.C, c.MV, c.MF, c.S, o);
  EXPECT_EQ(front.face, o.face);
  EXPECT_GT(front.hiding_cells, 0);
  EXPECT_GE(front.trimmed_cells, front.hiding_cells);
  EXPECT_GT(front.trimmed_area, 0.1);
  EXPECT_NE(front.reason.find("trimmed"), std::string::npos) << front.reason;
  EXPECT_LE(hidden_points(c, front), int(c.P.rows() / 200));  // trimmed at cell resolution
  // without the test the same face hides many
  o.visibility = false;
  rq::PlanarFillResult blind = rq::planar_fill(c.P, c.C, c.MV, c.MF, c.S, o);
  EXPECT_EQ(blind.trimmed_cells, 0);
  EXPECT_GT(hidden_points(c, blind), int(c.P.rows() / 100));
}

TEST(PlanarFillChapel, ClearErrorsForTheNewOptions) {
  const Component& c = components()[0];
  rq::PlanarFillOptions o = fill_options();
  o.max_hiding_fraction = 1.5;
  EXPECT_THROW(rq::planar_fill(c.P, c.C, c.MV, c.MF, c.S, o), std::invalid_argument);
  o = fill_options();
  o.hiding_dilation = -1;
  EXPECT_THROW(rq::planar_fill(c.P, c.C, c.MV, c.MF, c.S, o), std::invalid_argument);
  RowMatX3f bad = c.S;
  bad(0, 0) = std::nanf("");
  EXPECT_THROW(rq::planar_fill(c.P, c.C, c.MV, c.MF, bad, fill_options()), std::invalid_argument);
}

}  // namespace
