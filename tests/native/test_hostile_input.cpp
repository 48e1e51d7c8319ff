// Issue 13, "nothing lost, nothing silent": hostile files for the readers, atomic writers, robust
// spacing, and cancellation that lands inside long loops. One test per case of the issue.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include "reliquary/ball_pivoting.h"
#include "reliquary/normals.h"
#include "reliquary/point_index.h"
#include "reliquary/scan_io.h"
#include "reliquary/spacing.h"

namespace {

namespace fs = std::filesystem;

rq::ReadResult read_text(const std::string& text, const std::string& name) {
  return rq::read_point_cloud_from_memory(text.data(), text.size(), name);
}

std::string error_of(const std::string& text, const std::string& name) {
  try {
    read_text(text, name);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

fs::path temp_dir(const std::string& name) {
  auto dir = fs::temp_directory_path() / "reliquary_hostile_tests" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

void spill(const fs::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary);
  f << bytes;
}

bool only_ascii(const std::string& s) {
  for (unsigned char c : s)
    if (c < 0x20 || c >= 0x7f) return false;
  return true;
}

std::string ply_header(const std::string& format, int vertices, const std::string& props, int faces = -1) {
  std::string h = "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(vertices) + "\n" + props;
  if (faces >= 0) h += "element face " + std::to_string(faces) + "\nproperty list uchar int vertex_indices\n";
  return h + "end_header\n";
}

template <class T>
void put_le(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  s.append(b, sizeof(T));
}

const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";
const std::string kXyzDouble = "property double x\nproperty double y\nproperty double z\n";

// ---- global offset ----------------------------------------------------------------------------

TEST(HostileOffset, NanOrInfFirstRowDoesNotPoisonTheCloud) {
  for (const char* bad : {"nan nan nan", "inf 0 0", "-inf 1 2"}) {
    const std::string text = std::string(bad) + "\n512345.125 5401234.5 101.25\n512346.125 5401235.5 102.25\n";
    auto r = read_text(text, "nan_first.xyz");
    ASSERT_EQ(r.cloud.size(), 2) << bad;
    EXPECT_EQ(r.report.dropped_nonfinite, 1u);
    EXPECT_TRUE(r.cloud.offset.allFinite()) << bad;
    EXPECT_TRUE(r.cloud.positions.allFinite()) << bad;
    EXPECT_DOUBLE_EQ(r.cloud.offset.x(), 512300.0);
    EXPECT_FLOAT_EQ(r.cloud.positions(0, 0), 45.125f);
  }
}

TEST(HostileOffset, FarOutlierFirstRowDoesNotShiftTheOthers) {
  auto r = read_text("1e20 0 0\n1.5 2.5 3.5\n2.5 3.5 4.5\n", "outlier_first.pts");
  ASSERT_EQ(r.cloud.size(), 3);
  EXPECT_TRUE(r.cloud.offset.isZero()) << r.cloud.offset.transpose();
  EXPECT_FLOAT_EQ(r.cloud.positions(1, 0), 1.5f);  // was shifted by 2e12 with the first-row offset
  EXPECT_FLOAT_EQ(r.cloud.positions(2, 2), 4.5f);
}

TEST(HostileOffset, BinaryPlyWithNanFirstVertexKeepsSurveyMillimetres) {
  std::string text = ply_header("binary_little_endian", 3, kXyzDouble);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double v : {nan, nan, nan, 6000002.002, 5000001.001, 100.5, 6000003.003, 5000002.002, 101.5}) put_le(text, v);
  auto r = read_text(text, "nan_first.ply");
  ASSERT_EQ(r.cloud.size(), 2);
  EXPECT_DOUBLE_EQ(r.cloud.offset.x(), 6000000.0);
  EXPECT_NEAR(double(r.cloud.positions(0, 0)) + r.cloud.offset.x(), 6000002.002, 1e-6);
  EXPECT_NEAR(double(r.cloud.positions(1, 1)) + r.cloud.offset.y(), 5000002.002, 1e-6);
}

TEST(HostileOffset, PtxScannerAtOriginWithGeoreferencedTransform) {
  // Scanner position 0 0 0, but the transform moves the scan to survey coordinates.
  std::string text =
      "1\n2\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n6000000 5000000 100 1\n"
      "2.002 1.001 0.5 0.5\n3.003 2.002 0.5 0.5\n";
  auto r = read_text(text, "georef.ptx");
  ASSERT_EQ(r.cloud.size(), 2);
  EXPECT_DOUBLE_EQ(r.cloud.offset.x(), 6000000.0);
  EXPECT_DOUBLE_EQ(r.cloud.offset.y(), 5000000.0);
  EXPECT_NEAR(double(r.cloud.positions(0, 0)) + r.cloud.offset.x(), 6000002.002, 1e-6);  // was 6000002.000
  EXPECT_NEAR(double(r.cloud.positions(1, 1)) + r.cloud.offset.y(), 5000002.002, 1e-6);
}

TEST(HostileOffset, CallerOffsetStillWins) {
  rq::ReadOptions o;
  o.offset = Eigen::Vector3d(1, 2, 3);
  const std::string text = "nan 0 0\n2 3 4\n";
  auto r = rq::read_point_cloud_from_memory(text.data(), text.size(), "given.xyz", o);
  EXPECT_EQ(r.cloud.offset, Eigen::Vector3d(1, 2, 3));
  EXPECT_FLOAT_EQ(r.cloud.positions(0, 0), 1.f);
}

// ---- header numbers, counts and resources -----------------------------------------------------

std::string base64_decode(const std::string& in) {
  static const std::string chars = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  int bits = 0, value = 0;
  for (char c : in) {
    if (c == '=') break;
    value = (value << 6) | int(chars.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(char((value >> bits) & 0xff));
    }
  }
  return out;
}

TEST(HostileHeader, PtxRowCountBeyondLongLongIsAnErrorNotUndefinedBehaviour) {
  // The fuzzer's reproducer from the issue (also in tests/fuzz/corpus/ptx/).
  const std::string bytes = base64_decode(
      "DTMzMzMzMzMzMzMzMzMzMzMwMzMyCjAKMCAwIDAKMSAwIDAKMCAxIDAKMCAwIDEKMSAwIDAgMAowIDEgMCAwCjAgMCAxIDAKMCAw"
      "IDAgMQoAMwohTgAAAAAAAAAAAAAAADIKMQ==");
  const std::string e = error_of(bytes, "ub.ptx");
  EXPECT_NE(e.find("ub.ptx: line 2: scan 1 header: expected the numbers of columns and rows as integers"),
            std::string::npos) << e;
  EXPECT_NE(e.find("e+19 and 0"), std::string::npos) << e;
}

TEST(HostileHeader, PtxCountsLargerThanTheFileAreRefusedBeforeAllocating) {
  std::string text = "100000\n100000\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n1 2 3\n";
  const std::string e = error_of(text, "big.ptx");
  EXPECT_NE(e.find("100000 columns x 100000 rows = 10000000000 points, but only"), std::string::npos) << e;
}

TEST(HostileHeader, PlyStationIdBeyondAnyScanIsAnError) {
  // The 152-byte file of the issue allocated 4 GB (stations.resize(max + 1)).
  std::string text = ply_header("ascii", 2, kXyz + "property int station\n") + "0 0 0 0\n1 0 0 5000000\n";
  EXPECT_EQ(error_of(text, "station.ply"), "station.ply: vertex station ids must be from 0 to 99999, got 5000000");
  std::string negative = ply_header("ascii", 1, kXyz + "property int station\n") + "0 0 0 -3\n";
  EXPECT_EQ(error_of(negative, "neg.ply"), "neg.ply: vertex station ids must be from 0 to 99999, got -3");
  std::string fine = ply_header("ascii", 2, kXyz + "property int station\n") + "0 0 0 0\n1 0 0 3\n";
  EXPECT_EQ(read_text(fine, "ok.ply").cloud.stations.size(), 4u);
}

TEST(HostileFile, FifoIsRefusedAtOnce) {
  const fs::path dir = temp_dir("fifo");
  const fs::path fifo = dir / "pipe.pts";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    rq::read_point_cloud(fifo.string());
    FAIL() << "a FIFO was read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read '" + fifo.string() + "': a FIFO, expected a regular file");
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  EXPECT_THROW(rq::read_point_cloud(dir.string() + "/"), std::runtime_error);  // a folder
}

TEST(HostileFile, TruncatedWhileReadIsAnErrorNotABusError) {
  const fs::path dir = temp_dir("truncate");
  const fs::path path = dir / "shrinks.xyz";
  {
    std::string text;
    text.reserve(24 << 20);
    char line[64];
    for (int i = 0; i < 1200000; ++i) {
      std::snprintf(line, sizeof line, "%d.125 %d.25 %d.5\n", i % 1000, i % 777, i % 333);
      text += line;
    }
    spill(path, text);
  }
  bool truncated = false;
  auto cut_once = [&](float) {  // the first progress report: cut the file while it is mapped
    if (!truncated) truncated = ::truncate(path.c_str(), 4096) == 0;
    return true;
  };
  try {
    rq::read_point_cloud(path.string(), {}, cut_once);
    FAIL() << "the truncated file was read without an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the file changed while it was read"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(truncated);
}

// ---- meshes, messages ------------------------------------------------------------------------

TEST(HostileMesh, BinaryMeshWithNanVertexIsAnErrorLikeAscii) {
  std::string text = ply_header("binary_little_endian", 3, kXyz, 1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (float v : {0.f, 0.f, 0.f, 1.f, nan, 0.f, 0.f, 1.f, 0.f}) put_le(text, v);
  text.push_back(char(3));
  for (int32_t k : {0, 1, 2}) put_le(text, k);
  EXPECT_EQ(error_of(text, "nan_mesh.ply"), "nan_mesh.ply: a mesh with non-finite vertex coordinates (1 vertices)");
  std::string ascii = ply_header("ascii", 3, kXyz, 1) + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n";
  EXPECT_EQ(error_of(ascii, "nan_mesh_ascii.ply"), "nan_mesh_ascii.ply: a mesh with non-finite vertex coordinates");
}

TEST(HostileMessages, AllNoReturnPtxSaysSo) {
  std::string text = "1\n2\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n0 0 0 0.5\n0 0 0 0.5\n";
  EXPECT_EQ(error_of(text, "empty.ptx"), "empty.ptx: no points (2 no-return cells (0 0 0))");
  EXPECT_EQ(error_of("nan 0 0\ninf 1 1\n", "nan.xyz"), "nan.xyz: no finite points (2 rows with NaN or inf)");
}

TEST(HostileMessages, BlankLinesInAsciiPlyAreNotVertices) {
  std::string text = ply_header("ascii", 3, kXyz, 1) + "0 0 0\n\n1 0 0\n  \n0 1 0\n\n3 0 1 2\n";
  auto r = read_text(text, "blank.ply");
  EXPECT_EQ(r.cloud.size(), 3);
  ASSERT_EQ(r.cloud.faces.rows(), 1);
  EXPECT_EQ(r.cloud.faces(0, 2), 2);
}

TEST(HostileMessages, Utf8ByteOrderMarkIsAccepted) {
  const std::string bom = "\xEF\xBB\xBF";
  EXPECT_EQ(read_text(bom + "1 2 3\n4 5 6\n", "bom.xyz").cloud.size(), 2);
  EXPECT_EQ(read_text(bom + "x,y,z\n1,2,3\n", "bom.csv").cloud.size(), 1);
  EXPECT_EQ(read_text(bom + "1\n1 2 3 4\n", "bom.pts").cloud.size(), 1);
  EXPECT_EQ(read_text(bom + ply_header("ascii", 1, kXyz) + "1 2 3\n", "bom.ply").cloud.size(), 1);
}

TEST(HostileMessages, NonUtf8AndNulBytesAreShownEscapedWithFileAndLine) {
  const std::string e = error_of("1 2 3\n\xff\xfe 5 6\n", "latin.xyz");
  EXPECT_EQ(e, "latin.xyz: line 2: column 1: '\\xff\\xfe' is not a number");
  const std::string nul = error_of(std::string("1 2 3\n4 5\0 6\n", 13), "nul.pts");
  EXPECT_EQ(nul, "nul.pts: line 2: column 2: '5\\x00' is not a number");
  EXPECT_TRUE(only_ascii(e) && only_ascii(nul));
  const std::string header = error_of("ply\nformat ascii 1.0\n\xc3(bad\nend_header\n", "h.ply");
  EXPECT_TRUE(only_ascii(header)) << header;
  EXPECT_NE(header.find("h.ply: line 3: unexpected header line '\\xc3(bad'"), std::string::npos) << header;
}

// ---- writers ---------------------------------------------------------------------------------

rq::PointCloud small_cloud(int n) {
  rq::PointCloud c;
  c.positions.resize(n, 3);
  c.intensity.resize(n);
  for (int i = 0; i < n; ++i) {
    c.positions.row(i) << float(i), float(2 * i), 0.5f;
    c.intensity[i] = i % 2 ? 954.f : 0.4172f;
  }
  return c;
}

size_t files_in(const fs::path& dir) {
  size_t n = 0;
  for (auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

TEST(HostileWrite, CancelledWriteLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = temp_dir("atomic");
  for (const char* ext : {"ply", "pts"}) {
    const fs::path path = dir / (std::string("out.") + ext);
    spill(path, "the old content");
    rq::PointCloud c = small_cloud(300000);
    auto cancel_part_way = [](float f) { return f < 0.2f; };
    EXPECT_THROW(rq::write_point_cloud(path.string(), c, {}, cancel_part_way), rq::Cancelled) << ext;
    EXPECT_EQ(slurp(path), "the old content") << ext;
    EXPECT_EQ(files_in(dir), 1u) << ext;  // the temporary file is gone
    fs::remove(path);
  }
  const fs::path missing = dir / "no_such_folder" / "x.ply";
  EXPECT_THROW(rq::write_point_cloud(missing.string(), small_cloud(3)), std::runtime_error);
}

TEST(HostileWrite, WritingOntoTheFileJustReadIsSafe) {
  const fs::path dir = temp_dir("same");
  const fs::path path = dir / "scan.ply";
  rq::write_point_cloud(path.string(), small_cloud(1000));
  auto r = rq::read_point_cloud(path.string());
  rq::write_point_cloud(path.string(), r.cloud);  // `normals in.ply in.ply`
  auto back = rq::read_point_cloud(path.string());
  EXPECT_EQ(back.cloud.size(), 1000);
  EXPECT_EQ(back.cloud.positions, r.cloud.positions);
  EXPECT_EQ(files_in(dir), 1u);
}

TEST(HostileWrite, PtsKeepsIntensityValuesAndScans) {
  const fs::path dir = temp_dir("pts");
  rq::PointCloud c = small_cloud(5);
  c.station.resize(5);
  c.station << 1, 0, 1, 0, 1;
  c.stations.resize(2);
  const fs::path path = dir / "scans.pts";
  rq::write_pts(path.string(), c);
  auto r = rq::read_point_cloud(path.string());
  ASSERT_EQ(r.cloud.size(), 5);
  EXPECT_EQ(r.report.scans, 2u);
  ASSERT_TRUE(r.cloud.has_stations());
  // Scan 0 first (rows 1, 3), then scan 1 (rows 0, 2, 4), each in its original order.
  const int from[5] = {1, 3, 0, 2, 4};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(r.cloud.station[i], i < 2 ? 0 : 1);
    EXPECT_FLOAT_EQ(r.cloud.positions(i, 0), c.positions(from[i], 0));
    EXPECT_FLOAT_EQ(r.cloud.intensity[i], c.intensity[from[i]]);  // 954 and 0.4172, not 0 or 1
  }
  EXPECT_NE(slurp(path).find("0.4172"), std::string::npos);
}

// ---- spacing, ball radius, cancellation -------------------------------------------------------

rq::RowMatX3f grid(int side, float step) {
  rq::RowMatX3f P(side * side, 3);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) P.row(i * side + j) << i * step, j * step, 0.f;
  return P;
}

TEST(HostileSpacing, OneFarOutlierDoesNotInflateTheSpacing) {
  rq::RowMatX3f P = grid(30, 0.01f);
  const float clean = rq::mean_spacing(P);
  P.row(0) << 1000.f, 0.f, 0.f;  // one point a kilometre off
  EXPECT_NEAR(rq::mean_spacing(P), clean, 1e-4f);  // was ~1.1 m (the outlier's distance / 900)
  rq::SpacingOptions sampled;
  sampled.max_queries = 200;
  sampled.ignore_duplicates = true;
  EXPECT_NEAR(rq::mean_spacing(P, sampled), clean, 1e-4f);
}

TEST(HostileSpacing, DistantClustersAreNotCalledJustCollinear) {
  rq::RowMatX3f A = grid(20, 0.01f);
  rq::RowMatX3f P(2 * A.rows(), 3);
  P << A, A.rowwise() + Eigen::RowVector3f(1e6f, 0.f, 0.f);
  rq::RowMatX3f N = rq::RowMatX3f::Zero(P.rows(), 3);
  N.col(2).setOnes();
  try {
    rq::ball_pivoting(P, N);
    FAIL() << "meshed two clusters 1000 km apart";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("collinear at this scale: they span 1e+06 but lie within 0.09"),
              std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("far outliers or distant clusters"), std::string::npos) << e.what();
  }
}

template <class F>
double seconds_until_cancelled(F&& work) {
  const auto t0 = std::chrono::steady_clock::now();
  bool asked = false;
  auto progress = [&](float) {
    if (!asked) {
      asked = true;
      return true;
    }
    return false;  // the second report cancels
  };
  EXPECT_THROW(work(rq::ProgressCallback(progress)), rq::Cancelled);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(HostileCancel, HugeKNeighboursCancelWithinASecond) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  rq::RowMatX3f P(10000, 3);
  for (Eigen::Index i = 0; i < P.rows(); ++i) P.row(i) << u(rng), u(rng), u(rng);
  rq::PointIndex index(P);
  EXPECT_LT(seconds_until_cancelled([&](const rq::ProgressCallback& p) { index.knn(P, 5000, p); }), 1.0);
  rq::NormalOptions no;
  no.k = 5000;
  EXPECT_LT(seconds_until_cancelled([&](const rq::ProgressCallback& p) {
              rq::estimate_normals(P, no, p);
            }), 1.5);
  rq::OutlierOptions oo;
  oo.k = 4000;
  EXPECT_LT(seconds_until_cancelled([&](const rq::ProgressCallback& p) {
              rq::statistical_outlier_mask(P, oo, p);
            }), 1.5);
}

}  // namespace
