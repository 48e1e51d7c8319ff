// The chapel scene and the TLS simulator: determinism, labels, scanner limits, .ptx round trip,
// and the occlusion holes the paper's pipeline must fill.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <filesystem>

#include "reliquary/evaluate.h"
#include "reliquary/mesh_index.h"
#include "reliquary/scan_io.h"
#include "reliquary/tls_simulator.h"

namespace {

rq::ChapelParameters small_chapel() {
  rq::ChapelParameters p;
  p.bones_per_box = 120;
  p.crania_per_box = 10;
  p.cranium_subdivisions = 1;
  p.grid = 0.15;
  return p;
}

rq::TlsScan scan_of(const rq::ChapelScene& scene, int64_t points, uint64_t seed, int stations = 5) {
  rq::ScannerOptions o;
  o.total_points = points;
  o.seed = seed;
  std::vector<Eigen::Vector3d> st(scene.default_stations.begin(), scene.default_stations.begin() + stations);
  return rq::simulate_tls_scan(scene.mesh, st, o);
}

TEST(Chapel, PartsAndMaterialsAreLabelled) {
  const auto scene = rq::generate_chapel(small_chapel(), 3);
  const auto& m = scene.mesh;
  ASSERT_GT(m.faces.rows(), 1000);
  std::vector<int> count(rq::kChapelPartCount, 0);
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    ASSERT_GE(m.face_part[f], 0);
    ASSERT_LT(m.face_part[f], rq::kChapelPartCount);
    ++count[m.face_part[f]];
    for (int k = 0; k < 3; ++k) ASSERT_EQ(m.vertex_part[m.faces(f, k)], m.face_part[f]);
  }
  for (int p = 0; p < rq::kChapelPartCount; ++p) EXPECT_GT(count[p], 0) << rq::chapel_part_name(p);
  EXPECT_STREQ(rq::chapel_part_name(3), "wall-shelf-1");
  EXPECT_STREQ(rq::chapel_part_name(9), "box-2");
  EXPECT_EQ(scene.default_stations.size(), 17u);
  // Everything lies in the room (the entrance passage reaches south of y = 0).
  EXPECT_GE(m.vertices.col(0).minCoeff(), -1e-4f);
  EXPECT_LE(m.vertices.col(0).maxCoeff(), 9.0001f);
  EXPECT_LE(m.vertices.col(2).maxCoeff(), 4.5001f);
  EXPECT_THROW(rq::generate_chapel([] { rq::ChapelParameters p; p.width = -1; return p; }(), 1),
               std::invalid_argument);
}

TEST(Simulator, DeterministicForASeedWhateverTheThreads) {
  const auto scene = rq::generate_chapel(small_chapel(), 5);
  rq::TlsScan a, b, c;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    a = scan_of(scene, 40000, 9);
  }
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    b = scan_of(scene, 40000, 9);
  }
  c = scan_of(scene, 40000, 10);
  ASSERT_EQ(a.cloud.size(), b.cloud.size());
  EXPECT_TRUE(a.cloud.positions == b.cloud.positions);
  EXPECT_TRUE(a.cloud.colors == b.cloud.colors);
  EXPECT_TRUE(a.cloud.intensity == b.cloud.intensity);
  EXPECT_TRUE(a.cloud.labels.at("part") == b.cloud.labels.at("part"));
  EXPECT_TRUE(a.cell == b.cell);
  // Another seed: other noise (and headings).
  EXPECT_FALSE(a.cloud.size() == c.cloud.size() && a.cloud.positions == c.cloud.positions);
  // The count follows the request within a few per cent.
  EXPECT_NEAR(double(a.cloud.size()), 40000.0, 0.05 * 40000.0);
}

TEST(Simulator, ScannerLimitsNoiseAndLabels) {
  const auto scene = rq::generate_chapel(small_chapel(), 5);
  rq::ScannerOptions o;
  o.total_points = 60000;
  o.seed = 2;
  const auto scan = rq::simulate_tls_scan(scene.mesh, scene.default_stations, o);
  rq::MeshIndex index(scene.mesh.vertices, scene.mesh.faces);
  const auto cp = index.closest_points(scan.cloud.positions);
  const auto& part = scan.cloud.labels.at("part");
  int64_t same_part = 0;
  double sum2 = 0;
  for (Eigen::Index i = 0; i < scan.cloud.size(); ++i) {
    const Eigen::Vector3d s = scan.stations[scan.cloud.station[i]].position;
    const Eigen::Vector3d d = scan.cloud.positions.row(i).cast<double>().transpose() - s;
    ASSERT_GT(d.norm(), o.min_range - 0.05);                                  // nothing nearer than 0.4 m
    ASSERT_GT(d.z() / d.norm(), std::sin(-45.5 * M_PI / 180) - 0.01);       // no return under the tripod
    same_part += scene.mesh.face_part[cp.triangles[i]] == part[i];
    sum2 += double(cp.distances[i]) * cp.distances[i];
  }
  const double n = double(scan.cloud.size());
  EXPECT_GT(same_part / n, 0.98);
  // Range noise of a few millimetres: RMS distance to the true surface.
  const double rms = std::sqrt(sum2 / n);
  EXPECT_GT(rms, 0.001);
  EXPECT_LT(rms, 0.008);
  // Intensities in Leica units, colours present.
  EXPECT_GE(scan.cloud.intensity.minCoeff(), -2048.f);
  EXPECT_LE(scan.cloud.intensity.maxCoeff(), 2047.f);
  EXPECT_EQ(scan.cloud.colors.rows(), scan.cloud.size());
}

TEST(Simulator, PtxReadsBackToTheSameWorldPoints) {
  const auto scene = rq::generate_chapel(small_chapel(), 5);
  const auto scan = scan_of(scene, 20000, 4, 3);
  const auto dir = std::filesystem::temp_directory_path() / "reliquary_native_tests";
  std::filesystem::create_directories(dir);
  int64_t first = 0;
  for (int s = 0; s < 3; ++s) {
    const std::string path = (dir / ("station_" + std::to_string(s) + ".ptx")).string();
    rq::write_station_ptx(path, scan, s);
    const auto r = rq::read_point_cloud(path);
    ASSERT_EQ(r.cloud.size(), scan.stations[s].points);
    EXPECT_EQ(int64_t(r.report.no_return), int64_t(scan.stations[s].columns) * scan.stations[s].rows - scan.stations[s].points);
    ASSERT_EQ(r.cloud.stations.size(), 1u);
    EXPECT_LT((r.cloud.stations[0].position - scan.stations[s].position).norm(), 1e-5);
    float worst = 0;
    for (Eigen::Index i = 0; i < r.cloud.size(); ++i) {
      const Eigen::Vector3d w = r.cloud.positions.row(i).cast<double>().transpose() + r.cloud.offset;
      worst = std::max(worst, float((w - scan.cloud.positions.row(first + i).cast<double>().transpose()).norm()));
    }
    EXPECT_LT(worst, 2e-4f);
    first += scan.stations[s].points;
  }
  // Multi-station .pts: one count line per station.
  const std::string pts = (dir / "scan.pts").string();
  rq::write_scan_pts(pts, scan);
  const auto r = rq::read_point_cloud(pts);
  EXPECT_EQ(r.cloud.size(), scan.cloud.size());
  EXPECT_EQ(r.report.scans, 3u);
  EXPECT_EQ(r.cloud.station[r.cloud.size() - 1], 2);
}

TEST(Simulator, OcclusionHolesBehindShelvesAndUnderStacks) {
  rq::ChapelParameters p = small_chapel();
  p.bones_per_box = 300;
  const auto scene = rq::generate_chapel(p, 7);
  const auto& m = scene.mesh;
  // Samples of the stone walls behind the shelves, and of the floor under the stacks.
  const auto samples = rq::sample_surface(m.vertices, m.faces, 60000, 3);
  rq::RowMatX3f wall(samples.points.rows(), 3), under(samples.points.rows(), 3);
  Eigen::Index nw = 0, nu = 0;
  for (Eigen::Index i = 0; i < samples.points.rows(); ++i) {
    const int f = samples.triangles[i];
    const int part = m.face_part[f];
    const Eigen::RowVector3f x = samples.points.row(i);
    if (part >= 3 && part <= 7 && m.face_material[f] == 0 && x.z() < p.shelf_levels.back()) wall.row(nw++) = x;
    if (part == 2) {
      for (int k = 0; k < 2; ++k)
        if (std::abs(x.x() - p.box_centre_x[k]) < p.box_size[0] / 2 - 0.1 &&
            std::abs(x.y() - p.width / 2) < p.box_size[1] / 2 - 0.1)
          under.row(nu++) = x;
    }
  }
  wall.conservativeResize(nw, 3);
  under.conservativeResize(nu, 3);
  ASSERT_GT(nw, 1000);
  ASSERT_GT(nu, 200);
  const auto seen_wall = rq::visible_from_stations(m.vertices, m.faces, wall, scene.default_stations);
  const auto seen_under = rq::visible_from_stations(m.vertices, m.faces, under, scene.default_stations);
  double unseen_wall = 0, unseen_under = 0;
  for (auto v : seen_wall) unseen_wall += !v;
  for (auto v : seen_under) unseen_under += !v;
  unseen_wall /= double(nw);
  unseen_under /= double(nu);
  EXPECT_GT(unseen_wall, 0.15) << "wall behind the shelves seen by no station";
  EXPECT_LT(unseen_wall, 0.999);
  EXPECT_GT(unseen_under, 0.9) << "floor under the stacks";
  std::printf("unseen: wall below the top shelf %.3f, floor under the stacks %.3f\n", unseen_wall, unseen_under);
}

}  // namespace

TEST(Simulator, StreamGivesEachStationsPointsOfTheWholeScan) {
  const rq::ChapelScene scene = rq::generate_chapel(small_chapel(), 3);
  const std::vector<Eigen::Vector3d> stations(scene.default_stations.begin(), scene.default_stations.begin() + 4);
  rq::ScannerOptions o;
  o.total_points = 40000;
  const rq::TlsScan whole = rq::simulate_tls_scan(scene.mesh, stations, o);
  int64_t at = 0;
  int seen = 0;
  const double step = rq::simulate_tls_scan_stream(scene.mesh, stations, o, [&](int s, rq::TlsScan&& one) {
    ASSERT_EQ(s, seen++);
    ASSERT_EQ(one.stations.size(), 1u);
    const int64_t n = one.cloud.size();
    EXPECT_EQ(n, whole.stations[s].points);
    EXPECT_TRUE(one.cloud.positions == whole.cloud.positions.middleRows(at, n));
    EXPECT_TRUE(one.cloud.colors == whole.cloud.colors.middleRows(at, n));
    EXPECT_TRUE(one.cell == whole.cell.segment(at, n));
    EXPECT_TRUE(one.cloud.labels.at("part") == whole.cloud.labels.at("part").segment(at, n));
    EXPECT_TRUE((one.cloud.station.array() == 0).all());
    EXPECT_TRUE((whole.cloud.station.segment(at, n).array() == s).all());
    at += n;
  });
  EXPECT_EQ(seen, 4);
  EXPECT_EQ(at, whole.cloud.size());
  EXPECT_DOUBLE_EQ(step, whole.angular_step_deg);
}

TEST(Crypt, BaysPiersShelvesAndStacks) {
  rq::CryptParameters p;
  p.bays = 3;
  const rq::ChapelScene crypt = rq::generate_crypt(p, 1);
  EXPECT_EQ(rq::crypt_part_count(p), 12);
  EXPECT_EQ(rq::crypt_part_name(5, p), "bay-1-stack");
  EXPECT_EQ(rq::crypt_part_name(12, p), "unknown");
  std::vector<int> faces(12, 0);
  for (Eigen::Index f = 0; f < crypt.mesh.faces.rows(); ++f) faces[crypt.mesh.face_part[f]]++;
  for (int part : {0, 1, 2, 3, 4, 6, 7, 8, 9, 10}) EXPECT_GT(faces[part], 0) << rq::crypt_part_name(part, p);
  EXPECT_EQ(faces[5], 0);   // no stack in the first bay
  EXPECT_EQ(faces[11], 0);  // nor in the third
  EXPECT_EQ(crypt.default_stations.size(), 24u);
  EXPECT_NEAR(crypt.mesh.vertices.col(0).maxCoeff(), 13.5f, 1e-4f);
  p.pier_depth = 0.3;  // shallower than the shelves
  EXPECT_THROW(rq::generate_crypt(p, 1), std::invalid_argument);
}
