// The evaluator: known answers on spheres and the chapel truth, topology counts, sampling.
#include <gtest/gtest.h>

#include "../../native/src/detail/sphere_mesh.h"
#include "reliquary/evaluate.h"
#include "reliquary/tls_simulator.h"

namespace {

using rq::RowMatX3f;
using rq::RowMatX3i;

// Octahedron refined and pushed to a sphere of radius r (closed, manifold).
void sphere(float r, int levels, RowMatX3f& V, RowMatX3i& F) {
  std::vector<Eigen::Vector3f> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<Eigen::Vector3i> f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  rq::detail::subdivide_sphere(v, f, levels);
  V.resize(v.size(), 3);
  F.resize(f.size(), 3);
  for (size_t i = 0; i < v.size(); ++i) V.row(i) = r * v[i].normalized().transpose();
  for (size_t i = 0; i < f.size(); ++i) F.row(i) = f[i].transpose();
}

rq::EvaluateOptions opts(double tau, int64_t samples = 50000) {
  rq::EvaluateOptions o;
  o.tau = tau;
  o.samples = samples;
  return o;
}

TEST(Evaluate, TruthAgainstItselfIsPerfect) {
  rq::ChapelParameters p;
  p.bones_per_box = 100;
  p.cranium_subdivisions = 1;
  p.grid = 0.2;
  const auto scene = rq::generate_chapel(p, 1);
  const auto& m = scene.mesh;
  const auto e = rq::evaluate_reconstruction(m.vertices, m.faces, m.vertices, m.faces, RowMatX3f(0, 3), opts(0.005, 30000));
  EXPECT_DOUBLE_EQ(e.precision, 1.0);
  EXPECT_DOUBLE_EQ(e.recall, 1.0);
  EXPECT_DOUBLE_EQ(e.fscore, 1.0);
  EXPECT_LT(e.chamfer, 1e-6);
  EXPECT_LT(e.hausdorff, 1e-5);
  EXPECT_FALSE(e.visibility_known);

  // Every surface moved 2 tau along its vertex normals (parts never share vertices, so each
  // piece moves rigidly off itself): almost nothing stays within tau.
  RowMatX3f N = RowMatX3f::Zero(m.vertices.rows(), 3);
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    const Eigen::RowVector3f a = m.vertices.row(m.faces(f, 0)), b = m.vertices.row(m.faces(f, 1)),
                             c = m.vertices.row(m.faces(f, 2));
    const Eigen::RowVector3f n = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k) N.row(m.faces(f, k)) += n;
  }
  N.rowwise().normalize();
  const RowMatX3f shifted = m.vertices + 2 * 0.005f * N;
  const auto s = rq::evaluate_reconstruction(shifted, m.faces, m.vertices, m.faces, RowMatX3f(0, 3), opts(0.005));
  EXPECT_LT(s.fscore, 0.1);
  EXPECT_NEAR(s.chamfer, 0.01, 0.002);
}

TEST(Evaluate, OffsetSphereScoresZeroAndDistancesAreExact) {
  RowMatX3f A, B;
  RowMatX3i F, G;
  sphere(1.0f, 5, A, F);
  sphere(1.02f, 5, B, G);
  const auto e = rq::evaluate_reconstruction(B, G, A, F, RowMatX3f(0, 3), opts(0.01));
  EXPECT_EQ(e.fscore, 0.0);
  EXPECT_NEAR(e.chamfer, 0.02, 0.002);
  EXPECT_NEAR(e.hausdorff, 0.02, 0.003);
  const auto t = rq::evaluate_reconstruction(B, G, A, F, RowMatX3f(0, 3), opts(0.03));
  EXPECT_DOUBLE_EQ(t.fscore, 1.0);
  EXPECT_EQ(e.reconstruction.boundary_edges, 0);
  EXPECT_EQ(e.reconstruction.nonmanifold_edges, 0);
  EXPECT_EQ(e.reconstruction.components, 1);
}

TEST(Evaluate, HalfTheTruthGivesHalfRecallAndVisibilityFromScanPoints) {
  RowMatX3f A;
  RowMatX3i F;
  sphere(1.0f, 5, A, F);
  // Reconstruction: the upper hemisphere only (faces with all z >= 0).
  std::vector<int> keep;
  for (int f = 0; f < F.rows(); ++f)
    if (A(F(f, 0), 2) >= 0 && A(F(f, 1), 2) >= 0 && A(F(f, 2), 2) >= 0) keep.push_back(f);
  RowMatX3i H(keep.size(), 3);
  for (size_t i = 0; i < keep.size(); ++i) H.row(i) = F.row(keep[i]);
  const auto e = rq::evaluate_reconstruction(A, H, A, F, RowMatX3f(0, 3), opts(0.01));
  EXPECT_DOUBLE_EQ(e.precision, 1.0);
  EXPECT_NEAR(e.recall, 0.5, 0.02);
  EXPECT_GT(e.reconstruction.boundary_edges, 0);
  // A "scan" that saw only the upper hemisphere: recall over the visible truth is ~1 and
  // the lower half is reported unseen.
  RowMatX3f scan = rq::sample_surface(A, H, 20000, 5).points;
  auto o = opts(0.01);
  o.visibility_radius = 0.03;  // above the scan's point spacing (about 2 cm)
  const auto v = rq::evaluate_reconstruction(A, H, A, F, scan, o);
  EXPECT_TRUE(v.visibility_known);
  EXPECT_GT(v.recall, 0.97);
  EXPECT_NEAR(v.unseen_fraction, 0.5, 0.03);
  EXPECT_LT(v.unseen_covered, 0.05);
  EXPECT_NEAR(v.recall_all, 0.5, 0.02);
}

TEST(Evaluate, EmptyAndNonManifoldMeshes) {
  RowMatX3f A;
  RowMatX3i F;
  sphere(1.0f, 2, A, F);
  try {
    rq::evaluate_reconstruction(A, RowMatX3i(0, 3), A, F, RowMatX3f(0, 3), opts(0.01));
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
  }
  // Three triangles on one edge: non-manifold, measured.
  RowMatX3f V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0.5f, 1, 0, 0.5f, -1, 0, 0.5f, 0, 1;
  RowMatX3i T(3, 3);
  T << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const auto t = rq::mesh_topology(V, T);
  EXPECT_EQ(t.nonmanifold_edges, 1);
  EXPECT_EQ(t.boundary_edges, 6);
  EXPECT_EQ(t.components, 1);
  const auto e = rq::evaluate_reconstruction(V, T, V, T, RowMatX3f(0, 3), opts(0.01, 5000));
  EXPECT_DOUBLE_EQ(e.fscore, 1.0);
  EXPECT_EQ(e.reconstruction.nonmanifold_edges, 1);
  // Degenerate-only mesh: a clear error too.
  RowMatX3i D(1, 3);
  D << 0, 0, 1;
  EXPECT_THROW(rq::evaluate_reconstruction(V, D, V, T, RowMatX3f(0, 3), opts(0.01)), std::invalid_argument);
}

TEST(Evaluate, SamplingIsUniformByAreaAndSeeded) {
  RowMatX3f V(6, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 5, 0, 0, 2, 1, 0;  // areas 0.5 and 1.5
  RowMatX3i F(2, 3);
  F << 0, 1, 2, 3, 4, 5;
  const auto s = rq::sample_surface(V, F, 40000, 3);
  const double share = double((s.triangles.array() == 1).count()) / 40000.0;
  EXPECT_NEAR(share, 0.75, 0.01);
  const auto again = rq::sample_surface(V, F, 40000, 3);
  EXPECT_TRUE(s.points == again.points);
  EXPECT_EQ(rq::mesh_topology(V, F).components, 2);
}

}  // namespace
