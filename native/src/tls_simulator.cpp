// TLS simulation (Embree ray casting via MeshIndex, TBB over scan columns) and Leica writers.
#include "reliquary/tls_simulator.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "detail/atomic_file.h"
#include "reliquary/mesh_index.h"
#include "reliquary/scan_io.h"

namespace rq {

namespace {

constexpr double kPi = 3.14159265358979323846;

uint64_t mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A splitmix64 stream: one per scan column, so noise does not depend on the thread schedule.
struct Stream {
  uint64_t state;
  double uniform() {  // (0, 1)
    state += 0x9E3779B97F4A7C15ull;
    uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (double(z >> 11) + 0.5) / double(1ull << 53);
  }
  double normal() {  // Box-Muller, one value per call (simple and reproducible)
    const double a = uniform(), b = uniform();
    return std::sqrt(-2.0 * std::log(a)) * std::cos(2 * kPi * b);
  }
};

void validate_mesh(const LabelledMesh& m) {
  const Eigen::Index nv = m.vertices.rows(), nf = m.faces.rows();
  if (nf == 0) throw std::invalid_argument("simulate_tls_scan: the scene mesh has no triangles");
  if (m.colors.rows() != nv)
    throw std::invalid_argument("simulate_tls_scan: expected " + std::to_string(nv) + " vertex colours, got " +
                                std::to_string(m.colors.rows()));
  if (m.face_part.size() != nf)
    throw std::invalid_argument("simulate_tls_scan: expected " + std::to_string(nf) + " face parts, got " +
                                std::to_string(m.face_part.size()));
}

struct Cell {
  Eigen::Vector3f position;
  Eigen::Matrix<uint8_t, 3, 1> color;
  bool hit;
  float intensity;
  int32_t part;
};

struct Grid {
  int columns, rows;
};

Grid grid_for(double step_deg, const ScannerOptions& o) {
  const double span = o.elevation_max_deg - o.elevation_min_deg;
  Grid g;
  g.columns = std::max(1, int(std::lround(360.0 / step_deg)));
  g.rows = std::max(1, int(std::floor(span / step_deg + 1e-9)) + 1);
  return g;
}

// Scans one station into cells (column-major: cell = column * rows + row).
void scan_station(const MeshIndex& index, const LabelledMesh& mesh, const RowMatX3f& face_normals,
                  const Eigen::Vector3d& origin, double yaw, const Grid& g, double step_deg,
                  const ScannerOptions& o, uint64_t station_seed, std::vector<Cell>& cells,
                  const std::function<void(int, int)>& batch_done) {
  cells.resize(size_t(g.columns) * size_t(g.rows));
  const double step = step_deg * kPi / 180.0, el_max = o.elevation_max_deg * kPi / 180.0;
  const double az_step = 2 * kPi / g.columns;
  const int batches = std::min(g.columns, 64);
  for (int bi = 0; bi < batches; ++bi) {
    const int c0 = int(int64_t(g.columns) * bi / batches), c1 = int(int64_t(g.columns) * (bi + 1) / batches);
    tbb::parallel_for(c0, c1, [&](int c) {
      std::vector<float> O(3 * size_t(g.rows)), D(3 * size_t(g.rows)), t(g.rows), bary(3 * size_t(g.rows));
      std::vector<int32_t> tri(g.rows);
      const double az = yaw + c * az_step;
      for (int r = 0; r < g.rows; ++r) {
        const double el = el_max - r * step;
        O[3 * r] = float(origin.x()), O[3 * r + 1] = float(origin.y()), O[3 * r + 2] = float(origin.z());
        D[3 * r] = float(std::cos(el) * std::cos(az));
        D[3 * r + 1] = float(std::cos(el) * std::sin(az));
        D[3 * r + 2] = float(std::sin(el));
      }
      index.ray_cast_packet(O.data(), D.data(), size_t(g.rows), 0.f, float(o.max_range), t.data(), tri.data(),
                            bary.data());
      Stream rng{mix(station_seed ^ mix(uint64_t(c) + 1))};
      for (int r = 0; r < g.rows; ++r) {
        Cell& cell = cells[size_t(c) * g.rows + r];
        const double noise = rng.normal();  // drawn for every ray: the stream stays aligned
        cell.hit = false;
        if (tri[r] < 0 || t[r] < o.min_range) continue;
        const int f = tri[r];
        const Eigen::Vector3f d(D[3 * r], D[3 * r + 1], D[3 * r + 2]);
        const float cos_inc = std::abs(face_normals.row(f).dot(d));
        const double sigma = (o.range_noise + o.range_noise_per_m * t[r]) / std::max(0.25f, cos_inc);
        const double range = t[r] + sigma * noise;
        cell.position = (origin + range * d.cast<double>()).cast<float>();
        Eigen::Vector3f col = Eigen::Vector3f::Zero();
        for (int k = 0; k < 3; ++k) col += bary[3 * r + k] * mesh.colors.row(mesh.faces(f, k)).cast<float>().transpose();
        cell.color = col.array().round().min(255.f).max(0.f).cast<uint8_t>().matrix();
        const double albedo = (0.2126 * col.x() + 0.7152 * col.y() + 0.0722 * col.z()) / 255.0;
        const double reflect = albedo * (0.25 + 0.75 * cos_inc) / (1.0 + (t[r] / 40.0) * (t[r] / 40.0));
        cell.intensity = float(std::round(-2048.0 + 4095.0 * std::clamp(reflect, 0.0, 1.0)));
        cell.part = mesh.face_part[f];
        cell.hit = true;
      }
    });
    batch_done(bi + 1, batches);
  }
}

}  // namespace

double simulate_tls_scan_stream(const LabelledMesh& mesh, const std::vector<Eigen::Vector3d>& stations,
                                const ScannerOptions& o, const std::function<void(int, TlsScan&&)>& sink,
                                const ProgressCallback& progress) {
  validate_mesh(mesh);
  if (stations.empty()) throw std::invalid_argument("simulate_tls_scan: expected at least one station");
  for (const auto& s : stations)
    if (!s.allFinite()) throw std::invalid_argument("simulate_tls_scan: station positions must be finite");
  if (!(o.elevation_max_deg > o.elevation_min_deg && o.elevation_min_deg >= -90 && o.elevation_max_deg <= 90))
    throw std::invalid_argument("simulate_tls_scan: expected -90 <= elevation_min_deg < elevation_max_deg <= 90");
  if (!(o.min_range >= 0 && o.max_range > o.min_range))
    throw std::invalid_argument("simulate_tls_scan: expected 0 <= min_range < max_range");
  if (!(o.range_noise >= 0 && o.range_noise_per_m >= 0))
    throw std::invalid_argument("simulate_tls_scan: range noise must be non-negative");
  if (!std::isfinite(o.angular_step_deg))  // nan passes both tests below and scans nothing
    throw std::invalid_argument("simulate_tls_scan: angular_step_deg must be finite (0 = from total_points)");
  if (o.angular_step_deg <= 0 && !(o.total_points > 0 && o.total_points <= 4'000'000'000LL))
    throw std::invalid_argument("simulate_tls_scan: total_points must be in [1, 4e9], got " +
                                std::to_string(o.total_points));
  if (o.angular_step_deg > 0 && !(o.angular_step_deg >= 0.001 && o.angular_step_deg <= 45))
    throw std::invalid_argument("simulate_tls_scan: angular_step_deg must be in [0.001, 45]");

  MeshIndex index(mesh.vertices, mesh.faces);
  RowMatX3f normals(mesh.faces.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const Eigen::Vector3f a = mesh.vertices.row(mesh.faces(f, 0)), b = mesh.vertices.row(mesh.faces(f, 1)),
                          c = mesh.vertices.row(mesh.faces(f, 2));
    Eigen::Vector3f n = (b - a).cross(c - a);
    const float len = n.norm();
    normals.row(f) = len > 0 ? (n / len).transpose() : Eigen::RowVector3f(0, 0, 1);
  }
  const int K = int(stations.size());
  std::vector<double> yaw(K);
  for (int s = 0; s < K; ++s) yaw[s] = 2 * kPi * double(mix(o.seed ^ mix(1000 + s)) >> 11) / double(1ull << 53);
  auto station_seed = [&](int s) { return mix(o.seed * 0x2545F4914F6CDD1Dull + uint64_t(s) + 7); };

  // Angular step: from the field of view and the share of rays that return (a coarse pilot scan).
  const double span = o.elevation_max_deg - o.elevation_min_deg;
  double step = o.angular_step_deg;
  if (step <= 0) {
    const double rays_per_station_pilot = 4000.0;
    const double pilot_step = std::sqrt(360.0 * span / rays_per_station_pilot);
    const Grid pg = grid_for(pilot_step, o);
    int64_t returns = 0, rays = 0;
    std::vector<Cell> cells;
    for (int s = 0; s < K; ++s) {
      scan_station(index, mesh, normals, stations[s], yaw[s], pg, pilot_step, o, station_seed(s), cells,
                   [](int, int) {});
      for (const Cell& c : cells) returns += c.hit;
      rays += int64_t(cells.size());
    }
    const double f = std::max(1e-3, double(returns) / double(std::max<int64_t>(1, rays)));
    const double rays_wanted = double(o.total_points) / f / K;
    step = std::sqrt(360.0 * span / rays_wanted);
    step = std::clamp(step, 0.001, 45.0);
  }
  const Grid g = grid_for(step, o);
  if (double(g.columns) * g.rows > 2.0e9)
    throw std::invalid_argument("simulate_tls_scan: the angular step gives more than 2e9 rays per station");

  for (int s = 0; s < K; ++s) {
    std::vector<Cell> cells;
    scan_station(index, mesh, normals, stations[s], yaw[s], g, step, o, station_seed(s), cells,
                 [&](int done, int total) {
                   report_progress(progress, 0.95f * (float(s) + float(done) / float(total)) / float(K));
                 });
    TlsScan one;
    one.angular_step_deg = step;
    ScanStation st;
    st.position = stations[s];
    st.yaw = yaw[s];
    st.pose.block<3, 3>(0, 0) = Eigen::AngleAxisd(yaw[s], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    st.pose.block<3, 1>(0, 3) = stations[s];
    st.columns = g.columns;
    st.rows = g.rows;
    for (const Cell& c : cells) st.points += c.hit;
    one.stations.push_back(st);
    // Only the hits, with their cells (for .ptx).
    std::vector<uint32_t> hit;
    hit.reserve(size_t(st.points));
    for (size_t i = 0; i < cells.size(); ++i)
      if (cells[i].hit) hit.push_back(uint32_t(i));
    const Eigen::Index n = Eigen::Index(hit.size());
    PointCloud& cloud = one.cloud;
    cloud.positions.resize(n, 3);
    cloud.colors.resize(n, 3);
    cloud.intensity.resize(n);
    cloud.station = VecXi::Zero(n);
    one.cell.resize(n);
    VecXi part(n);
    tbb::parallel_for(Eigen::Index(0), n, [&](Eigen::Index i) {
      const Cell& c = cells[hit[size_t(i)]];
      cloud.positions.row(i) = c.position.transpose();
      cloud.colors.row(i) = c.color.transpose();
      cloud.intensity[i] = c.intensity;
      part[i] = c.part;
      one.cell[i] = int32_t(hit[size_t(i)]);
    });
    std::vector<Cell>().swap(cells);
    Station cs;
    cs.position = stations[s];
    cs.transform = st.pose;
    cs.has_position = true;
    cloud.stations.push_back(cs);
    cloud.labels["part"] = std::move(part);
    sink(s, std::move(one));
  }
  return step;
}

TlsScan simulate_tls_scan(const LabelledMesh& mesh, const std::vector<Eigen::Vector3d>& stations,
                          const ScannerOptions& o, const ProgressCallback& progress) {
  std::vector<TlsScan> per_station(stations.size());
  TlsScan scan;
  scan.angular_step_deg = simulate_tls_scan_stream(
      mesh, stations, o, [&](int s, TlsScan&& one) { per_station[size_t(s)] = std::move(one); }, progress);
  int64_t total = 0;
  for (const TlsScan& one : per_station) total += one.cloud.size();
  PointCloud& cloud = scan.cloud;
  cloud.positions.resize(total, 3);
  cloud.colors.resize(total, 3);
  cloud.intensity.resize(total);
  cloud.station.resize(total);
  scan.cell.resize(total);
  VecXi part(total);
  int64_t at = 0;
  for (int s = 0; s < int(per_station.size()); ++s) {
    TlsScan& one = per_station[size_t(s)];
    const int64_t n = one.cloud.size();
    cloud.positions.middleRows(at, n) = one.cloud.positions;
    cloud.colors.middleRows(at, n) = one.cloud.colors;
    cloud.intensity.segment(at, n) = one.cloud.intensity;
    cloud.station.segment(at, n).setConstant(s);
    scan.cell.segment(at, n) = one.cell;
    part.segment(at, n) = one.cloud.labels.at("part");
    at += n;
    scan.stations.push_back(one.stations[0]);
    cloud.stations.push_back(one.cloud.stations[0]);
    one = TlsScan();
  }
  cloud.labels["part"] = std::move(part);
  report_progress(progress, 1.f);
  return scan;
}

// --- writers ---------------------------------------------------------------------------------

namespace {

char* put_fixed(char* p, char* end, double v, int decimals) {
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // no "-0.0000"
  return std::to_chars(p, end, v, std::chars_format::fixed, decimals).ptr;
}

// Formats rows [0, n) in parallel blocks with line(i, p, end) -> new p, writing in order.
template <class Line>
void write_rows(FILE* f, const std::string& path, int64_t n, size_t max_line, Line&& line,
                const ProgressCallback& progress = {}, float p0 = 0.f, float p1 = 1.f) {
  const int64_t block = 1 << 15;
  std::vector<std::string> bufs(32);
  for (int64_t b0 = 0; b0 < n; b0 += block * int64_t(bufs.size())) {
    tbb::parallel_for(size_t(0), bufs.size(), [&](size_t k) {
      const int64_t s = b0 + int64_t(k) * block, e = std::min(n, s + block);
      std::string& out = bufs[k];
      out.resize(size_t(std::max<int64_t>(0, e - s)) * max_line);
      char* p = out.data();
      char* pe = out.data() + out.size();
      for (int64_t i = s; i < e; ++i) p = line(i, p, pe);
      out.resize(size_t(p - out.data()));
    });
    for (auto& s : bufs) {
      if (!s.empty() && std::fwrite(s.data(), 1, s.size(), f) != s.size())
        throw std::runtime_error("cannot write '" + path + "': disk full?");
      s.clear();
    }
    report_progress(progress, p0 + (p1 - p0) * float(std::min(n, b0 + block * int64_t(bufs.size()))) / float(std::max<int64_t>(1, n)));
  }
}

// Atomic: a temporary file beside `path`, renamed onto it by close_file only when complete.
std::unique_ptr<detail::AtomicFile> open_for_writing(const std::string& path) {
  return std::make_unique<detail::AtomicFile>(path);
}

void close_file(std::unique_ptr<detail::AtomicFile>& f, const std::string& path) {
  (void)path;
  f->commit();
}

// Triangles and true area (m^2) per part id in [0, parts), added to triangles[] and area[].
void tally_parts(const LabelledMesh& m, int parts, int64_t* triangles, double* area) {
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    const int p = m.face_part[f];
    if (p < 0 || p >= parts) continue;
    const Eigen::Vector3d a = m.vertices.row(m.faces(f, 0)).cast<double>(), b = m.vertices.row(m.faces(f, 1)).cast<double>(),
                          c = m.vertices.row(m.faces(f, 2)).cast<double>();
    triangles[p] += 1;
    area[p] += 0.5 * (b - a).cross(c - a).norm();
  }
}

// The scene from generate(), timed, its sizes and per-part triangles and areas in `sum` (whose
// per-part arrays are sized already); empty `stations` become the scene's default ones.
template <class Summary, class Generate>
ChapelScene summarised_scene(Summary& sum, Generate&& generate, std::vector<Eigen::Vector3d>& stations) {
  const auto t0 = std::chrono::steady_clock::now();
  ChapelScene scene = generate();
  if (stations.empty()) stations = scene.default_stations;
  sum.generate_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sum.vertices = scene.mesh.vertices.rows();
  sum.triangles = scene.mesh.faces.rows();
  tally_parts(scene.mesh, int(sum.triangles_per_part.size()), sum.triangles_per_part.data(), sum.area_per_part.data());
  return scene;
}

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

std::vector<int64_t> station_starts(const TlsScan& scan) {
  std::vector<int64_t> start(scan.stations.size() + 1, 0);
  for (size_t s = 0; s < scan.stations.size(); ++s) start[s + 1] = start[s] + scan.stations[s].points;
  if (start.back() != scan.cloud.size())
    throw std::invalid_argument("scan: station point counts do not add up to the cloud size");
  return start;
}

}  // namespace

void write_scan_pts(const std::string& path, const TlsScan& scan, int station, int decimals,
                    const ProgressCallback& progress) {
  const auto start = station_starts(scan);
  const int K = int(scan.stations.size());
  if (station >= K) throw std::invalid_argument("write_scan_pts: no station " + std::to_string(station));
  if (decimals < 0 || decimals > 9)  // -1 would round to metres
    throw std::invalid_argument("simulator: decimals must be from 0 to 9, got " + std::to_string(decimals));
  auto f = open_for_writing(path);
  const PointCloud& c = scan.cloud;
  for (int s = station < 0 ? 0 : station; s < (station < 0 ? K : station + 1); ++s) {
    const int64_t b = start[s], n = start[s + 1] - start[s];
    std::fprintf(f->file(), "%lld\n", static_cast<long long>(n));
    write_rows(
        f->file(), path, n, 120,
        [&](int64_t i, char* p, char* pe) {
          const int64_t j = b + i;
          for (int k = 0; k < 3; ++k) {
            p = put_fixed(p, pe, c.positions(j, k), decimals);
            *p++ = ' ';
          }
          p = std::to_chars(p, pe, int(std::lround(c.intensity[j]))).ptr;
          for (int k = 0; k < 3; ++k) {
            *p++ = ' ';
            p = std::to_chars(p, pe, int(c.colors(j, k))).ptr;
          }
          *p++ = '\n';
          return p;
        },
        progress, float(b) / float(std::max<int64_t>(1, c.size())), float(b + n) / float(std::max<int64_t>(1, c.size())));
  }
  close_file(f, path);
}

void write_station_ptx(const std::string& path, const TlsScan& scan, int station, int decimals) {
  const auto start = station_starts(scan);
  if (station < 0 || station >= int(scan.stations.size()))
    throw std::invalid_argument("write_station_ptx: no station " + std::to_string(station));
  if (decimals < 0 || decimals > 9)  // -1 would round to metres
    throw std::invalid_argument("simulator: decimals must be from 0 to 9, got " + std::to_string(decimals));
  const ScanStation& st = scan.stations[station];
  const int64_t cells = int64_t(st.columns) * st.rows;
  // Cell -> point (or -1).
  std::vector<int64_t> point_of(size_t(cells), -1);
  for (int64_t j = start[station]; j < start[station + 1]; ++j) point_of[size_t(scan.cell[j])] = j;
  auto f = open_for_writing(path);
  const Eigen::Matrix3d R = st.pose.block<3, 3>(0, 0);
  const Eigen::Vector3d t = st.pose.block<3, 1>(0, 3);
  // Header: columns, rows, scanner position, scanner axes, then the 4x4 transform in row-vector
  // form (p_world = [x y z 1] M, M = pose transposed).
  std::fprintf(f->file(), "%d\n%d\n%.6f %.6f %.6f\n", st.columns, st.rows, t.x(), t.y(), t.z());
  for (int k = 0; k < 3; ++k) std::fprintf(f->file(), "%.9f %.9f %.9f\n", R(0, k), R(1, k), R(2, k));
  for (int k = 0; k < 3; ++k) std::fprintf(f->file(), "%.9f %.9f %.9f 0\n", R(0, k), R(1, k), R(2, k));
  std::fprintf(f->file(), "%.6f %.6f %.6f 1\n", t.x(), t.y(), t.z());
  const PointCloud& c = scan.cloud;
  write_rows(f->file(), path, cells, 120, [&](int64_t i, char* p, char* pe) {
    const int64_t j = point_of[size_t(i)];
    if (j < 0) {
      const char* miss = "0 0 0 0.5 0 0 0\n";
      std::memcpy(p, miss, std::strlen(miss));
      return p + std::strlen(miss);
    }
    const Eigen::Vector3d local = R.transpose() * (c.positions.row(j).cast<double>().transpose() - t);
    for (int k = 0; k < 3; ++k) {
      p = put_fixed(p, pe, local[k], decimals);
      *p++ = ' ';
    }
    p = put_fixed(p, pe, (c.intensity[j] + 2048.0) / 4095.0, 4);  // .ptx intensity is in [0, 1]
    for (int k = 0; k < 3; ++k) {
      *p++ = ' ';
      p = std::to_chars(p, pe, int(c.colors(j, k))).ptr;
    }
    *p++ = '\n';
    return p;
  });
  close_file(f, path);
}


SimulationSummary simulate_chapel_to_directory(const std::string& out_dir, const ChapelParameters& parameters,
                                               uint64_t seed, std::vector<Eigen::Vector3d> stations,
                                               const ScannerOptions& scanner, const SimulationOutputs& outputs,
                                               const ProgressCallback& progress) {
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point a) { return std::chrono::duration<double>(clock::now() - a).count(); };
  SimulationSummary sum;
  ChapelScene scene = summarised_scene(sum, [&] { return generate_chapel(parameters, seed); }, stations);
  const LabelledMesh& m = scene.mesh;
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(out_dir) / "stations", ec);
  if (ec) throw std::runtime_error("cannot create '" + out_dir + "/stations': " + ec.message());

  const ProgressCallback& outer = progress;
  auto t0 = clock::now();
  TlsScan scan = simulate_tls_scan(m, stations, scanner, [&](float f) { return !outer || outer(0.9f * f); });
  sum.scan_seconds = seconds(t0);
  sum.stations = scan.stations;
  sum.angular_step_deg = scan.angular_step_deg;
  sum.points = scan.cloud.size();
  const VecXi& part = scan.cloud.labels.at("part");
  for (Eigen::Index i = 0; i < part.size(); ++i)
    if (part[i] >= 0 && part[i] < kChapelPartCount) sum.points_per_part[part[i]] += 1;

  t0 = clock::now();
  const std::filesystem::path dir(out_dir);
  int steps = 0, done = 0;
  steps += outputs.truth_ply + outputs.scan_ply + outputs.scan_pts + (outputs.station_files ? 2 * int(scan.stations.size()) : 0);
  auto step_done = [&] { report_progress(outer, 0.9f + 0.1f * float(++done) / float(std::max(1, steps))); };
  if (outputs.truth_ply) {
    write_ply((dir / "truth.ply").string(), mesh_to_cloud(m));
    step_done();
  }
  if (outputs.scan_ply) {
    write_ply((dir / "scan.ply").string(), scan.cloud);
    step_done();
  }
  if (outputs.scan_pts) {
    write_scan_pts((dir / "scan.pts").string(), scan, -1, outputs.decimals);
    step_done();
  }
  if (outputs.station_files)
    for (int s = 0; s < int(scan.stations.size()); ++s) {
      char name[64];
      std::snprintf(name, sizeof name, "station_%02d", s);
      write_station_ptx((dir / "stations" / (std::string(name) + ".ptx")).string(), scan, s, outputs.decimals);
      step_done();
      write_scan_pts((dir / "stations" / (std::string(name) + ".pts")).string(), scan, s, outputs.decimals);
      step_done();
    }
  sum.write_seconds = seconds(t0);
  return sum;
}

CryptSimulationSummary simulate_crypt_to_directory(const std::string& out_dir, const CryptParameters& parameters,
                                                   uint64_t seed, std::vector<Eigen::Vector3d> stations,
                                                   const ScannerOptions& scanner, const ProgressCallback& progress) {
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point a) { return std::chrono::duration<double>(clock::now() - a).count(); };
  CryptSimulationSummary sum;
  const int parts = crypt_part_count(parameters);
  sum.points_per_part.assign(size_t(parts), 0);
  sum.triangles_per_part.assign(size_t(parts), 0);
  sum.area_per_part.assign(size_t(parts), 0.0);
  ChapelScene scene = summarised_scene(sum, [&] { return generate_crypt(parameters, seed); }, stations);
  const LabelledMesh& m = scene.mesh;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error("cannot create '" + out_dir + "': " + ec.message());
  const std::filesystem::path dir(out_dir);
  auto t0 = clock::now();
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
