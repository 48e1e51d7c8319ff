// Known-answer tests for the scan readers and writers.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "reliquary/scan_io.h"
#include "test_helpers.h"

namespace {

using rq::read_point_cloud_from_memory;

rq::ReadResult read_text(const std::string& text, const std::string& name) {
  return read_point_cloud_from_memory(text.data(), text.size(), name);
}

// Any exception: the reader's parse errors are std::runtime_error, its argument errors std::invalid_argument.
std::string error_of(const std::string& text, const std::string& name) {
  return rq::test::error_of<std::exception>([&] { read_text(text, name); });
}

std::string temp_path(const std::string& file) {
  auto dir = std::filesystem::temp_directory_path() / "reliquary_native_tests";
  std::filesystem::create_directories(dir);
  return (dir / file).string();
}

TEST(Pts, SevenColumnsWithCountLine) {
  auto r = read_text("2\r\n1 2 3 -100 10 20 30\r\n4 5 6 200 40 50 60\r\n", "a.pts");
  ASSERT_EQ(r.cloud.size(), 2);
  EXPECT_FLOAT_EQ(r.cloud.positions(1, 2), 6.f);
  EXPECT_FLOAT_EQ(r.cloud.intensity[0], -100.f);
  EXPECT_EQ(int(r.cloud.colors(1, 0)), 40);
  EXPECT_FALSE(r.cloud.has_stations());
  EXPECT_EQ(r.report.scans, 1u);
}

TEST(Pts, ThreeFourAndSixColumns) {
  EXPECT_EQ(read_text("1 2 3\n4 5 6\n", "a.pts").cloud.size(), 2);
  auto four = read_text("1 2 3 7\n", "a.pts");
  EXPECT_TRUE(four.cloud.has_intensity());
  EXPECT_FALSE(four.cloud.has_colors());
  auto six = read_text("1 2 3 7 8 9\n", "a.pts");
  EXPECT_TRUE(six.cloud.has_colors());
  EXPECT_FALSE(six.cloud.has_intensity());
  EXPECT_EQ(int(six.cloud.colors(0, 2)), 9);
}

TEST(Pts, SeveralScansEachBehindItsCountLine) {
  auto r = read_text("2\n0 0 0 1\n1 0 0 1\n\n3\n0 1 0 2\n0 2 0 2\n0 3 0 2\n", "multi.pts");
  ASSERT_EQ(r.cloud.size(), 5);
  EXPECT_EQ(r.report.scans, 2u);
  ASSERT_TRUE(r.cloud.has_stations());
  EXPECT_EQ(r.cloud.station[1], 0);
  EXPECT_EQ(r.cloud.station[2], 1);
  EXPECT_EQ(r.cloud.stations.size(), 2u);
}

TEST(Pts, ManyChunksKeepOrderAndLineNumbers) {
  std::string text = "300000\n";
  for (int i = 0; i < 300000; ++i) text += std::to_string(i) + ".5 1 2 3 4 5 6\n";
  auto r = read_text(text, "big.pts");
  ASSERT_EQ(r.cloud.size(), 300000);
  EXPECT_FLOAT_EQ(r.cloud.positions(299999, 0), 299999.5f - float(r.cloud.offset.x()));
  text.replace(text.rfind("1 2 3"), 1, "x");
  EXPECT_EQ(error_of(text, "big.pts"), "big.pts: line 300001: column 2: 'x' is not a number");
}

TEST(Pts, NonFiniteRowsAreDroppedAndCounted) {
  auto r = read_text("1 2 3\nnan 0 0\n4 inf 6\n7 8 9\n", "a.pts");
  EXPECT_EQ(r.cloud.size(), 2);
  EXPECT_EQ(r.report.dropped_nonfinite, 2u);
  EXPECT_FLOAT_EQ(r.cloud.positions(1, 0), 7.f);
}

TEST(Pts, BadInputNamesFileLineAndProblem) {
  EXPECT_EQ(error_of("", "e.pts"), "e.pts: empty file");
  EXPECT_EQ(error_of("1 2 3\n4 5 abc\n", "b.pts"), "b.pts: line 2: column 3: 'abc' is not a number");
  EXPECT_EQ(error_of("1 2 3\n4 5\n", "b.pts"), "b.pts: line 2: expected 3 columns, got 2");
  EXPECT_EQ(error_of("3\n1 2 3\n4 5 6\n", "c.pts"), "c.pts: line 1: count line declares 3 points but 2 follow");
  EXPECT_EQ(error_of("1 2 3 4 5\n", "d.pts"),
            "d.pts: line 1: expected 3, 4, 6 or 7 columns (x y z [intensity] [r g b]), got 5");
  EXPECT_EQ(error_of("1 2 3 4 300 0 0\n", "c.pts"), "c.pts: line 1: colour value 300.000000 outside 0..255 (column 5)");
  EXPECT_EQ(error_of("nan nan nan\n", "n.pts"), "n.pts: no finite points (1 rows with NaN or inf)");
  EXPECT_EQ(error_of("1 2 3\n", "x.foo"), "x.foo: unsupported file type '.foo' (expected .pts, .ptx, .xyz, .txt, .csv, .ply or .e57)");
}

TEST(Offset, LargeCoordinatesGetARoundOffset) {
  auto r = read_text("512345.125 5401234.5 101.25\n512346.125 5401235.5 102.25\n", "survey.xyz");
  EXPECT_DOUBLE_EQ(r.cloud.offset.x(), 512300.0);
  EXPECT_DOUBLE_EQ(r.cloud.offset.y(), 5401200.0);
  EXPECT_DOUBLE_EQ(r.cloud.offset.z(), 100.0);
  EXPECT_FLOAT_EQ(r.cloud.positions(0, 0), 45.125f);
  auto small = read_text("1 2 3\n", "small.xyz");
  EXPECT_TRUE(small.cloud.offset.isZero());
}

TEST(Offset, RoundTripThroughPlyAndPtsKeepsSurveyCoordinates) {
  const double x0 = 512345.123456, y0 = 5401234.654321, z0 = 98.765432;
  std::string text;
  for (int i = 0; i < 100; ++i) {
    char line[128];
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f\n", x0 + i * 0.37, y0 - i * 0.11, z0 + i * 0.05);
    text += line;
  }
  auto r = read_text(text, "survey.xyz");
  for (const char* ext : {"ply", "pts"}) {
    const std::string path = temp_path(std::string("roundtrip.") + ext);
    rq::write_point_cloud(path, r.cloud);
    auto back = rq::read_point_cloud(path);
    ASSERT_EQ(back.cloud.size(), 100);
    for (int i = 0; i < 100; ++i) {
      const double want[3] = {x0 + i * 0.37, y0 - i * 0.11, z0 + i * 0.05};
      for (int c = 0; c < 3; ++c) {
        const double got = double(back.cloud.positions(i, c)) + back.cloud.offset[c];
        EXPECT_NEAR(got, want[c], 1e-5) << ext << " point " << i;  // float32 local part: ~4e-6 m at 60 m
      }
    }
  }
}

TEST(Xyz, SeparatorsAndHeader) {
  auto r = read_text("x,y,z,red,green,blue\n1,2,3,10,20,30\n4,5,6,40,50,60\n", "a.csv");
  ASSERT_EQ(r.cloud.size(), 2);
  EXPECT_EQ(int(r.cloud.colors(1, 1)), 50);
  auto t = read_text("//X Y Z Nx Ny Nz\n1\t2\t3\t0\t0\t1\n", "a.txt");
  ASSERT_TRUE(t.cloud.has_normals());
  EXPECT_FLOAT_EQ(t.cloud.normals(0, 2), 1.f);
  EXPECT_EQ(error_of("a,b,c\n1,2,3\n", "h.csv"), "h.csv: line 1: header line names no x, y and z columns");
}

TEST(Ptx, TwoScansWithTransformsAndNoReturns) {
  // Scan 1: identity at the origin; scan 2: translated by (10, 0, 0), rotated 90 degrees about z.
  std::string text =
      "2\n1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n"
      "1 2 3 0.5\n0 0 0 0.5\n"
      "1\n2\n10 0 0\n0 1 0\n-1 0 0\n0 0 1\n0 1 0 0\n-1 0 0 0\n0 0 1 0\n10 0 0 1\n"
      "1 0 0 0.25\n0 2 1 0.75\n";
  auto r = read_text(text, "s.ptx");
  ASSERT_EQ(r.cloud.size(), 3);
  EXPECT_EQ(r.report.no_return, 1u);
  EXPECT_EQ(r.report.scans, 2u);
  ASSERT_EQ(r.cloud.stations.size(), 2u);
  EXPECT_DOUBLE_EQ(r.cloud.stations[1].position.x(), 10.0);
  EXPECT_EQ(r.cloud.station[0], 0);
  EXPECT_EQ(r.cloud.station[2], 1);
  // (1,0,0) in scan 2 -> rotated to (0,1,0) + (10,0,0).
  EXPECT_NEAR(r.cloud.positions(1, 0), 10.f, 1e-6);
  EXPECT_NEAR(r.cloud.positions(1, 1), 1.f, 1e-6);
  // (0,2,1) -> (-2,0,1) + (10,0,0).
  EXPECT_NEAR(r.cloud.positions(2, 0), 8.f, 1e-6);
  EXPECT_NEAR(r.cloud.positions(2, 2), 1.f, 1e-6);
  EXPECT_FLOAT_EQ(r.cloud.intensity[2], 0.75f);
}

TEST(Ptx, TruncatedScanIsAnError) {
  std::string text = "2\n2\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n1 2 3 0.5\n";
  EXPECT_EQ(error_of(text, "t.ptx"),
            "t.ptx: line 11: scan 1 declares 2 columns x 2 rows = 4 points, but only 1 lines follow");
  EXPECT_EQ(error_of("2\n2\n0 0\n", "h.ptx"),
            "h.ptx: line 3: scan 1 header: expected 3 numbers (scanner position), got 2");
}

std::string ply_header(const std::string& format, int vertices, const std::string& props, int faces = -1) {
  std::string h = "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(vertices) + "\n" + props;
  if (faces >= 0) h += "element face " + std::to_string(faces) + "\nproperty list uchar int vertex_indices\n";
  return h + "end_header\n";
}

TEST(Ply, AsciiWithFacesAndUnknownProperties) {
  std::string text = ply_header("ascii", 4, "property float x\nproperty float y\nproperty float z\nproperty float quality\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n", 1) +
                     "0 0 0 9 255 0 0\n1 0 0 9 0 255 0\n1 1 0 9 0 0 255\n0 1 0 9 1 2 3\n4 0 1 2 3\n";
  auto r = read_text(text, "q.ply");
  ASSERT_EQ(r.cloud.size(), 4);
  ASSERT_EQ(r.cloud.faces.rows(), 2);  // the quad becomes two triangles
  EXPECT_EQ(r.cloud.faces(1, 2), 3);
  EXPECT_EQ(int(r.cloud.colors(3, 2)), 3);
}

template <class T>
void put_be(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  for (int k = int(sizeof(T)) - 1; k >= 0; --k) s.push_back(b[k]);
}

TEST(Ply, BinaryBigEndianDoubles) {
  std::string text = ply_header("binary_big_endian", 2, "property double x\nproperty double y\nproperty double z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n");
  for (int i = 0; i < 2; ++i) {
    put_be(text, 1.5 + i);
    put_be(text, -2.25);
    put_be(text, 1e-3);
    text += std::string{char(10 + i), char(20), char(30)};
  }
  auto r = read_text(text, "be.ply");
  ASSERT_EQ(r.cloud.size(), 2);
  EXPECT_FLOAT_EQ(r.cloud.positions(1, 0), 2.5f);
  EXPECT_FLOAT_EQ(r.cloud.positions(0, 1), -2.25f);
  EXPECT_EQ(int(r.cloud.colors(1, 0)), 11);
  EXPECT_EQ(r.report.format, "ply-binary-be");
}

TEST(Ply, BinaryLittleEndianRoundTripWithEverything) {
  rq::PointCloud c;
  c.positions.resize(3, 3);
  c.positions << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  c.colors.resize(3, 3);
  c.colors << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  c.normals.resize(3, 3);
  c.normals << 0, 0, 1, 0, 0, 1, 0, 0, 1;
  c.intensity.resize(3);
  c.intensity << 0.1f, 0.2f, 0.3f;
  c.station.resize(3);
  c.station << 0, 1, 1;
  c.stations.resize(2);
  c.stations[1].position = {1, 2, 3};
  c.stations[1].has_position = true;
  c.labels["part"] = rq::VecXi::Constant(3, 7);
  c.faces.resize(1, 3);
  c.faces << 0, 1, 2;
  const std::string path = temp_path("everything.ply");
  rq::write_ply(path, c);
  auto r = rq::read_point_cloud(path);
  EXPECT_EQ(r.cloud.positions, c.positions);
  EXPECT_EQ(r.cloud.colors, c.colors);
  EXPECT_EQ(r.cloud.normals, c.normals);
  EXPECT_EQ(r.cloud.intensity, c.intensity);
  EXPECT_EQ(r.cloud.station, c.station);
  EXPECT_EQ(r.cloud.labels.at("part"), c.labels["part"]);
  EXPECT_EQ(r.cloud.faces, c.faces);
  ASSERT_EQ(r.cloud.stations.size(), 2u);
  EXPECT_TRUE(r.cloud.stations[1].has_position);
  EXPECT_FALSE(r.cloud.stations[0].has_position);
  EXPECT_DOUBLE_EQ(r.cloud.stations[1].position.z(), 3.0);
}

TEST(Ply, BadInputNamesTheProblem) {
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  std::string truncated = ply_header("binary_little_endian", 3, xyz) + std::string(20, '\0');
  EXPECT_EQ(error_of(truncated, "t.ply"),
            "t.ply: truncated: vertex 1 of 3 declared in the header extends past the end of the file "
            "(byte offset 115, file size 135)");
  std::string lying = ply_header("ascii", 1, xyz) + "1 2 3\n4 5 6\n";
  EXPECT_EQ(error_of(lying, "l.ply"),
            "l.ply: the header's counts do not match the data: more lines follow the last declared "
            "element (byte offset 106)");
  EXPECT_EQ(error_of(ply_header("ascii", 3, xyz) + "1 2 3\n", "s.ply"),
            "s.ply: header declares 3 vertex items, but the file ends after 1");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 1\nproperty int64 x\nend_header\n", "u.ply"),
            "u.ply: line 4: unsupported PLY property type 'int64'");
  EXPECT_EQ(error_of("", "e.ply"), "e.ply: empty file");
  EXPECT_EQ(error_of("hello", "n.ply"), "n.ply: line 1: not a PLY file (it does not start with 'ply')");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 1\n", "h.ply"), "h.ply: truncated header (no end_header)");
  std::string bad_face = ply_header("ascii", 3, xyz, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n";
  EXPECT_EQ(error_of(bad_face, "f.ply"), "f.ply: face 0 names vertex 5 but there are 3 vertices");
}

}  // namespace
