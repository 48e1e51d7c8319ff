// E57: files built by hand here (bit packing of every width 1..64, records straddling packets
// and pages, invalid states, spherical coordinates, damaged pages, impossible counts), and the
// writer -> reader round trip (poses, stations, colours, intensity, normals, labels).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "reliquary/e57_io.h"
#include "reliquary/scan_io.h"

namespace {

std::string temp_path(const std::string& file) {
  auto dir = std::filesystem::temp_directory_path() / "reliquary_native_tests";
  std::filesystem::create_directories(dir);
  return (dir / file).string();
}

// A prototype field for the hand-built files: its XML element and its raw (unsigned) values.
struct HandField {
  std::string xml;
  int bits = 0;
  std::vector<uint64_t> raw;
};

uint64_t physical_of(uint64_t logical) { return logical / 1020 * 1024 + logical % 1020; }

void put_le(std::string& s, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) s.push_back(char((v >> (8 * i)) & 0xff));
}

struct HandScan {
  std::vector<HandField> fields;
  int64_t records = 0;
  int packets = 3;
  std::string scan_xml;   // extra children of the vectorChild (pose, limits)
  int64_t declared = -1;  // recordCount written in the XML (-1: records)
  std::string name = "hand";
};

// An E57 file: per scan, the fields' bytestreams (LSB-first bit packing, written here
// independently of the library's writer) cut into `packets` data packets at byte positions
// that do not follow record boundaries; then the whole cut into CRC-checked 1024-byte pages.
std::string hand_e57_scans(const std::vector<HandScan>& scans) {
  std::string logical(48, '\0');
  std::string children;
  int index = 0;
  for (const HandScan& sc : scans) {
    const auto& fields = sc.fields;
    const int64_t records = sc.records;
    const int packets = sc.packets;
    std::vector<std::string> streams;
    for (const HandField& f : fields) {
      std::string s;
      uint64_t acc = 0;
      int n = 0;
      for (int64_t i = 0; i < records; ++i) {
        for (int b = 0; b < f.bits; ++b) {  // bit by bit: slow, obviously right
          acc |= ((f.raw[size_t(i)] >> b) & 1ull) << n;
          if (++n == 8) {
            s.push_back(char(acc));
            acc = 0, n = 0;
          }
        }
      }
      if (n) s.push_back(char(acc));
      streams.push_back(s);
    }
    while (logical.size() % 4) logical.push_back(0);
    const uint64_t section_logical = logical.size();
    std::string body;
    for (int p = 0; p < packets; ++p) {
      std::string packet;
      packet.push_back(1), packet.push_back(0);
      put_le(packet, 0, 2);  // length - 1, patched below
      put_le(packet, fields.size(), 2);
      std::vector<std::string> parts;
      for (const std::string& s : streams) {
        const size_t a = s.size() * p / packets, b = s.size() * (p + 1) / packets;
        parts.push_back(s.substr(a, b - a));
        put_le(packet, parts.back().size(), 2);
      }
      for (const auto& part : parts) packet += part;
      while (packet.size() % 4) packet.push_back(0);
      const uint16_t lm1 = uint16_t(packet.size() - 1);
      std::memcpy(&packet[2], &lm1, 2);
      body += packet;
    }
    std::string section;
    section.push_back(1);
    section.append(7, '\0');
    put_le(section, 32 + body.size(), 8);
    put_le(section, physical_of(section_logical + 32), 8);
    put_le(section, 0, 8);
    logical += section + body;
    std::string proto;
    for (const HandField& f : fields) proto += "      " + f.xml + "\n";
    children += "<vectorChild type=\"Structure\"><guid type=\"String\"><![CDATA[{scan" +
                (index ? std::to_string(index) : std::string()) + "}]]></guid>"
                "<name type=\"String\"><![CDATA[" + sc.name + "]]></name>" + sc.scan_xml +
                "<points type=\"CompressedVector\" fileOffset=\"" + std::to_string(physical_of(section_logical)) +
                "\" recordCount=\"" + std::to_string(sc.declared >= 0 ? sc.declared : records) + "\">\n"
                "    <prototype type=\"Structure\">\n" + proto + "    </prototype>\n"
                "    <codecs type=\"Vector\" allowHeterogeneousChildren=\"1\"/>\n</points></vectorChild>\n";
    ++index;
  }
  while (logical.size() % 4) logical.push_back(0);
  const std::string xml =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<e57Root type=\"Structure\" "
      "xmlns=\"http://www.astm.org/COMMIT/E57/2010-e57-v1.0\">\n"
      "<formatName type=\"String\"><![CDATA[ASTM E57 3D Imaging Data File]]></formatName>\n"
      "<guid type=\"String\"><![CDATA[{file}]]></guid>\n<versionMajor type=\"Integer\">1</versionMajor>\n"
      "<versionMinor type=\"Integer\"/>\n<data3D type=\"Vector\" allowHeterogeneousChildren=\"1\">\n" + children +
      "</data3D>\n<images2D type=\"Vector\" allowHeterogeneousChildren=\"1\"/>\n</e57Root>\n";
  const uint64_t xml_logical = logical.size();
  logical += xml;
  // Pages.
  std::string file;
  for (size_t at = 0; at < logical.size(); at += 1020) {
    std::string page = logical.substr(at, 1020);
    page.resize(1020, '\0');
    const uint32_t c = rq::crc32c(page.data(), page.size());
    page.push_back(char(c >> 24)), page.push_back(char(c >> 16)), page.push_back(char(c >> 8)), page.push_back(char(c));
    file += page;
  }
  std::string h = "ASTM-E57";
  put_le(h, 1, 4), put_le(h, 0, 4), put_le(h, file.size(), 8), put_le(h, physical_of(xml_logical), 8);
  put_le(h, xml.size(), 8), put_le(h, 1024, 8);
  std::memcpy(&file[0], h.data(), 48);
  const uint32_t c = rq::crc32c(file.data(), 1020);
  file[1020] = char(c >> 24), file[1021] = char(c >> 16), file[1022] = char(c >> 8), file[1023] = char(c);
  return file;
}

std::string hand_e57(const std::vector<HandField>& fields, int64_t records, int packets = 3,
                     const std::string& scan_xml = "", int64_t declared = -1) {
  HandScan s;
  s.fields = fields, s.records = records, s.packets = packets, s.scan_xml = scan_xml, s.declared = declared;
  return hand_e57_scans({s});
}

rq::ReadResult read_bytes(const std::string& bytes, const rq::ReadOptions& o = {}) {
  return rq::read_point_cloud_from_memory(bytes.data(), bytes.size(), "hand.e57", o);
}

std::string error_of(const std::string& bytes) {
  try {
    read_bytes(bytes);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

HandField constant_field(const std::string& name, int64_t records) {
  return {"<" + name + " type=\"Integer\" minimum=\"0\" maximum=\"0\"/>", 0, std::vector<uint64_t>(size_t(records), 0)};
}

uint64_t double_bits(double d) {
  uint64_t u;
  std::memcpy(&u, &d, 8);
  return u;
}

TEST(E57, Crc32cKnownAnswer) {
  // The check value of CRC-32C (Castagnoli) over "123456789".
  EXPECT_EQ(rq::crc32c("123456789", 9), 0xE3069283u);
  std::string long_input(1000, 'a');
  // Hardware and table paths agree with a byte-at-a-time reference.
  uint32_t ref = ~0u;
  for (unsigned char ch : long_input) {
    ref ^= ch;
    for (int k = 0; k < 8; ++k) ref = (ref & 1) ? (ref >> 1) ^ 0x82F63B78u : ref >> 1;
  }
  EXPECT_EQ(rq::crc32c(long_input.data(), long_input.size()), ~ref);
}

// Every bit width 1..64, values spanning the whole range, records straddling bytes, words,
// packets and pages (2 500 records in 3 packets over several pages).
TEST(E57, HandBuiltIntegerFieldsOfEveryWidth) {
  const int64_t n = 2500;
  std::mt19937_64 rng(15);
  for (int w = 1; w <= 64; ++w) {
    const int64_t minimum = w == 64 ? std::numeric_limits<int64_t>::min() : -(int64_t(1) << (w - 1)) + 7;
    const int64_t maximum = w == 64 ? std::numeric_limits<int64_t>::max() : minimum + int64_t((uint64_t(1) << w) - 1);
    HandField x{"<cartesianX type=\"Integer\" minimum=\"" + std::to_string(minimum) + "\" maximum=\"" +
                    std::to_string(maximum) + "\"/>", w, {}};
    HandField y{"<cartesianY type=\"Float\"/>", 64, {}};  // the value of X, as a double
    HandField z = constant_field("cartesianZ", n);
    HandField row{"<rowIndex type=\"Integer\" minimum=\"0\" maximum=\"" + std::to_string((int64_t(1) << std::min(w, 30)) - 1) + "\"/>",
                  std::min(w, 30), {}};
    HandField col{"<columnIndex type=\"Integer\" minimum=\"0\" maximum=\"100\"/>", 7, {}};  // misaligns the others
    std::vector<double> expect_x;
    for (int64_t i = 0; i < n; ++i) {
      uint64_t r = w == 64 ? rng() : rng() & ((uint64_t(1) << w) - 1);
      if (i == 0) r = 0;
      if (i == 1) r = w == 64 ? ~0ull : (uint64_t(1) << w) - 1;  // both ends of the range
      x.raw.push_back(r);
      const double value = double(int64_t(r + uint64_t(minimum)));
      expect_x.push_back(value);
      y.raw.push_back(double_bits(value));
      row.raw.push_back(r & ((uint64_t(1) << std::min(w, 30)) - 1));
      col.raw.push_back(uint64_t(i % 101));
    }
    const std::string bytes = hand_e57({x, col, y, z, row}, n);
    rq::ReadOptions o;
    o.offset = Eigen::Vector3d::Zero();
    auto r = read_bytes(bytes, o);
    ASSERT_EQ(r.cloud.size(), n) << "width " << w;
    const auto& rows = r.cloud.labels.at("row");
    const auto& cols = r.cloud.labels.at("column");
    int bad = 0;
    for (int64_t i = 0; i < n && bad < 5; ++i) {
      const double got = double(r.cloud.positions(i, 0));
      const double tol = std::abs(expect_x[size_t(i)]) * 1e-7 + 1e-6;
      if (std::abs(got - expect_x[size_t(i)]) > tol || std::abs(double(r.cloud.positions(i, 1)) - expect_x[size_t(i)]) > tol ||
          uint64_t(rows[i]) != row.raw[size_t(i)] || cols[i] != int(i % 101)) {
        ADD_FAILURE() << "width " << w << " record " << i << ": x " << got << " y " << r.cloud.positions(i, 1)
                      << " expected " << expect_x[size_t(i)] << ", row " << rows[i] << " expected " << row.raw[size_t(i)];
        ++bad;
      }
    }
  }
}

TEST(E57, ScaledIntegerAndSinglePrecision) {
  const int64_t n = 300;
  HandField x{"<cartesianX type=\"ScaledInteger\" minimum=\"-1000\" maximum=\"523287\" scale=\"0.001\" offset=\"10\"/>", 19, {}};
  HandField y{"<cartesianY type=\"Float\" precision=\"single\"/>", 32, {}};
  HandField z{"<cartesianZ type=\"Float\" precision=\"double\"/>", 64, {}};
  for (int64_t i = 0; i < n; ++i) {
    x.raw.push_back(uint64_t(i * 1700));
    const float fy = float(i) * 0.25f - 3.f;
    uint32_t u;
    std::memcpy(&u, &fy, 4);
    y.raw.push_back(u);
    z.raw.push_back(double_bits(-0.5 * double(i)));
  }
  auto r = read_bytes(hand_e57({x, y, z}, n, 2));
  ASSERT_EQ(r.cloud.size(), n);
  for (int64_t i = 0; i < n; i += 37) {
    EXPECT_NEAR(r.cloud.positions(i, 0), (double(i * 1700) - 1000) * 0.001 + 10, 1e-4);
    EXPECT_FLOAT_EQ(r.cloud.positions(i, 1), float(i) * 0.25f - 3.f);
    EXPECT_FLOAT_EQ(r.cloud.positions(i, 2), float(-0.5 * double(i)));
  }
}

TEST(E57, InvalidStatesDroppedAndCountedSphericalConverted) {
  const int64_t n = 40;
  HandField range{"<sphericalRange type=\"Float\"/>", 64, {}};
  HandField az{"<sphericalAzimuth type=\"Float\"/>", 64, {}};
  HandField el{"<sphericalElevation type=\"Float\"/>", 64, {}};
  HandField inv{"<sphericalInvalidState type=\"Integer\" minimum=\"0\" maximum=\"2\"/>", 2, {}};
  HandField inten{"<intensity type=\"Integer\" minimum=\"0\" maximum=\"1000\"/>", 10, {}};
  for (int64_t i = 0; i < n; ++i) {
    range.raw.push_back(double_bits(2.0 + double(i)));
    az.raw.push_back(double_bits(0.1 * double(i)));
    el.raw.push_back(double_bits(0.02 * double(i) - 0.3));
    inv.raw.push_back(uint64_t(i % 5 == 0 ? 2 : (i % 7 == 0 ? 1 : 0)));
    inten.raw.push_back(uint64_t(i * 20));
  }
  const std::string limits = "<intensityLimits type=\"Structure\"><intensityMinimum type=\"Integer\">0</intensityMinimum>"
                             "<intensityMaximum type=\"Integer\">2000</intensityMaximum></intensityLimits>";
  auto r = read_bytes(hand_e57({range, az, el, inv, inten}, n, 2, limits));
  int64_t kept = 0;
  for (int64_t i = 0; i < n; ++i) kept += (i % 5 != 0 && i % 7 != 0);
  ASSERT_EQ(r.cloud.size(), kept);
  EXPECT_EQ(r.report.no_return, size_t(n - kept));
  int64_t k = 0;
  for (int64_t i = 0; i < n; ++i) {
    if (i % 5 == 0 || i % 7 == 0) continue;
    const double rr = 2.0 + double(i), a = 0.1 * double(i), e = 0.02 * double(i) - 0.3;
    EXPECT_NEAR(r.cloud.positions(k, 0), rr * std::cos(e) * std::cos(a), 1e-4);
    EXPECT_NEAR(r.cloud.positions(k, 1), rr * std::cos(e) * std::sin(a), 1e-4);
    EXPECT_NEAR(r.cloud.positions(k, 2), rr * std::sin(e), 1e-4);
    EXPECT_FLOAT_EQ(r.cloud.intensity[k], float(i * 20) / 2000.f);  // normalised by intensityLimits
    ++k;
  }
}

TEST(E57, PoseAppliedAndStationRecorded) {
  const int64_t n = 10;
  HandField x{"<cartesianX type=\"Float\"/>", 64, {}}, y{"<cartesianY type=\"Float\"/>", 64, {}},
      z{"<cartesianZ type=\"Float\"/>", 64, {}};
  for (int64_t i = 0; i < n; ++i) {
    x.raw.push_back(double_bits(double(i))), y.raw.push_back(double_bits(0.0)), z.raw.push_back(double_bits(1.0));
  }
  // 90 degrees about z, then a survey-sized translation.
  const std::string pose = "<pose type=\"Structure\"><rotation type=\"Structure\"><w type=\"Float\">0.70710678118654757</w>"
                           "<x type=\"Float\"/><y type=\"Float\"/><z type=\"Float\">0.70710678118654757</z></rotation>"
                           "<translation type=\"Structure\"><x type=\"Float\">512345.25</x><y type=\"Float\">6123456.5</y>"
                           "<z type=\"Float\">101.125</z></translation></pose>";
  auto r = read_bytes(hand_e57({x, y, z}, n, 1, pose));
  ASSERT_EQ(r.cloud.size(), n);
  ASSERT_EQ(r.cloud.stations.size(), 1u);
  EXPECT_TRUE(r.cloud.stations[0].has_position);
  EXPECT_EQ(r.cloud.stations[0].name, "hand");
  EXPECT_EQ(r.cloud.stations[0].guid, "{scan}");
  EXPECT_DOUBLE_EQ(r.cloud.stations[0].position.y(), 6123456.5);
  EXPECT_GT(r.cloud.offset.cwiseAbs().maxCoeff(), 1000.0);  // a global offset was chosen
  for (int64_t i = 0; i < n; ++i) {
    const Eigen::Vector3d world = r.cloud.positions.row(i).cast<double>().transpose() + r.cloud.offset;
    EXPECT_NEAR(world.x(), 512345.25, 1e-3);
    EXPECT_NEAR(world.y(), 6123456.5 + double(i), 1e-3);
    EXPECT_NEAR(world.z(), 102.125, 1e-3);
  }
}

TEST(E57, DamagedPageNamedAndImpossibleCountRefused) {
  HandField x{"<cartesianX type=\"Float\"/>", 64, {}}, y{"<cartesianY type=\"Float\"/>", 64, {}},
      z{"<cartesianZ type=\"Float\"/>", 64, {}};
  for (int64_t i = 0; i < 400; ++i) {
    x.raw.push_back(double_bits(double(i))), y.raw.push_back(double_bits(1.0)), z.raw.push_back(double_bits(2.0));
  }
  std::string bytes = hand_e57({x, y, z}, 400);
  std::string damaged = bytes;
  damaged[2 * 1024 + 100] ^= 0x10;
  const std::string e = error_of(damaged);
  EXPECT_NE(e.find("page 2 "), std::string::npos) << e;
  EXPECT_NE(e.find("CRC-32C"), std::string::npos) << e;
  // A declared count far beyond what the section holds is refused (before allocating).
  const std::string huge = error_of(hand_e57({x, y, z}, 400, 3, "", int64_t(1) << 50));
  EXPECT_NE(huge.find("cannot hold"), std::string::npos) << huge;
  // Fewer bytes than the count needs (a lie smaller than the section) is an error too.
  const std::string lie = error_of(hand_e57({x, y, z}, 400, 3, "", 401));
  EXPECT_NE(lie.find("hand.e57"), std::string::npos) << lie;
  EXPECT_NE(error_of(bytes.substr(0, 2048)).find("truncated"), std::string::npos);
  EXPECT_NE(error_of("ASTM-E58" + bytes.substr(8)).find("signature"), std::string::npos);
}

// Real exports mix scans with and without colour or intensity, and empty scans: the cloud has
// the union of attributes (defaults where a scan has none), scans kept apart.
TEST(E57, ScansWithDifferentFieldsAndAnEmptyScan) {
  auto xyz = [](int64_t n, double base) {
    std::vector<HandField> f = {{"<cartesianX type=\"Float\"/>", 64, {}}, {"<cartesianY type=\"Float\"/>", 64, {}},
                                {"<cartesianZ type=\"Float\"/>", 64, {}}};
    for (int64_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) f[size_t(k)].raw.push_back(double_bits(base + double(i) + k));
    return f;
  };
  HandScan a, empty, b;
  a.fields = xyz(50, 0.0), a.records = 50, a.name = "plain";
  empty.fields = xyz(0, 0.0), empty.records = 0, empty.name = "nothing", empty.packets = 1;
  b.fields = xyz(30, 100.0), b.records = 30, b.name = "coloured";
  for (const char* c : {"colorRed", "colorGreen", "colorBlue"}) {
    HandField f{std::string("<") + c + " type=\"Integer\" minimum=\"0\" maximum=\"255\"/>", 8, {}};
    for (int64_t i = 0; i < 30; ++i) f.raw.push_back(uint64_t(i * 8));
    b.fields.push_back(f);
  }
  HandField rowf{"<rowIndex type=\"Integer\" minimum=\"0\" maximum=\"63\"/>", 6, {}};
  for (int64_t i = 0; i < 30; ++i) rowf.raw.push_back(uint64_t(i));
  b.fields.push_back(rowf);
  const std::string bytes = hand_e57_scans({a, empty, b});
  auto r = read_bytes(bytes);
  ASSERT_EQ(r.cloud.size(), 80);
  ASSERT_EQ(r.cloud.stations.size(), 3u);
  EXPECT_EQ(r.cloud.stations[1].name, "nothing");
  ASSERT_TRUE(r.cloud.has_colors());
  for (int64_t k = 0; k < 80; ++k) {
    const bool second = k >= 50;
    EXPECT_EQ(r.cloud.station[k], second ? 2 : 0);
    EXPECT_EQ(int(r.cloud.colors(k, 1)), second ? int((k - 50) * 8) : 0);
    EXPECT_EQ(r.cloud.labels.at("row")[k], second ? int32_t(k - 50) : -1);
    EXPECT_FLOAT_EQ(r.cloud.positions(k, 0), float(second ? 100.0 + double(k - 50) : double(k)));
  }
  rq::ReadOptions o;
  o.scans = {"coloured"};
  auto only = read_bytes(bytes, o);
  ASSERT_EQ(only.cloud.size(), 30);
  EXPECT_EQ(only.cloud.station[0], 0);
  EXPECT_EQ(only.cloud.stations.size(), 1u);
}

rq::PointCloud two_station_cloud(int64_t per_scan, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  rq::PointCloud c;
  c.offset = Eigen::Vector3d(512300.0, 6123400.0, 100.0);
  const int64_t n = 2 * per_scan;
  c.positions.resize(n, 3);
  c.colors.resize(n, 3);
  c.intensity.resize(n);
  c.normals.resize(n, 3);
  c.station.resize(n);
  c.labels["row"] = rq::VecXi(n);
  c.labels["column"] = rq::VecXi(n);
  for (int64_t i = 0; i < n; ++i) {
    c.station[i] = int32_t(i % 2);  // interleaved: the writer groups them
    c.positions.row(i) = Eigen::RowVector3f(float(u(rng)), float(u(rng)), float(u(rng)));
    for (int k = 0; k < 3; ++k) c.colors(i, k) = uint8_t(rng() % 256);
    c.intensity[i] = float(int(rng() % 4096) - 2048);
    Eigen::Vector3f nr(float(u(rng)), float(u(rng)), float(u(rng)) + 0.01f);
    c.normals.row(i) = nr.normalized().transpose();
    c.labels["row"][i] = int32_t(i / 7);
    c.labels["column"][i] = int32_t(i % 7);
  }
  rq::Station a, b;
  a.name = "north";
  a.position = c.offset + Eigen::Vector3d(1, 2, 1.5);
  a.has_position = true;
  b.name = "south";
  b.guid = "{11111111-2222-3333-4444-555555555555}";
  b.transform.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.1, 0.2, 1).normalized()).toRotationMatrix();
  b.transform.topRightCorner<3, 1>() = c.offset + Eigen::Vector3d(-2, 1, 1.6);
  b.position = b.transform.topRightCorner<3, 1>();
  b.has_position = true;
  c.stations = {a, b};
  return c;
}

TEST(E57, WriterReaderRoundTrip) {
  const rq::PointCloud c = two_station_cloud(20000, 3);
  const std::string path = temp_path("roundtrip.e57");
  rq::write_e57(path, c);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp-" + std::to_string(::getpid())));
  const rq::E57Info info = rq::e57_info(path);
  ASSERT_EQ(info.scans.size(), 2u);
  EXPECT_EQ(info.scans[0].name, "north");
  EXPECT_EQ(info.scans[1].guid, "{11111111-2222-3333-4444-555555555555}");
  EXPECT_EQ(info.scans[0].records, 20000);
  EXPECT_TRUE(info.scans[1].has_pose);

  auto r = rq::read_point_cloud(path);
  ASSERT_EQ(r.cloud.size(), c.size());
  ASSERT_EQ(r.cloud.stations.size(), 2u);
  EXPECT_EQ(r.cloud.stations[0].name, "north");
  EXPECT_EQ(r.cloud.stations[1].name, "south");
  EXPECT_LT((r.cloud.stations[0].position - c.stations[0].position).norm(), 1e-9);
  EXPECT_LT((r.cloud.stations[1].transform - c.stations[1].transform).norm(), 1e-9);
  // Scans come back grouped: scan 0 = the even input points, in order.
  double worst = 0;
  for (int64_t k = 0; k < r.cloud.size(); ++k) {
    const int s = r.cloud.station[k];
    const int64_t i = (s == 0 ? 2 * k : 2 * (k - 20000) + 1);
    ASSERT_EQ(c.station[i], s);
    const Eigen::Vector3d a = c.positions.row(i).cast<double>().transpose() + c.offset;
    const Eigen::Vector3d b = r.cloud.positions.row(k).cast<double>().transpose() + r.cloud.offset;
    worst = std::max(worst, (a - b).norm());
    ASSERT_EQ(r.cloud.colors.row(k), c.colors.row(i));
    // Integer intensities -2048..2047 are stored exactly, read back normalised by their limits.
    const float lo = c.intensity.minCoeff(), hi = c.intensity.maxCoeff();
    ASSERT_FLOAT_EQ(r.cloud.intensity[k], (c.intensity[i] - lo) / (hi - lo));
    ASSERT_LT((r.cloud.normals.row(k) - c.normals.row(i)).norm(), 1e-5);
    ASSERT_EQ(r.cloud.labels.at("row")[k], c.labels.at("row")[i]);
    ASSERT_EQ(r.cloud.labels.at("column")[k], c.labels.at("column")[i]);
  }
  // Quantised at 0.1 mm in each scan's own (rotated) frame: within half of it per axis there,
  // so within sqrt(3) / 2 of it in distance, plus float32 rounding of the local coordinates.
  EXPECT_LT(worst, std::sqrt(3.0) / 2 * 1e-4 + 3e-6);
  std::remove(path.c_str());
}

TEST(E57, WriterResolutionSubsetsAndCancel) {
  const rq::PointCloud c = two_station_cloud(3000, 4);
  const std::string path = temp_path("coarse.e57");
  rq::WriteOptions wo;
  wo.e57_resolution = 0.01;
  rq::write_point_cloud(path, c, wo);
  rq::ReadOptions o;
  o.scans = {"south"};
  auto south = rq::read_point_cloud(path, o);
  ASSERT_EQ(south.cloud.size(), 3000);
  ASSERT_EQ(south.cloud.stations.size(), 1u);
  EXPECT_EQ(south.cloud.stations[0].name, "south");
  double worst = 0;
  for (int64_t k = 0; k < 3000; ++k) {
    const Eigen::Vector3d a = c.positions.row(2 * k + 1).cast<double>().transpose() + c.offset;
    const Eigen::Vector3d b = south.cloud.positions.row(k).cast<double>().transpose() + south.cloud.offset;
    worst = std::max(worst, (a - b).norm());
  }
  EXPECT_LT(worst, std::sqrt(3.0) / 2 * 0.01 + 1e-5);
  EXPECT_GT(worst, 0.001);  // really quantised at 1 cm
  o.scans = {"0"};
  EXPECT_EQ(rq::read_point_cloud(path, o).cloud.stations[0].name, "north");
  o.scans = {"east"};
  try {
    rq::read_point_cloud(path, o);
    ADD_FAILURE() << "no error for an unknown scan";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'east'"), std::string::npos) << e.what();
  }
  // Cancel: reading and writing stop with rq::Cancelled; the cancelled write leaves nothing.
  EXPECT_THROW(rq::read_point_cloud(path, {}, [](float) { return false; }), rq::Cancelled);
  const std::string cancelled = temp_path("cancelled.e57");
  EXPECT_THROW(rq::write_e57(cancelled, c, {}, [](float) { return false; }), rq::Cancelled);
  EXPECT_FALSE(std::filesystem::exists(cancelled));
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(cancelled).parent_path()))
    EXPECT_EQ(entry.path().filename().string().find("cancelled.e57.tmp"), std::string::npos);
  std::remove(path.c_str());
}

TEST(E57, WidthsThroughTheWriter) {
  // Row labels of every range 1..31 bits: the writer packs them, the reader unpacks them.
  for (int w = 1; w <= 31; ++w) {
    rq::PointCloud c;
    const int64_t n = 777;
    c.positions.setZero(n, 3);
    c.labels["row"] = rq::VecXi(n);
    std::mt19937 rng(w);
    for (int64_t i = 0; i < n; ++i) {
      c.positions(i, 0) = float(i) * 0.001f;
      c.labels["row"][i] = int32_t(i == 0 ? 0 : (i == 1 ? (int64_t(1) << w) - 1 : int64_t(rng() % (uint64_t(1) << w))));
    }
    const std::string path = temp_path("widths.e57");
    rq::write_e57(path, c);
    const auto info = rq::e57_info(path);
    ASSERT_EQ(info.scans.at(0).fields.back().name, "rowIndex");
    EXPECT_EQ(info.scans[0].fields.back().bits, w);
    auto r = rq::read_point_cloud(path);
    ASSERT_EQ(r.cloud.size(), n);
    ASSERT_TRUE((r.cloud.labels.at("row").array() == c.labels["row"].array()).all()) << "width " << w;
    std::remove(path.c_str());
  }
  // Coordinates of 32..62 bits: a resolution that makes x's range need exactly w bits. (float32
  // positions cannot show the low bits, which the hand-built test checks exactly; this checks
  // the writer's packing of wide fields end to end.)
  for (int w = 32; w <= 62; ++w) {
    rq::PointCloud c;
    const int64_t n = 300;
    c.positions.setZero(n, 3);
    std::mt19937 rng(w);
    for (int64_t i = 0; i < n; ++i) c.positions(i, 0) = i == 0 ? 0.f : (i == 1 ? 8.f : float(rng() % 8000) * 0.001f);
    rq::E57WriteOptions o;
    o.resolution = 8.0 / (0.75 * double(uint64_t(1) << w));  // max raw 0.75 * 2^w: w bits
    const std::string path = temp_path("wide.e57");
    rq::write_e57(path, c, o);
    ASSERT_EQ(rq::e57_info(path).scans.at(0).fields.at(0).bits, w);
    auto r = rq::read_point_cloud(path);
    ASSERT_EQ(r.cloud.size(), n);
    for (int64_t i = 0; i < n; ++i)
      ASSERT_NEAR(r.cloud.positions(i, 0), c.positions(i, 0), 1e-6) << "width " << w << " point " << i;
    std::remove(path.c_str());
  }
}

}  // namespace
