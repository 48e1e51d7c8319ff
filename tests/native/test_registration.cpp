// Target-less registration: FPFH invariance, global match under 98 % outliers, pose graph with a
// wrong link, register_scans on synthetic rooms with known motions, a planar scene and a
// symmetric room (both must be rejected, never guessed), bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <tbb/task_arena.h>

#include "reliquary/fpfh.h"
#include "reliquary/global_match.h"
#include "reliquary/icp.h"
#include "reliquary/normals.h"
#include "reliquary/pose_graph.h"
#include "reliquary/registration.h"

namespace {

using rq::RowMatX3f;

Eigen::Matrix4d motion(double deg, Eigen::Vector3d axis, Eigen::Vector3d shift) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(deg * M_PI / 180, axis.normalized()).toRotationMatrix();
  M.topRightCorner<3, 1>() = shift;
  return M;
}

double angle_deg(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  return Eigen::AngleAxisd(Eigen::Matrix3d(a.topLeftCorner<3, 3>() * b.topLeftCorner<3, 3>().transpose())).angle() *
         180 / M_PI;
}

// A surface made of rectangles (origin, edge u, edge v) and spheres, sampled uniformly by area.
struct Scene {
  struct Rect { Eigen::Vector3d o, u, v; };
  struct Ball { Eigen::Vector3d c; double r; };
  std::vector<Rect> rects;
  std::vector<Ball> balls;

  void box(Eigen::Vector3d lo, Eigen::Vector3d hi) {
    const Eigen::Vector3d d = hi - lo;
    const Eigen::Vector3d X(d.x(), 0, 0), Y(0, d.y(), 0), Z(0, 0, d.z());
    rects.push_back({lo, X, Y});
    rects.push_back({lo + Z, X, Y});
    rects.push_back({lo, X, Z});
    rects.push_back({lo + Y, X, Z});
    rects.push_back({lo, Y, Z});
    rects.push_back({lo + X, Y, Z});
  }

  // `count` points; noise sigma along a random direction; keep(p) selects the visible part.
  template <class Keep>
  RowMatX3f sample(int count, double sigma, unsigned seed, Keep keep) const {
    std::vector<double> area;
    for (const Rect& r : rects) area.push_back(r.u.cross(r.v).norm());
    for (const Ball& b : balls) area.push_back(4 * M_PI * b.r * b.r);
    std::discrete_distribution<int> pick(area.begin(), area.end());
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u01(0, 1);
    std::normal_distribution<double> noise(0, sigma);
    std::vector<Eigen::Vector3f> out;
    int attempts = 0;
    while (int(out.size()) < count && attempts++ < count * 20) {
      const int k = pick(rng);
      Eigen::Vector3d p;
      if (k < int(rects.size())) {
        p = rects[k].o + u01(rng) * rects[k].u + u01(rng) * rects[k].v;
      } else {
        const Ball& b = balls[k - rects.size()];
        Eigen::Vector3d d(noise(rng) + 1e-9, u01(rng) - 0.5, u01(rng) - 0.5);
        std::normal_distribution<double> g(0, 1);
        d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        p = b.c + b.r * d;
      }
      if (!keep(p)) continue;
      Eigen::Vector3d dir(u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5);
      p += noise(rng) * dir.normalized();
      out.push_back(p.cast<float>());
    }
    RowMatX3f P(out.size(), 3);
    for (size_t i = 0; i < out.size(); ++i) P.row(i) = out[i].transpose();
    return P;
  }
};

// A 6 x 4 x 3 m room with clutter placed at seeded random spots (this sampler has no occlusion and
// no scanner position, so the free-space check is off).
Scene cluttered_room(unsigned seed) {
  Scene s;
  s.rects.push_back({{0, 0, 0}, {6, 0, 0}, {0, 4, 0}});  // floor
  s.rects.push_back({{0, 0, 3}, {6, 0, 0}, {0, 4, 0}});  // ceiling
  s.rects.push_back({{0, 0, 0}, {6, 0, 0}, {0, 0, 3}});
  s.rects.push_back({{0, 4, 0}, {6, 0, 0}, {0, 0, 3}});
  s.rects.push_back({{0, 0, 0}, {0, 4, 0}, {0, 0, 3}});
  s.rects.push_back({{6, 0, 0}, {0, 4, 0}, {0, 0, 3}});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0.3, 5.3), y(0.3, 3.3), size(0.2, 0.7);
  for (int i = 0; i < 12; ++i) {
    Eigen::Vector3d lo(x(rng), y(rng), 0);
    Eigen::Vector3d hi = lo + Eigen::Vector3d(size(rng), size(rng), size(rng) * 2);
    s.box(lo, hi);
  }
  for (int i = 0; i < 10; ++i) s.balls.push_back({{x(rng), y(rng), 0.3 + 2.2 * size(rng)}, 0.1 + 0.25 * size(rng)});
  return s;
}

rq::RegistrationOptions test_options() {
  rq::RegistrationOptions o;
  o.fine_voxel = 0.03f;  // the sizes of these small scenes; every decision at its default
  o.fine_points = 8000;
  return o;
}

// Runs register_scans on scans given in their own frames; truth[i] maps scan i to the world.
rq::RegistrationResult run(const std::vector<RowMatX3f>& scans) {
  std::vector<Eigen::Ref<const RowMatX3f>> refs;
  for (const RowMatX3f& s : scans) refs.emplace_back(s);
  return rq::register_scans(refs, RowMatX3f(0, 3), {}, test_options());
}

TEST(Fpfh, InvariantToRigidMotion) {
  const Scene s = cluttered_room(3);
  const RowMatX3f P = s.sample(20000, 0.0, 5, [](const Eigen::Vector3d&) { return true; });
  const Eigen::Matrix4d M = motion(40, {1, 2, 3}, {1, -2, 0.5});
  const RowMatX3f Q = rq::transform_points(P, M);
  rq::NormalOptions no;
  no.k = 20;
  no.orientation = rq::NormalOrientation::toward;
  no.toward = Eigen::Vector3f(3, 2, 1.5);
  const RowMatX3f NP = rq::estimate_normals(P, no);
  no.toward = (M * Eigen::Vector4d(3, 2, 1.5, 1)).head<3>().cast<float>();
  const RowMatX3f NQ = rq::estimate_normals(Q, no);
  rq::FpfhOptions fo;
  fo.radius = 0.3f;
  const rq::RowMatXf FP = rq::compute_fpfh(P, NP, fo), FQ = rq::compute_fpfh(Q, NQ, fo);
  ASSERT_EQ(FP.cols(), 33);
  EXPECT_NEAR(FP.row(100).segment(0, 11).sum(), 200.f, 1.f);  // weighted part 100 + own SPFH 100
  // Bins of 100: only float round-off differs (a neighbour exactly at the radius, a value at a
  // bin edge), so nearly every point's histogram is the same.
  const Eigen::VectorXf worst = (FP - FQ).cwiseAbs().rowwise().maxCoeff();
  const double same = (worst.array() < 0.5f).cast<double>().mean();
  EXPECT_GT(same, 0.98);
  EXPECT_GT((FP.row(10) - FP.row(15000)).norm(), 1.0);  // and it does discriminate
}

TEST(GlobalMatch, RecoversMotionUnder98PercentOutliers) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> box(-4, 4), desc(0, 1);
  const int n = 2000, inliers = 40;
  RowMatX3f S(n, 3), T(n, 3);
  rq::RowMatXf FS(n, 33), FT(n, 33);
  const Eigen::Matrix4d M = motion(123, {0.3, -1, 0.2}, {2, 5, -1});
  std::normal_distribution<float> noise(0, 0.02f);
  for (int i = 0; i < n; ++i) {
    S.row(i) << box(rng), box(rng), box(rng);
    for (int d = 0; d < 33; ++d) FS(i, d) = desc(rng);
    FT.row(i) = FS.row(i);  // every pair is a mutual descriptor match ...
    if (i < inliers) {       // ... but only these are true
      Eigen::Vector4d p(S(i, 0), S(i, 1), S(i, 2), 1);
      T.row(i) = (M * p).head<3>().cast<float>().transpose() + Eigen::RowVector3f(noise(rng), noise(rng), noise(rng));
    } else {
      T.row(i) << box(rng), box(rng), box(rng);
    }
  }
  rq::GlobalMatchOptions o;
  o.tolerance = 0.1f;
  o.max_correspondences = n;
  const rq::GlobalMatchResult r = rq::global_match(S, FS, T, FT, o);
  EXPECT_EQ(r.correspondences, n);
  ASSERT_FALSE(r.hypotheses.empty());
  EXPECT_GE(r.hypotheses[0].inliers, inliers - 2);
  EXPECT_LT(r.hypotheses[0].inliers, inliers + 20);
  EXPECT_LT(angle_deg(r.hypotheses[0].transform, M), 1.0);
  EXPECT_LT((r.hypotheses[0].transform.topRightCorner<3, 1>() - M.topRightCorner<3, 1>()).norm(), 0.05);
  // Deterministic: the same answer again.
  const rq::GlobalMatchResult again = rq::global_match(S, FS, T, FT, o);
  EXPECT_TRUE(again.hypotheses[0].transform.isApprox(r.hypotheses[0].transform, 0));
}

TEST(PoseGraph, LoopSpreadsNoiseAndSwitchesOffAWrongLink) {
  std::vector<Eigen::Matrix4d> truth;
  for (int i = 0; i < 5; ++i) truth.push_back(motion(30.0 * i, {0, 0, 1}, {std::cos(i), std::sin(i), 0.1 * i}));
  std::vector<rq::PoseGraphLink> links;
  std::mt19937 rng(2);
  std::normal_distribution<double> small(0, 0.002);
  auto add = [&](int a, int b, const Eigen::Matrix4d& error) {
    rq::PoseGraphLink l;
    l.a = a;
    l.b = b;
    l.transform = truth[a].inverse() * truth[b] * error;
    links.push_back(l);
  };
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j) add(i, j, motion(small(rng) * 10, {1, 1, 0}, {small(rng), small(rng), small(rng)}));
  add(1, 3, motion(60, {0, 0, 1}, {0.8, 0, 0}));  // a wrong link, as from a symmetric match
  // Initial: chain composition, disturbed.
  std::vector<Eigen::Matrix4d> initial(5);
  for (int i = 0; i < 5; ++i) initial[i] = truth[0].inverse() * truth[i] * motion(i ? 2 : 0, {1, 0, 0}, {0.02 * i, 0, 0});
  const rq::PoseGraphResult r = rq::optimize_pose_graph(initial, links, 0);
  EXPECT_FALSE(r.used.back());
  EXPECT_LT(r.weights.back(), 0.01);
  for (size_t k = 0; k + 1 < links.size(); ++k) EXPECT_TRUE(r.used[k]) << k;
  for (int i = 0; i < 5; ++i) {
    const Eigen::Matrix4d want = truth[0].inverse() * truth[i];
    EXPECT_LT((r.poses[i].topRightCorner<3, 1>() - want.topRightCorner<3, 1>()).norm(), 0.005) << i;
    EXPECT_LT(angle_deg(r.poses[i], want), 0.2) << i;
  }
  EXPECT_THROW(rq::optimize_pose_graph(initial, links, 7), std::invalid_argument);
}

TEST(RegisterScans, FourPartialScansWithKnownMotions) {
  const Scene s = cluttered_room(1);
  // Four stations each seeing a part of the room, at different densities and noise.
  const double cut[4][2] = {{0, 3.5}, {2, 5.5}, {3, 6}, {0.0, 6}};
  const int count[4] = {150000, 90000, 120000, 60000};
  std::vector<Eigen::Matrix4d> truth = {Eigen::Matrix4d::Identity(), motion(75, {0.1, 0.2, 1}, {1.5, -0.7, 0.2}),
                                        motion(170, {0, 0.1, 1}, {-2, 1, 0.1}), motion(-100, {0.2, 0, 1}, {0.3, 2, -0.1})};
  std::vector<RowMatX3f> scans;
  for (int i = 0; i < 4; ++i) {
    const double lo = cut[i][0], hi = cut[i][1];
    const bool wide = i == 3;
    RowMatX3f world = s.sample(count[i], 0.001 + 0.0005 * i, 100 + i, [&](const Eigen::Vector3d& p) {
      return p.x() >= lo && p.x() <= hi && (!wide || p.y() < 2.5);
    });
    scans.push_back(rq::transform_points(world, truth[i].inverse()));  // in the scan's own frame
  }
  const rq::RegistrationResult r = run(scans);
  ASSERT_EQ(r.scans.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(r.scans[i].registered) << i;
    const Eigen::Matrix4d want = truth[0].inverse() * truth[i];
    // RMS displacement of the scan's points against the truth.
    const RowMatX3f got = rq::transform_points(scans[i], r.scans[i].matrix);
    const RowMatX3f exp = rq::transform_points(scans[i], want);
    const double rms = std::sqrt((got - exp).rowwise().squaredNorm().mean());
    EXPECT_LT(rms, 0.002) << "scan " << i;
    EXPECT_GT(r.scans[i].overlap, 0.2) << i;
    EXPECT_LT(r.scans[i].rms, 0.01) << i;
  }
  ASSERT_EQ(r.links.size(), 6u);
  int used = 0;
  for (const rq::RegistrationLink& l : r.links) {
    used += l.used;
    EXPECT_NE(l.status, "no overlap") << l.a << "-" << l.b << ": every pair here overlaps, none may be pruned";
  }
  EXPECT_GE(used, 4);
}

// The pruning before the fine ICP (hopeless_overlap): a scan of another place shares nothing with
// the two of the room, so its pairs get no fine ICP ("no overlap") and it is not registered; the
// pair that truly overlaps is kept and right.
TEST(RegisterScans, PairsThatDoNotOverlapArePrunedBeforeTheFineIcp) {
  const Scene room = cluttered_room(1);
  Scene other;  // a long low vault with a row of pillars and boulders: no part of it is in the room
  other.rects.push_back({{0, 0, 0}, {9, 0, 0}, {0, 2, 0}});
  other.rects.push_back({{0, 0, 0}, {9, 0, 0}, {0, 0, 1.6}});
  other.rects.push_back({{0, 2, 0}, {9, 0, 0}, {0, 0, 1.6}});
  for (int i = 0; i < 6; ++i) other.box({0.7 + 1.4 * i, 0.8, 0}, {1.0 + 1.4 * i, 1.1, 1.6});
  for (int i = 0; i < 8; ++i) other.balls.push_back({{0.4 + 1.1 * i, 0.3 + 0.2 * (i % 3), 0.2}, 0.12 + 0.03 * (i % 4)});
  const Eigen::Matrix4d m1 = motion(60, {0.1, 0, 1}, {1, -0.5, 0.1}), m2 = motion(-35, {0, 0.2, 1}, {3, 2, 0});
  const RowMatX3f a = room.sample(120000, 0.001, 11, [](const Eigen::Vector3d& p) { return p.x() <= 4; });
  const RowMatX3f b = rq::transform_points(
      room.sample(120000, 0.001, 12, [](const Eigen::Vector3d& p) { return p.x() >= 1.5; }), m1.inverse());
  const RowMatX3f c = rq::transform_points(other.sample(120000, 0.001, 13, [](const Eigen::Vector3d&) { return true; }),
                                           m2.inverse());
  const rq::RegistrationResult r = run({a, b, c});
  ASSERT_EQ(r.links.size(), 3u);  // (0, 1), (0, 2), (1, 2)
  EXPECT_EQ(r.links[0].status, "used");
  EXPECT_EQ(r.links[1].status, "no overlap");
  EXPECT_EQ(r.links[2].status, "no overlap");
  EXPECT_TRUE(r.scans[1].registered);
  EXPECT_FALSE(r.scans[2].registered);
  const RowMatX3f got = rq::transform_points(b, r.scans[1].matrix), want = rq::transform_points(b, m1);
  EXPECT_LT(std::sqrt((got - want).rowwise().squaredNorm().mean()), 0.002);
}

// The pairs run in one parallel loop: the poses must not depend on the thread count.
TEST(RegisterScans, SamePosesWhateverTheThreadCount) {
  const Scene room = cluttered_room(2);
  const Eigen::Matrix4d m1 = motion(-50, {0, 0.1, 1}, {0.5, 1, 0}), m2 = motion(120, {0.1, 0.1, 1}, {-1, 0.5, 0.2});
  const RowMatX3f a = room.sample(60000, 0.001, 21, [](const Eigen::Vector3d& p) { return p.x() <= 4; });
  const RowMatX3f b = rq::transform_points(
      room.sample(60000, 0.001, 22, [](const Eigen::Vector3d& p) { return p.x() >= 1.5; }), m1.inverse());
  const RowMatX3f c = rq::transform_points(
      room.sample(60000, 0.001, 23, [](const Eigen::Vector3d& p) { return p.y() <= 2.5; }), m2.inverse());
  rq::RegistrationResult one, two;
  tbb::task_arena(1).execute([&] { one = run({a, b, c}); });
  tbb::task_arena(2).execute([&] { two = run({a, b, c}); });
  ASSERT_EQ(one.scans.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(one.scans[i].registered) << i;
    EXPECT_EQ(one.scans[i].registered, two.scans[i].registered) << i;
    EXPECT_TRUE(one.scans[i].matrix == two.scans[i].matrix) << "scan " << i << "\n" << one.scans[i].matrix << "\n"
                                                          << two.scans[i].matrix;
  }
  for (size_t k = 0; k < one.links.size(); ++k) EXPECT_EQ(one.links[k].status, two.links[k].status) << k;
}

TEST(RegisterScans, PlanarSceneIsRejectedNotGuessed) {
  Scene s;
  s.rects.push_back({{0, 0, 0}, {8, 0, 0}, {0, 8, 0}});  // a floor and nothing else
  const RowMatX3f a = s.sample(60000, 0.001, 1, [](const Eigen::Vector3d& p) { return p.x() < 5; });
  const RowMatX3f b0 = s.sample(60000, 0.001, 2, [](const Eigen::Vector3d& p) { return p.x() > 3; });
  const RowMatX3f b = rq::transform_points(b0, motion(30, {0, 0, 1}, {1, 1, 0}).inverse());
  const rq::RegistrationResult r = run({a, b});
  EXPECT_TRUE(r.scans[0].registered);  // the reference, always
  EXPECT_FALSE(r.scans[1].registered);
  ASSERT_EQ(r.links.size(), 1u);
  EXPECT_FALSE(r.links[0].used);
  EXPECT_NE(r.links[0].status, "used");
}

TEST(RegisterScans, SymmetricRoomIsAmbiguous) {
  Scene s;  // an empty box room: 180-degree turns about its axes map it onto itself
  s.box({0, 0, 0}, {6, 4, 3});
  const RowMatX3f a = s.sample(100000, 0.001, 1, [](const Eigen::Vector3d&) { return true; });
  const RowMatX3f b0 = s.sample(100000, 0.001, 2, [](const Eigen::Vector3d&) { return true; });
  const RowMatX3f b = rq::transform_points(b0, motion(20, {0, 0, 1}, {0.5, 0.2, 0}).inverse());
  const rq::RegistrationResult r = run({a, b});
  EXPECT_FALSE(r.scans[1].registered);
  ASSERT_EQ(r.links.size(), 1u);
  EXPECT_EQ(r.links[0].status, "ambiguous");
}

TEST(RegisterScans, BadInput) {
  const Scene s = cluttered_room(1);
  const RowMatX3f a = s.sample(1000, 0.001, 1, [](const Eigen::Vector3d&) { return true; });
  const RowMatX3f empty(0, 3);
  EXPECT_THROW(run({a}), std::invalid_argument);
  try {
    run({a, empty});
    FAIL() << "an empty scan must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scan 1 is empty"), std::string::npos) << e.what();
  }
  std::vector<Eigen::Ref<const RowMatX3f>> refs{a, a};
  rq::RegistrationOptions o;
  o.reference = 2;
  EXPECT_THROW(rq::register_scans(refs, RowMatX3f(0, 3), {}, o), std::invalid_argument);
  EXPECT_THROW(rq::register_scans(refs, RowMatX3f(3, 3), {}, {}), std::invalid_argument);
}

TEST(RegisterScans, CancelThrows) {
  const Scene s = cluttered_room(1);
  const RowMatX3f a = s.sample(20000, 0.001, 1, [](const Eigen::Vector3d&) { return true; });
  std::vector<Eigen::Ref<const RowMatX3f>> refs{a, a};
  int calls = 0;
  EXPECT_THROW(rq::register_scans(refs, RowMatX3f(0, 3), {}, test_options(), [&](float) { return ++calls < 2; }),
               rq::Cancelled);
}

}  // namespace
