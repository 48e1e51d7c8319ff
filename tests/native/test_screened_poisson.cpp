// Screened Poisson on analytic surfaces: a closed genus-0 sphere of the right radius, a genus-1
// torus, no non-manifold edge, identical output for 1 and 2 threads, trimming of the surface the
// solve invents over a gap, colours carried from the points, clear errors and cancellation.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>

#include "reliquary/mesh_index.h"
#include "reliquary/screened_poisson.h"
#include "test_helpers.h"

namespace {

using rq::RowMatX3f;
using rq::RowMatX3i;
using rq::RowMatX3u8;

constexpr double kPi = 3.14159265358979323846;

struct Cloud {
  RowMatX3f P, N;
  RowMatX3u8 C;
};

// Points uniformly on a sphere of radius `radius`, outward normals; red above z = 0, blue below.
// Points with z > zmax are left out (a gap the solve closes).
Cloud sphere(int n, unsigned seed, double radius = 1.0, double zmax = 2.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> pts;
  while (int(pts.size()) < n) {
    Eigen::Vector3d v(g(rng), g(rng), g(rng));
    v.normalize();
    if (v.z() > zmax) continue;
    pts.push_back(v);
  }
  Cloud c{RowMatX3f(n, 3), RowMatX3f(n, 3), RowMatX3u8(n, 3)};
  for (int i = 0; i < n; ++i) {
    c.P.row(i) = (radius * pts[size_t(i)]).cast<float>().transpose();
    c.N.row(i) = pts[size_t(i)].cast<float>().transpose();
    c.C.row(i) = pts[size_t(i)].z() > 0 ? Eigen::Matrix<uint8_t, 1, 3>(220, 30, 30) : Eigen::Matrix<uint8_t, 1, 3>(30, 30, 220);
  }
  return c;
}

Cloud torus(int n, unsigned seed, double R = 1.0, double r = 0.35) {
  rq::test::OrientedPoints t = rq::test::torus_points(n, seed, R, r);
  return {std::move(t.P), std::move(t.N), RowMatX3u8(0, 3)};
}

struct Topology {
  long long boundary_edges = 0, nonmanifold_edges = 0, inconsistent_edges = 0, components = 0;
  long long euler = 0;  // V - E + F over the vertices faces use
};

Topology topology(const RowMatX3i& F) {
  std::map<std::pair<int, int>, std::pair<int, int>> edges;  // undirected -> (faces, signed count)
  std::set<int> used;
  std::vector<int> parent;
  std::map<int, int> id;
  auto find = [&](int a) {
    while (parent[size_t(a)] != a) a = parent[size_t(a)] = parent[size_t(parent[size_t(a)])];
    return a;
  };
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      auto& e = edges[{std::min(a, b), std::max(a, b)}];
      e.first += 1;
      e.second += a < b ? 1 : -1;
      used.insert(a);
      if (!id.count(a)) {
        id[a] = int(parent.size());
        parent.push_back(int(parent.size()));
      }
    }
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 1; k < 3; ++k) {
      const int a = find(id[F(f, 0)]), b = find(id[F(f, k)]);
      if (a != b) parent[size_t(a)] = b;
    }
  Topology t;
  for (const auto& [e, v] : edges) {
    if (v.first == 1) ++t.boundary_edges;
    if (v.first > 2) ++t.nonmanifold_edges;
    if (v.first == 2 && v.second != 0) ++t.inconsistent_edges;
  }
  for (size_t i = 0; i < parent.size(); ++i)
    if (find(int(i)) == int(i)) ++t.components;
  t.euler = (long long)used.size() - (long long)edges.size() + (long long)F.rows();
  return t;
}

TEST(ScreenedPoisson, SphereIsClosedGenusZeroWithTheRightRadius) {
  const Cloud c = sphere(20000, 1);
  rq::ScreenedPoissonOptions o;
  o.depth = 6;
  const auto r = rq::screened_poisson(c.P, c.N, c.C, o);
  ASSERT_GT(r.faces.rows(), 1000);
  const Topology t = topology(r.faces);
  EXPECT_EQ(t.boundary_edges, 0);
  EXPECT_EQ(t.nonmanifold_edges, 0);
  EXPECT_EQ(t.inconsistent_edges, 0);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.euler, 2);  // genus 0
  double mean = 0, worst = 0;
  for (Eigen::Index i = 0; i < r.vertices.rows(); ++i) {
    const double e = std::abs(double(r.vertices.row(i).norm()) - 1.0);
    mean += e;
    worst = std::max(worst, e);
  }
  mean /= double(r.vertices.rows());
  // the finest cell is 2.2 / 64 = 0.034: the surface lies well within a cell of the truth
  EXPECT_LT(mean, 0.004) << "cell " << r.report.cell;
  EXPECT_LT(worst, 0.02);
  // outward orientation: the faces' normals point away from the centre
  double outward = 0;
  for (Eigen::Index f = 0; f < r.faces.rows(); ++f) {
    const Eigen::Vector3f a = r.vertices.row(r.faces(f, 0)), b = r.vertices.row(r.faces(f, 1)),
                          cc = r.vertices.row(r.faces(f, 2));
    outward += double((b - a).cross(cc - a).dot(a + b + cc));
  }
  EXPECT_GT(outward, 0);
}

TEST(ScreenedPoisson, TorusIsGenusOneAndManifold) {
  const Cloud c = torus(30000, 2);
  rq::ScreenedPoissonOptions o;
  o.depth = 6;
  const auto r = rq::screened_poisson(c.P, c.N, c.C, o);
  const Topology t = topology(r.faces);
  EXPECT_EQ(t.boundary_edges, 0);
  EXPECT_EQ(t.nonmanifold_edges, 0);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.euler, 0);  // genus 1
  EXPECT_EQ(r.colors.rows(), 0);
}

TEST(ScreenedPoisson, SameOutputForOneAndTwoThreads) {
  const Cloud c = torus(20000, 3);
  rq::ScreenedPoissonOptions o;
  o.depth = 6;
  rq::ScreenedPoissonResult a, b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    a = rq::screened_poisson(c.P, c.N, c.C, o);
  }
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    b = rq::screened_poisson(c.P, c.N, c.C, o);
  }
  ASSERT_EQ(a.vertices.rows(), b.vertices.rows());
  ASSERT_EQ(a.faces.rows(), b.faces.rows());
  EXPECT_TRUE(a.vertices == b.vertices);
  EXPECT_TRUE(a.faces == b.faces);
  EXPECT_TRUE(a.density == b.density);
}

TEST(ScreenedPoisson, TrimmingRemovesTheSurfaceFarFromTheData) {
  // No points above z = 0.6: the solve closes the gap with a cap no point supports.
  const Cloud c = sphere(20000, 4, 1.0, 0.6);
  rq::ScreenedPoissonOptions o;
  o.depth = 6;
  o.scale = 1.5;  // the cube must hold the cap the points leave out (it reaches z = 1)
  const auto full = rq::screened_poisson(c.P, c.N, c.C, o);
  EXPECT_EQ(topology(full.faces).boundary_edges, 0);
  long long cap = 0;
  for (Eigen::Index i = 0; i < full.vertices.rows(); ++i) cap += full.vertices(i, 2) > 0.8f;
  ASSERT_GT(cap, 50);  // the closed cap exists before trimming
  o.trim_quantile = 0.15;  // the gap is 20 % of the sphere's area
  const auto trimmed = rq::screened_poisson(c.P, c.N, c.C, o);
  long long cap_left = 0, data_side = 0;
  for (Eigen::Index i = 0; i < trimmed.vertices.rows(); ++i) {
    cap_left += trimmed.vertices(i, 2) > 0.8f;
    data_side += trimmed.vertices(i, 2) < 0.4f;
  }
  long long data_side_full = 0;
  for (Eigen::Index i = 0; i < full.vertices.rows(); ++i) data_side_full += full.vertices(i, 2) < 0.4f;
  EXPECT_EQ(cap_left, 0);
  EXPECT_GT(double(data_side), 0.99 * double(data_side_full));  // the supported surface stays
  EXPECT_GT(trimmed.report.trimmed_vertices, 0);
  EXPECT_EQ(topology(trimmed.faces).nonmanifold_edges, 0);
  EXPECT_GT(topology(trimmed.faces).boundary_edges, 0);  // the cap's rim is now open
}

TEST(ScreenedPoisson, TrimmingBySamplesRemovesTheCapWhateverItsShareOfVertices) {
  // The same gap, trimmed by the density the points themselves have: 1 % of the points is enough
  // to set a threshold under which the whole unsupported cap goes (trim_quantile needs the cap's
  // share of the vertices, 15 % above), while the surface through the points stays.
  const Cloud c = sphere(20000, 4, 1.0, 0.6);
  rq::ScreenedPoissonOptions o;
  o.depth = 6;
  o.scale = 1.5;
  const auto full = rq::screened_poisson(c.P, c.N, c.C, o);
  o.trim_sample_quantile = 0.01;
  const auto trimmed = rq::screened_poisson(c.P, c.N, c.C, o);
  EXPECT_GT(trimmed.report.sample_trim_threshold, 0.0);
  EXPECT_EQ(trimmed.report.trim_threshold, trimmed.report.sample_trim_threshold);
  long long cap_left = 0, data_side = 0, data_side_full = 0;
  for (Eigen::Index i = 0; i < trimmed.vertices.rows(); ++i) {
    cap_left += trimmed.vertices(i, 2) > 0.8f;
    data_side += trimmed.vertices(i, 2) < 0.4f;
  }
  for (Eigen::Index i = 0; i < full.vertices.rows(); ++i) data_side_full += full.vertices(i, 2) < 0.4f;
  EXPECT_EQ(cap_left, 0);
  EXPECT_GT(double(data_side), 0.99 * double(data_side_full));
  EXPECT_EQ(topology(trimmed.faces).nonmanifold_edges, 0);
  // the vertex quantile of the same value leaves most of the cap
  o.trim_sample_quantile = 0;
  o.trim_quantile = 0.01;
  const auto by_vertices = rq::screened_poisson(c.P, c.N, c.C, o);
  long long cap_vertices = 0;
  for (Eigen::Index i = 0; i < by_vertices.vertices.rows(); ++i) cap_vertices += by_vertices.vertices(i, 2) > 0.8f;
  EXPECT_GT(cap_vertices, 50);
}

TEST(ScreenedPoisson, MarchingCubesMakesAboutAThirdOfTheTetrahedraTriangles) {
  // Both extractions are closed, edge-manifold and genus 0 on the sphere; the cubes' mesh has
  // well under half the triangles and lies as close to the points.
  rq::ScreenedPoissonOptions cube_options, tet_options;
  cube_options.depth = tet_options.depth = 6;
  tet_options.tetrahedra = true;
  const Cloud c = sphere(20000, 6);
  const auto cubes = rq::screened_poisson(c.P, c.N, c.C, cube_options);
  const auto tets = rq::screened_poisson(c.P, c.N, c.C, tet_options);
  auto closed_genus_zero = [](const RowMatX3i& F) {
    const Topology t = topology(F);
    return t.boundary_edges == 0 && t.nonmanifold_edges == 0 && t.inconsistent_edges == 0 && t.euler == 2;
  };
  EXPECT_TRUE(closed_genus_zero(cubes.faces));
  EXPECT_TRUE(closed_genus_zero(tets.faces));
  EXPECT_LT(double(cubes.faces.rows()), 0.45 * double(tets.faces.rows()));
  auto mean_error = [](const rq::ScreenedPoissonResult& r) {
    double s = 0;
    for (Eigen::Index i = 0; i < r.vertices.rows(); ++i) s += std::abs(double(r.vertices.row(i).norm()) - 1.0);
    return s / double(r.vertices.rows());
  };
  EXPECT_LT(mean_error(cubes), 1.2 * mean_error(tets));
}

TEST(ScreenedPoisson, ATangledFieldStillGivesAnEdgeManifoldMesh) {
  // Two-sided sheets of points a cell or two apart, with noise of a cell and strong screening:
  // chi is full of saddles, where marching cubes meets ambiguous faces and tunnels. A plain fan
  // over a cell's cycle could draw the same chord as the cell across a face (an edge of four
  // triangles); the mesh must stay edge-manifold.
  for (const int variant : {0, 2}) {  // with a plain fan: 16 and 24 non-manifold edges
    std::mt19937 rng(11 + variant);
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    std::normal_distribution<float> g;
    const int depth = 6, n = 40000;
    const float cell = 2.2f / float(1 << depth);
    Cloud c{RowMatX3f(n, 3), RowMatX3f(n, 3), RowMatX3u8(0, 3)};
    for (int i = 0; i < n; ++i) {
      const int sheet = i % 6;
      const float z = float(sheet / 2) * (variant + 1) * cell + (variant == 2 ? 0.f : cell * g(rng));
      c.P.row(i) << u(rng), u(rng), z + (variant == 2 ? 0.7f * cell * g(rng) : 0.f);
      c.N.row(i) << 0.2f * g(rng), 0.2f * g(rng), sheet % 2 ? 1.f : -1.f;
    }
    rq::ScreenedPoissonOptions o;
    o.depth = depth;
    o.point_weight = 64;
    const auto r = rq::screened_poisson(c.P, c.N, c.C, o);
    ASSERT_GT(r.faces.rows(), 1000);
    const Topology t = topology(r.faces);
    EXPECT_EQ(t.nonmanifold_edges, 0) << "variant " << variant;
    EXPECT_EQ(t.inconsistent_edges, 0) << "variant " << variant;
  }
}

TEST(ScreenedPoisson, AThinRodOnAFloorKeepsItsShape) {
  // A rod one finest cell in radius lying on a one-sided floor (a bone on a shelf): the screening
  // (alpha 2^d at depth d) must keep it. With the finest level's screening as weak as a constant
  // alpha made it (point_weight 4 / 2^7 here) only 27 % of the rod's points were within half a
  // cell of a mesh vertex (19 % within half a cell of the surface, marching cubes).
  const int depth = 7;
  const double cell = 1.1 / double(1 << depth), r = cell;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int nf = 20000, nr = 3000;
  Cloud c{RowMatX3f(nf + nr, 3), RowMatX3f(nf + nr, 3), RowMatX3u8(0, 3)};
  for (int i = 0; i < nf; ++i) {
    c.P.row(i) << float(u(rng) - 0.5), float(u(rng) - 0.5), 0.f;
    c.N.row(i) << 0.f, 0.f, 1.f;
  }
  for (int i = nf; i < nf + nr; ++i) {
    const double a = 2 * kPi * u(rng), x = 0.8 * u(rng) - 0.4;
    c.P.row(i) << float(x), float(r * std::cos(a)), float(0.05 + r * std::sin(a));
    c.N.row(i) << 0.f, float(std::cos(a)), float(std::sin(a));
  }
  // Both extractions (marching cubes, the default; six tetrahedra per cell): points within half
  // a cell of the surface (point-to-triangle distance).
  for (const bool tetrahedra : {false, true}) {
    rq::ScreenedPoissonOptions o;
    o.depth = depth;
    o.tetrahedra = tetrahedra;
    const auto res = rq::screened_poisson(c.P, c.N, c.C, o);
    const rq::MeshIndex index(res.vertices, res.faces);
    const auto closest = index.closest_points(c.P.bottomRows(nr));
    int covered = 0;
    for (int i = 0; i < nr; ++i) covered += closest.distances[i] < 0.5 * cell;
    EXPECT_GT(double(covered) / nr, 0.9) << (tetrahedra ? "tetrahedra" : "cubes");
    EXPECT_EQ(topology(res.faces).nonmanifold_edges, 0);
  }
}

TEST(ScreenedPoisson, ColoursComeFromTheNearestPoints) {
  const Cloud c = sphere(20000, 5);
  rq::ScreenedPoissonOptions o;
  o.depth = 6;
  const auto r = rq::screened_poisson(c.P, c.N, c.C, o);
  ASSERT_EQ(r.colors.rows(), r.vertices.rows());
  long long checked = 0, right = 0;
  for (Eigen::Index i = 0; i < r.vertices.rows(); ++i) {
    const float z = r.vertices(i, 2);
    if (std::abs(z) < 0.1f) continue;
    ++checked;
    right += (z > 0) == (r.colors(i, 0) > r.colors(i, 2));
  }
  ASSERT_GT(checked, 100);
  EXPECT_EQ(right, checked);
}

TEST(ScreenedPoisson, SpacingPicksTheDepth) {
  const Cloud c = sphere(5000, 6);
  rq::ScreenedPoissonOptions o;
  o.spacing = 0.04;  // cube side 2.2 -> 2.2 / 2^6 = 0.034 <= 0.04 < 2.2 / 2^5
  const auto r = rq::screened_poisson(c.P, c.N, c.C, o);
  EXPECT_EQ(r.report.depth, 6);
  EXPECT_LE(r.report.cell, 0.04);
}

TEST(ScreenedPoisson, BadInputIsRejectedWithAReason) {
  const Cloud c = sphere(1000, 7);
  rq::ScreenedPoissonOptions o;
  o.depth = 5;
  auto msg = [&](const RowMatX3f& P, const RowMatX3f& N, const RowMatX3u8& C, const rq::ScreenedPoissonOptions& oo) {
    try {
      rq::screened_poisson(P, N, C, oo);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(msg(c.P, c.N.topRows(10), c.C, o).find("normals: expected (1000, 3)"), std::string::npos);
  EXPECT_NE(msg(c.P, c.N, c.C.topRows(3), o).find("colors"), std::string::npos);
  RowMatX3f bad = c.P;
  bad(17, 1) = NAN;
  EXPECT_NE(msg(bad, c.N, c.C, o).find("row 17"), std::string::npos);
  EXPECT_NE(msg(c.P, RowMatX3f::Zero(1000, 3), c.C, o).find("normal"), std::string::npos);
  EXPECT_NE(msg(RowMatX3f(0, 3), RowMatX3f(0, 3), RowMatX3u8(0, 3), o).find("at least 1 point"), std::string::npos);
  rq::ScreenedPoissonOptions deep = o;
  deep.depth = 12;
  EXPECT_NE(msg(c.P, c.N, c.C, deep).find("depth must be in 1..11, got 12"), std::string::npos);
  rq::ScreenedPoissonOptions trim = o;
  trim.trim_quantile = 1.0;
  EXPECT_NE(msg(c.P, c.N, c.C, trim).find("trim_quantile"), std::string::npos);
  rq::ScreenedPoissonOptions fine = o;
  fine.depth = 8;
  fine.spacing = 1e-6;
  EXPECT_NE(msg(c.P, c.N, c.C, fine).find("at most depth 11"), std::string::npos);
}

TEST(ScreenedPoisson, ProgressRisesAndCancelStops) {
  const Cloud c = sphere(10000, 8);
  rq::ScreenedPoissonOptions o;
  o.depth = 6;
  std::vector<float> seen;
  rq::screened_poisson(c.P, c.N, c.C, o, [&](float f) { seen.push_back(f); return true; });
  ASSERT_GT(seen.size(), 10u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_FLOAT_EQ(seen.back(), 1.f);
  int calls = 0;
  EXPECT_THROW(rq::screened_poisson(c.P, c.N, c.C, o, [&](float) { return ++calls < 8; }), rq::Cancelled);
  EXPECT_EQ(calls, 8);
}

}  // namespace
