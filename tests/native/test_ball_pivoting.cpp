// Ball pivoting on analytic surfaces: closed sphere, disc, noisy cube, hole closing with a larger
// ball, determinism over runs and thread counts, and clear errors on degenerate input.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <functional>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "reliquary/ball_pivoting.h"
#include "test_helpers.h"

namespace {

using rq::RowMatX3f;
using rq::RowMatX3i;

struct Cloud {
  RowMatX3f P, N;
};

constexpr double kPi = 3.14159265358979323846;

// Points uniformly at random on the unit sphere (analytic outward normals).
Cloud sphere(int n, unsigned seed, double radius = 1.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Cloud c{RowMatX3f(n, 3), RowMatX3f(n, 3)};
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d v(g(rng), g(rng), g(rng));
    v.normalize();
    c.P.row(i) = (radius * v).cast<float>().transpose();
    c.N.row(i) = v.cast<float>().transpose();
  }
  return c;
}

// Torus with major radius R, minor radius r, area-uniform samples.
Cloud torus(int n, unsigned seed, double R = 1.0, double r = 0.35) {
  rq::test::OrientedPoints t = rq::test::torus_points(n, seed, R, r);
  return {std::move(t.P), std::move(t.N)};
}

struct MeshStats {
  long long vertices = 0, edges = 0, faces = 0;
  long long boundary_edges = 0, nonmanifold_edges = 0, inconsistent_edges = 0;
  long long nonmanifold_vertices = 0, duplicate_faces = 0, degenerate_faces = 0;
  long long boundary_loops = 0;
  long long euler() const { return vertices - edges + faces; }
};

// Independent check of the output: counts per undirected and directed edge, fans per vertex.
MeshStats stats(const RowMatX3i& F, int nv) {
  MeshStats s;
  s.faces = F.rows();
  std::map<std::pair<int, int>, int> undirected, directed;
  std::set<std::array<int, 3>> unique;
  std::vector<std::vector<int>> vf(nv);
  for (int f = 0; f < F.rows(); ++f) {
    std::array<int, 3> t{F(f, 0), F(f, 1), F(f, 2)};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) ++s.degenerate_faces;
    std::array<int, 3> sorted = t;
    std::sort(sorted.begin(), sorted.end());
    if (!unique.insert(sorted).second) ++s.duplicate_faces;
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++undirected[{std::min(a, b), std::max(a, b)}];
      ++directed[{a, b}];
      vf[a].push_back(f);
    }
  }
  s.edges = (long long)undirected.size();
  for (auto& [e, c] : undirected) {
    if (c == 1) ++s.boundary_edges;
    if (c > 2) ++s.nonmanifold_edges;
  }
  for (auto& [e, c] : directed)
    if (c > 1) ++s.inconsistent_edges;
  for (int v = 0; v < nv; ++v) {
    if (vf[v].empty()) continue;
    ++s.vertices;
    // Fans: faces around v connected through shared edges (v, x).
    const int d = int(vf[v].size());
    std::vector<int> parent(d);
    for (int i = 0; i < d; ++i) parent[i] = i;
    std::function<int(int)> root = [&](int x) { return parent[x] == x ? x : parent[x] = root(parent[x]); };
    for (int i = 0; i < d; ++i)
      for (int j = i + 1; j < d; ++j) {
        int shared = 0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            if (F(vf[v][i], a) == F(vf[v][j], b) && F(vf[v][i], a) != v) ++shared;
        if (shared) parent[root(i)] = root(j);
      }
    int fans = 0;
    for (int i = 0; i < d; ++i) fans += root(i) == i;
    if (fans > 1) ++s.nonmanifold_vertices;
  }
  // Boundary loops: follow boundary edges (valid when the mesh is manifold).
  std::map<int, std::vector<int>> next;
  for (auto& [e, c] : directed)
    if (!directed.count({e.second, e.first})) next[e.first].push_back(e.second);
  std::set<std::pair<int, int>> seen;
  for (auto& [a, bs] : next)
    for (int b : bs) {
      if (seen.count({a, b})) continue;
      ++s.boundary_loops;
      int x = a, y = b;
      while (!seen.count({x, y})) {
        seen.insert({x, y});
        auto it = next.find(y);
        if (it == next.end()) break;
        x = y;
        y = it->second.front();
      }
    }
  return s;
}

void expect_manifold(const MeshStats& s) {
  EXPECT_EQ(s.nonmanifold_edges, 0);
  EXPECT_EQ(s.inconsistent_edges, 0);
  EXPECT_EQ(s.nonmanifold_vertices, 0);
  EXPECT_EQ(s.duplicate_faces, 0);
  EXPECT_EQ(s.degenerate_faces, 0);
}

// Every face agrees with its vertices' normals.
long long flipped_faces(const Cloud& c, const RowMatX3i& F) {
  long long bad = 0;
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3f a = c.P.row(F(f, 0)), b = c.P.row(F(f, 1)), d = c.P.row(F(f, 2));
    const Eigen::Vector3f n = (b - a).cross(d - a);
    for (int k = 0; k < 3; ++k)
      if (n.dot(c.N.row(F(f, k)).transpose()) <= 0) ++bad;
  }
  return bad;
}

// A square patch of the plane z = 0 (jittered grid), normals +z.
Cloud plane(int side, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  Cloud c{RowMatX3f(side * side, 3), RowMatX3f(side * side, 3)};
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const int i = y * side + x;
      c.P.row(i) << float((x + u(rng)) / side), float((y + u(rng)) / side), 0.f;
      c.N.row(i) << 0.f, 0.f, 1.f;
    }
  return c;
}

// The surface of the cube [-1, 1]^3, uniform by area, with Gaussian noise along the face normal
// (face normals, as a scanner's normal estimate would give on flat faces).
Cloud noisy_cube(int n, unsigned seed, double sigma) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> face(0, 5);
  std::normal_distribution<double> g(0.0, sigma);
  Cloud c{RowMatX3f(n, 3), RowMatX3f(n, 3)};
  for (int i = 0; i < n; ++i) {
    const int f = face(rng), axis = f / 2;
    const double side = f % 2 ? 1.0 : -1.0;
    Eigen::Vector3d p(u(rng), u(rng), u(rng)), nn = Eigen::Vector3d::Zero();
    p[axis] = side + g(rng);
    nn[axis] = side;
    c.P.row(i) = p.cast<float>().transpose();
    c.N.row(i) = nn.cast<float>().transpose();
  }
  return c;
}

rq::BallPivotingResult run(const Cloud& c, std::vector<double> radii, int points_per_block = 20000) {
  rq::BallPivotingOptions o;
  o.radii = std::move(radii);
  o.points_per_block = points_per_block;
  return rq::ball_pivoting(c.P, c.N, o);
}

}  // namespace

TEST(BallPivoting, SphereIsClosedAndOutward) {
  const Cloud c = sphere(20000, 1);
  const auto r = run(c, {2.0, 4.0, 8.0});
  const MeshStats s = stats(r.faces, int(c.P.rows()));
  expect_manifold(s);
  EXPECT_EQ(s.boundary_edges, 0);
  EXPECT_EQ(s.euler(), 2);
  EXPECT_EQ(r.report.boundary_edges, 0);
  EXPECT_EQ(flipped_faces(c, r.faces), 0);
  long long inward = 0;  // each face's normal points away from the centre
  for (int f = 0; f < r.faces.rows(); ++f) {
    const Eigen::Vector3f a = c.P.row(r.faces(f, 0)), b = c.P.row(r.faces(f, 1)), d = c.P.row(r.faces(f, 2));
    if ((b - a).cross(d - a).dot(a + b + d) <= 0) ++inward;
  }
  EXPECT_EQ(inward, 0);
  EXPECT_EQ(s.vertices, 20000);  // random samples, no duplicates: every point is a vertex
  EXPECT_EQ(r.report.unused_points, 0);
  // Mean nearest-neighbour distance of a Poisson process of density n / area: 0.5 / sqrt(density).
  EXPECT_NEAR(r.report.mean_spacing, 0.5 * std::sqrt(4 * kPi / 20000), 0.05 * r.report.mean_spacing);
  EXPECT_EQ(r.report.passes, 3);
  ASSERT_EQ(r.report.radii.size(), 3u);
  EXPECT_NEAR(r.report.radii[2], 8.0 * r.report.mean_spacing, 1e-12);
  EXPECT_EQ(r.report.faces, r.faces.rows());
  EXPECT_GT(r.report.blocks, 0);
}

TEST(BallPivoting, LargerBallClosesHolesTheSmallerLeft) {
  const Cloud c = sphere(20000, 2);
  const auto small = run(c, {2.0});
  const auto both = run(c, {2.0, 8.0});
  const MeshStats s1 = stats(small.faces, 20000), s2 = stats(both.faces, 20000);
  expect_manifold(s1);
  expect_manifold(s2);
  EXPECT_GT(s1.boundary_edges, 100);  // random sampling leaves gaps wider than a 2r ball
  EXPECT_EQ(s2.boundary_edges, 0);
  EXPECT_EQ(s2.euler(), 2);
  ASSERT_EQ(both.report.faces_per_pass.size(), 2u);
  EXPECT_EQ(both.report.faces_per_pass[0], small.report.faces_per_pass[0]);  // pass 1 is the same
  EXPECT_GT(both.report.faces_per_pass[1], 0);
  EXPECT_GT(s2.faces, s1.faces);
}

TEST(BallPivoting, PlanePatchIsADisc) {
  const Cloud c = plane(120, 3);
  const auto r = run(c, {2.0, 3.0}, 3000);  // several slabs: the disc crosses their borders
  const MeshStats s = stats(r.faces, int(c.P.rows()));
  expect_manifold(s);
  EXPECT_EQ(s.boundary_loops, 1);
  EXPECT_EQ(s.euler(), 1);
  EXPECT_EQ(flipped_faces(c, r.faces), 0);
  EXPECT_GT(r.report.blocks, 1);
  EXPECT_GT(s.vertices, 120 * 120 * 99 / 100);
  // The boundary is the square's outline: about 4 * 120 edges.
  EXPECT_GT(s.boundary_edges, 4 * 80);
  EXPECT_LT(s.boundary_edges, 4 * 130);
  for (int f = 0; f < r.faces.rows(); ++f) {  // counter-clockwise seen from +z
    const Eigen::Vector3f a = c.P.row(r.faces(f, 0)), b = c.P.row(r.faces(f, 1)), d = c.P.row(r.faces(f, 2));
    ASSERT_GT((b - a).cross(d - a).z(), 0.f);
  }
}

// A vertical wall: each grid column holds dozens of cells (the searched-column path of the grid),
// and one slab's front queue outgrows the part it drops once processed.
TEST(BallPivoting, VerticalWallIsADiscForAnySlabsAndThreads) {
  Cloud c = plane(120, 4);
  for (int i = 0; i < c.P.rows(); ++i) {
    const float x = c.P(i, 0), z = c.P(i, 1);
    c.P.row(i) << x, 0.f, z;  // the patch in the plane y = 0
    c.N.row(i) << 0.f, -1.f, 0.f;
  }
  rq::BallPivotingResult seq, one, two;
  seq = run(c, {2.0, 3.0}, 0);
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = run(c, {2.0, 3.0}, 2000);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = run(c, {2.0, 3.0}, 2000);
  }
  EXPECT_EQ(seq.report.blocks, 1);
  EXPECT_GT(one.report.blocks, 3);
  EXPECT_TRUE(one.faces == two.faces);
  for (const auto* r : {&seq, &one}) {
    const MeshStats s = stats(r->faces, int(c.P.rows()));
    expect_manifold(s);
    EXPECT_EQ(s.boundary_loops, 1);
    EXPECT_EQ(s.euler(), 1);
    EXPECT_EQ(flipped_faces(c, r->faces), 0);
    EXPECT_GT(s.vertices, 120 * 120 * 99 / 100);
    EXPECT_GT(s.boundary_edges, 4 * 80);
    EXPECT_LT(s.boundary_edges, 4 * 130);
    EXPECT_EQ(r->report.boundary_edges, s.boundary_edges);
  }
}

TEST(BallPivoting, NoisyCubeIsManifold) {
  // 30k points on a 2 m cube, spacing ~1 cm, noise sigma 3 mm, 1% outliers off the surface.
  Cloud c = noisy_cube(30000, 4, 0.003);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int i = 0; i < 300; ++i) c.P.row(i * 97) << float(u(rng)), float(u(rng)), float(u(rng));  // mixed pixels
  const auto r = run(c, {2.0, 4.0, 8.0}, 5000);
  const MeshStats s = stats(r.faces, int(c.P.rows()));
  expect_manifold(s);
  EXPECT_EQ(flipped_faces(c, r.faces), 0);
  EXPECT_GT(s.faces, 50000);
  EXPECT_GT(s.vertices, 27000);  // points below the noisy surface stay under the ball
  EXPECT_EQ(r.report.boundary_edges, s.boundary_edges);
  // Min component clean-up drops the specks the outliers make.
  rq::BallPivotingOptions o;
  o.radii = {2.0, 4.0, 8.0};
  o.points_per_block = 5000;
  o.min_component_faces = 100;
  const auto cleaned = rq::ball_pivoting(c.P, c.N, o);
  const MeshStats sc = stats(cleaned.faces, int(c.P.rows()));
  expect_manifold(sc);
  EXPECT_EQ(sc.faces + cleaned.report.dropped_component_faces, s.faces);
  EXPECT_EQ(cleaned.report.dropped_components > 0, cleaned.report.dropped_component_faces > 0);
}

TEST(BallPivoting, IdenticalAcrossRunsAndThreadCounts) {
  const Cloud c = torus(30000, 6);
  rq::BallPivotingResult one, two, again;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = run(c, {2.0, 4.0}, 4000);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = run(c, {2.0, 4.0}, 4000);
    again = run(c, {2.0, 4.0}, 4000);
  }
  EXPECT_GT(one.report.blocks, 2);
  ASSERT_EQ(one.faces.rows(), two.faces.rows());
  EXPECT_TRUE(one.faces == two.faces);
  EXPECT_TRUE(two.faces == again.faces);
  EXPECT_EQ(one.report.faces_per_pass, two.report.faces_per_pass);
  EXPECT_EQ(one.report.mean_spacing, two.report.mean_spacing);
  const MeshStats s = stats(one.faces, 30000);
  expect_manifold(s);
  EXPECT_EQ(flipped_faces(c, one.faces), 0);
  EXPECT_LT(s.boundary_edges, 200);  // a torus: closes up to a few small holes
}

TEST(BallPivoting, SlabsAgreeWithSequential) {
  // The decomposition changes the order of work, not the quality: both are manifold and close.
  const Cloud c = torus(30000, 7);
  const auto seq = run(c, {2.0, 4.0, 8.0}, 0);
  const auto par = run(c, {2.0, 4.0, 8.0}, 3000);
  EXPECT_EQ(seq.report.blocks, 1);
  EXPECT_GT(par.report.blocks, 3);
  const MeshStats a = stats(seq.faces, 30000), b = stats(par.faces, 30000);
  expect_manifold(a);
  expect_manifold(b);
  EXPECT_EQ(a.boundary_edges, 0);
  EXPECT_EQ(b.boundary_edges, 0);
  EXPECT_EQ(a.euler(), 0);  // genus 1
  EXPECT_EQ(b.euler(), 0);
}

TEST(BallPivoting, DuplicatesAndZeroNormalsAreSkipped) {
  Cloud c = sphere(5000, 8);
  Cloud d{RowMatX3f(5100, 3), RowMatX3f(5100, 3)};
  d.P.topRows(5000) = c.P;
  d.N.topRows(5000) = c.N;
  d.P.bottomRows(100) = c.P.topRows(100);  // exact duplicates
  d.N.bottomRows(100) = c.N.topRows(100);
  d.N.row(7).setZero();
  d.N(8, 0) = std::nanf("");
  const auto r = run(d, {2.0, 4.0, 8.0});
  const MeshStats s = stats(r.faces, 5100);
  expect_manifold(s);
  EXPECT_EQ(r.report.unusable_normals, 2);
  EXPECT_GE(r.report.unused_points, 100);  // 2 without normals + one of each other duplicate pair
  for (int f = 0; f < r.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(r.faces(f, k) != 7 && r.faces(f, k) != 8);
}

TEST(BallPivoting, DegenerateInputThrows) {
  const Cloud c = sphere(1000, 9);
  auto expect_error = [](const RowMatX3f& P, const RowMatX3f& N, rq::BallPivotingOptions o, const char* needle) {
    try {
      rq::ball_pivoting(P, N, o);
      ADD_FAILURE() << "no exception, expected: " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  rq::BallPivotingOptions o;
  expect_error(c.P.topRows(2), c.N.topRows(2), o, "at least 3 points, got 2");
  expect_error(c.P, c.N.topRows(10), o, "expected 1000 normals");
  RowMatX3f nanp = c.P;
  nanp(3, 1) = std::nanf("");
  expect_error(nanp, c.N, o, "NaN");
  RowMatX3f same = RowMatX3f::Constant(50, 3, 1.f);
  expect_error(same, c.N.topRows(50), o, "coincide");
  RowMatX3f line(50, 3);
  for (int i = 0; i < 50; ++i) line.row(i) << float(i), 2.f * float(i), 0.f;
  expect_error(line, c.N.topRows(50), o, "collinear");
  expect_error(c.P, RowMatX3f::Zero(1000, 3), o, "usable");
  rq::BallPivotingOptions bad = o;
  bad.radii = {0.0};
  expect_error(c.P, c.N, bad, "must be > 0");
  bad.radii = {-1.0};
  expect_error(c.P, c.N, bad, "must be > 0");
  bad.radii = {4.0, 2.0};
  expect_error(c.P, c.N, bad, "strictly increasing");
  bad.radii = {};
  expect_error(c.P, c.N, bad, "at least one radius");
  bad = o;
  bad.radii_abs = {5.0};
  expect_error(c.P, c.N, bad, "larger than the bounding box diagonal");
  bad.radii_abs = {1e-9};
  expect_error(c.P, c.N, bad, "below 1e-6 of the bounding box");
  bad.radii_abs = {};
  bad.radii = {150.0};
  const Cloud dense = sphere(30000, 12);  // 150r fits in its bounding box
  expect_error(dense.P, dense.N, bad, "at most 100r");
  bad = o;
  bad.min_component_faces = -1;
  expect_error(c.P, c.N, bad, "min_component_faces");
}

TEST(BallPivoting, TinyBallGivesEmptyMeshWithMessage) {
  const Cloud c = sphere(2000, 10);
  const auto r = run(c, {0.05});
  EXPECT_EQ(r.faces.rows(), 0);
  EXPECT_NE(r.report.message.find("no triangle found"), std::string::npos);
  EXPECT_EQ(r.report.unused_points, 2000);
}

TEST(BallPivoting, ProgressIsMonotoneAndCancels) {
  const Cloud c = sphere(5000, 11);
  rq::BallPivotingOptions o;
  o.points_per_block = 1000;
  std::vector<float> seen;
  rq::ball_pivoting(c.P, c.N, o, [&](float f) {
    seen.push_back(f);
    return true;
  });
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen.front(), 0.f);
  EXPECT_EQ(seen.back(), 1.f);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  int calls = 0;
  EXPECT_THROW(rq::ball_pivoting(c.P, c.N, o, [&](float) { return ++calls < 2; }), rq::Cancelled);
}
