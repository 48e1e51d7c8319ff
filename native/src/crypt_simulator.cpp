// The crypt's simulated scan, streamed station by station to a binary PLY (see tls_simulator.h).
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "detail/atomic_file.h"
#include "reliquary/scan_io.h"
#include "reliquary/tls_simulator.h"

namespace rq {

namespace {

// scan.ply written as it comes: room for the header (its vertex count and station comments are
// known only at the end) is reserved at the start and filled in when complete; the header's last
// comment pads it to the reserved size. Rows: x y z float, red green blue uchar, intensity float,
// station int, part int (little endian), as write_ply lays out the chapel's scan.
class StreamedScanPly {
 public:
  StreamedScanPly(const std::string& path, size_t stations) : path_(path), file_(path) {
    reserved_ = 4096 + 64 * stations;
    std::vector<char> zeros(reserved_, ' ');
    file_.write(zeros.data(), zeros.size());
  }

  void append(const TlsScan& one, int station) {
    const PointCloud& c = one.cloud;
    const VecXi& part = c.labels.at("part");
    const int64_t n = c.size();
    constexpr size_t stride = 12 + 3 + 4 + 4 + 4;
    const int64_t block = 1 << 16;
    std::vector<char> buf(size_t(block) * stride);
    for (int64_t b0 = 0; b0 < n; b0 += block) {
      const int64_t b1 = std::min(n, b0 + block);
      char* p = buf.data();
      for (int64_t i = b0; i < b1; ++i, p += stride) {
        const float xyz[3] = {c.positions(i, 0), c.positions(i, 1), c.positions(i, 2)};
        std::memcpy(p, xyz, 12);
        for (int k = 0; k < 3; ++k) p[12 + k] = char(c.colors(i, k));
        std::memcpy(p + 15, &c.intensity[i], 4);
        const int32_t ids[2] = {station, part[i]};
        std::memcpy(p + 19, ids, 8);
      }
      file_.write(buf.data(), size_t(b1 - b0) * stride);
    }
    rows_ += n;
  }

  void commit(const std::vector<ScanStation>& stations) {
    std::string head = "ply\nformat binary_little_endian 1.0\ncomment written by Reliquary (crypt simulation)\n";
    char line[160];
    for (size_t s = 0; s < stations.size(); ++s) {
      std::snprintf(line, sizeof line, "comment station %zu %.6f %.6f %.6f\n", s, stations[s].position.x(),
                    stations[s].position.y(), stations[s].position.z());
      head += line;
    }
    head += "element vertex " + std::to_string(rows_) + "\n";
    for (const char* prop : {"float x", "float y", "float z", "uchar red", "uchar green", "uchar blue",
                             "float intensity", "int station", "int part"})
      head += std::string("property ") + prop + "\n";
    const std::string tail = "end_header\n";
    const size_t pad_line = std::strlen("comment ") + 1;  // "comment <spaces>\n"
    if (head.size() + tail.size() + pad_line > reserved_)
      throw std::runtime_error("crypt simulation: the header of '" + path_ + "' outgrew its reserved room");
    head += "comment " + std::string(reserved_ - head.size() - tail.size() - pad_line, ' ') + "\n" + tail;
    if (std::fflush(file_.file()) != 0 || std::fseek(file_.file(), 0, SEEK_SET) != 0)
      throw std::runtime_error("cannot write '" + path_ + "': seek failed");
    file_.write(head.data(), head.size());
    file_.commit();
  }

 private:
  std::string path_;
  detail::AtomicFile file_;
  size_t reserved_ = 0;
  int64_t rows_ = 0;
};

}  // namespace

CryptSimulationSummary simulate_crypt_to_directory(const std::string& out_dir, const CryptParameters& parameters,
                                                   uint64_t seed, std::vector<Eigen::Vector3d> stations,
                                                   const ScannerOptions& scanner, const ProgressCallback& progress) {
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point a) { return std::chrono::duration<double>(clock::now() - a).count(); };
  CryptSimulationSummary sum;
  auto t0 = clock::now();
  ChapelScene scene = generate_crypt(parameters, seed);
  if (stations.empty()) stations = scene.default_stations;
  sum.generate_seconds = seconds(t0);
  const LabelledMesh& m = scene.mesh;
  const int parts = crypt_part_count(parameters);
  sum.vertices = m.vertices.rows();
  sum.triangles = m.faces.rows();
  sum.points_per_part.assign(size_t(parts), 0);
  sum.triangles_per_part.assign(size_t(parts), 0);
  sum.area_per_part.assign(size_t(parts), 0.0);
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    const int p = m.face_part[f];
    if (p < 0 || p >= parts) continue;
    const Eigen::Vector3d a = m.vertices.row(m.faces(f, 0)).cast<double>(),
                          b = m.vertices.row(m.faces(f, 1)).cast<double>(),
                          c = m.vertices.row(m.faces(f, 2)).cast<double>();
    sum.triangles_per_part[size_t(p)] += 1;
    sum.area_per_part[size_t(p)] += 0.5 * (b - a).cross(c - a).norm();
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error("cannot create '" + out_dir + "': " + ec.message());
  const std::filesystem::path dir(out_dir);
  t0 = clock::now();
  write_ply((dir / "truth.ply").string(), mesh_to_cloud(m));
  double writing = seconds(t0);

  t0 = clock::now();
  StreamedScanPly ply((dir / "scan.ply").string(), stations.size());
  sum.angular_step_deg = simulate_tls_scan_stream(
      m, stations, scanner,
      [&](int s, TlsScan&& one) {
        const auto w0 = clock::now();
        ply.append(one, s);
        writing += seconds(w0);
        sum.stations.push_back(one.stations[0]);
        sum.points += one.cloud.size();
        const VecXi& part = one.cloud.labels.at("part");
        for (Eigen::Index i = 0; i < part.size(); ++i)
          if (part[i] >= 0 && part[i] < parts) sum.points_per_part[size_t(part[i])] += 1;
      },
      progress);
  const auto w0 = clock::now();
  ply.commit(sum.stations);
  writing += seconds(w0);
  sum.scan_seconds = seconds(t0);
  sum.write_seconds = writing;
  report_progress(progress, 1.f);
  return sum;
}

}  // namespace rq
