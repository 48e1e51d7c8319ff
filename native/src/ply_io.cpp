// PLY reading (ascii, binary little and big endian) and binary little-endian writing.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>

#include "detail/atomic_file.h"
#include "detail/mapped_file.h"
#include "detail/scan_formats.h"
#include "detail/text_rows.h"
#include "reliquary/scan_io.h"

namespace rq {
namespace detail {
namespace {

using Tokens = std::vector<std::pair<const char*, const char*>>;

enum class PlyType { i8, u8, i16, u16, i32, u32, f32, f64 };

int type_size(PlyType t) {
  switch (t) {
    case PlyType::i8: case PlyType::u8: return 1;
    case PlyType::i16: case PlyType::u16: return 2;
    case PlyType::i32: case PlyType::u32: case PlyType::f32: return 4;
    case PlyType::f64: return 8;
  }
  return 0;
}

bool parse_type(const std::string& s, PlyType& t) {
  if (s == "char" || s == "int8") t = PlyType::i8;
  else if (s == "uchar" || s == "uint8") t = PlyType::u8;
  else if (s == "short" || s == "int16") t = PlyType::i16;
  else if (s == "ushort" || s == "uint16") t = PlyType::u16;
  else if (s == "int" || s == "int32") t = PlyType::i32;
  else if (s == "uint" || s == "uint32") t = PlyType::u32;
  else if (s == "float" || s == "float32") t = PlyType::f32;
  else if (s == "double" || s == "float64") t = PlyType::f64;
  else return false;
  return true;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::f32;
  bool is_list = false;
  PlyType count_type = PlyType::u8;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> props;
  int stride() const {  // bytes per item, or -1 when it has lists
    int s = 0;
    for (const auto& p : props) {
      if (p.is_list) return -1;
      s += type_size(p.type);
    }
    return s;
  }
};

enum class PlyFormat { ascii, binary_le, binary_be };

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  std::vector<Station> stations;  // from "comment station i x y z"
  size_t data_offset = 0;
  long long data_line = 0;  // first line after end_header (ascii)
};

PlyHeader parse_header(const char* data, size_t size, const std::string& name) {
  if (size == 0) throw std::invalid_argument(name + ": empty file");
  if (size < 3 || std::memcmp(data, "ply", 3) != 0)
    throw std::invalid_argument(name + ": line 1: not a PLY file (it does not start with 'ply')");
  PlyHeader h;
  const char* p = data;
  const char* end = data + size;
  long long line = 0;
  bool have_format = false;
  while (true) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', end - p));
    if (!nl) throw std::invalid_argument(name + ": truncated header (no end_header)");
    ++line;
    std::string text(p, nl);
    if (!text.empty() && text.back() == '\r') text.pop_back();
    p = nl + 1;
    std::istringstream in(text);
    std::string word;
    in >> word;
    auto fail = [&](const std::string& what) {
      return std::invalid_argument(name + ": line " + std::to_string(line) + ": " + what);
    };
    if (line == 1) {
      if (word != "ply") throw fail("not a PLY file");
      continue;
    }
    if (word.empty() || word == "obj_info") continue;
    if (word == "comment") {
      std::string key;
      long long index;
      double x, y, z;
      if (in >> key >> index && key == "station" && index >= 0 && index < 100000 && in >> x >> y >> z) {
        if (h.stations.size() <= size_t(index)) h.stations.resize(index + 1);
        h.stations[index].position = {x, y, z};
        h.stations[index].has_position = true;
      } else if (key == "station_name" && index >= 0 && index < 100000) {  // Reliquary: scan names
        std::string rest;
        std::getline(in, rest);
        if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
        if (h.stations.size() <= size_t(index)) h.stations.resize(index + 1);
        h.stations[index].name = rest;
      }
      continue;
    }
    if (word == "format") {
      std::string f, version;
      in >> f >> version;
      if (f == "ascii") h.format = PlyFormat::ascii;
      else if (f == "binary_little_endian") h.format = PlyFormat::binary_le;
      else if (f == "binary_big_endian") h.format = PlyFormat::binary_be;
      else throw fail("unknown PLY format '" + f + "'");
      have_format = true;
    } else if (word == "element") {
      PlyElement e;
      if (!(in >> e.name >> e.count) || e.count < 0)
        throw fail("bad element line '" + printable(text.data(), text.data() + text.size(), 60) + "'");
      h.elements.push_back(e);
    } else if (word == "property") {
      if (h.elements.empty()) throw fail("property before any element");
      PlyProperty prop;
      std::string t;
      in >> t;
      if (t == "list") {
        std::string ct, it;
        in >> ct >> it >> prop.name;
        prop.is_list = true;
        if (!parse_type(ct, prop.count_type)) throw fail("unsupported PLY property type '" + ct + "'");
        if (!parse_type(it, prop.type)) throw fail("unsupported PLY property type '" + it + "'");
      } else {
        in >> prop.name;
        if (!parse_type(t, prop.type)) throw fail("unsupported PLY property type '" + t + "'");
      }
      if (prop.name.empty()) throw fail("property without a name");
      h.elements.back().props.push_back(prop);
    } else if (word == "end_header") {
      if (!have_format) throw fail("end_header before any format line");
      h.data_offset = size_t(p - data);
      h.data_line = line + 1;
      return h;
    } else {
      throw fail("unexpected header line '" + printable(text.data(), text.data() + text.size(), 60) + "'");
    }
  }
}

// Reads a binary value of type t at p as double (swapping bytes for big endian).
inline double read_binary(const char* p, PlyType t, bool swap) {
  unsigned char b[8];
  const int n = type_size(t);
  std::memcpy(b, p, n);
  if (swap) std::reverse(b, b + n);
  switch (t) {
    case PlyType::i8: { int8_t v; std::memcpy(&v, b, 1); return v; }
    case PlyType::u8: return b[0];
    case PlyType::i16: { int16_t v; std::memcpy(&v, b, 2); return v; }
    case PlyType::u16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
    case PlyType::i32: { int32_t v; std::memcpy(&v, b, 4); return v; }
    case PlyType::u32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
    case PlyType::f32: { float v; std::memcpy(&v, b, 4); return v; }
    case PlyType::f64: { double v; std::memcpy(&v, b, 8); return v; }
  }
  return 0;
}

// Which vertex property feeds which attribute.
struct VertexLayout {
  int x = -1, y = -1, z = -1, red = -1, green = -1, blue = -1, nx = -1, ny = -1, nz = -1;
  int intensity = -1, station = -1;
  std::vector<std::pair<std::string, int>> labels;
  double color_scale = 1.0;  // to 0..255
};

VertexLayout vertex_layout(const PlyElement& v, const std::string& name) {
  VertexLayout L;
  for (int k = 0; k < int(v.props.size()); ++k) {
    const auto& p = v.props[k];
    if (p.is_list)
      throw std::invalid_argument(name + ": list property '" + p.name +
                                  "' in the vertex element is not supported");
    const std::string& s = p.name;
    if (s == "x") L.x = k;
    else if (s == "y") L.y = k;
    else if (s == "z") L.z = k;
    else if (s == "red" || s == "r" || s == "diffuse_red") L.red = k;
    else if (s == "green" || s == "g" || s == "diffuse_green") L.green = k;
    else if (s == "blue" || s == "b" || s == "diffuse_blue") L.blue = k;
    else if (s == "nx" || s == "normal_x") L.nx = k;
    else if (s == "ny" || s == "normal_y") L.ny = k;
    else if (s == "nz" || s == "normal_z") L.nz = k;
    else if (s == "intensity" || s == "scalar_intensity" || s == "scalar_Intensity" || s == "reflectance")
      L.intensity = k;
    else if (s == "station" || s == "scan_index") L.station = k;
    else if (s == "part" || s == "label") L.labels.emplace_back(s, k);
  }
  if (L.x < 0 || L.y < 0 || L.z < 0)
    throw std::invalid_argument(name + ": the vertex element has no x, y and z properties");
  if (L.red < 0 || L.green < 0 || L.blue < 0) L.red = L.green = L.blue = -1;
  if (L.nx < 0 || L.ny < 0 || L.nz < 0) L.nx = L.ny = L.nz = -1;
  if (L.red >= 0) {
    const PlyType t = v.props[L.red].type;
    L.color_scale = (t == PlyType::f32 || t == PlyType::f64) ? 255.0 : (t == PlyType::u16 ? 1.0 / 257.0 : 1.0);
  }
  return L;
}

void add_triangles(std::vector<int32_t>& faces, const long long* idx, long long n) {
  for (long long k = 1; k + 1 < n; ++k) {  // fan triangulation of polygons
    faces.push_back(int32_t(idx[0]));
    faces.push_back(int32_t(idx[k]));
    faces.push_back(int32_t(idx[k + 1]));
  }
}

// Past `count` items of an ascii element: non-blank lines (blank ones are passed over, not
// counted). `items` gets the items found, `lines` the lines passed (blank ones included).
const char* skip_items(const char* p, const char* end, long long count, long long* items, long long* lines) {
  long long n = 0, l = 0;
  while (n < count && p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', end - p));
    const char* eol = nl ? nl : end;
    bool blank = true;
    for (const char* q = p; q < eol && blank; ++q) blank = std::isspace((unsigned char)*q) != 0;
    n += !blank;
    ++l;
    p = nl ? nl + 1 : end;
  }
  *items = n;
  *lines = l;
  return p;
}

bool is_face_list(const PlyProperty& p) {
  return p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index");
}

void finish_faces(PointCloud& cloud, std::vector<int32_t>& faces, const std::string& name,
                  const std::vector<int32_t>* remap) {
  const long long n = cloud.size();
  std::vector<int32_t> kept;
  kept.reserve(faces.size());
  for (size_t f = 0; f + 2 < faces.size(); f += 3) {
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      long long v = faces[f + k];
      const long long limit = remap ? static_cast<long long>(remap->size()) : n;
      if (v < 0 || v >= limit)
        throw std::invalid_argument(name + ": face " + std::to_string(f / 3) + " names vertex " +
                                    std::to_string(v) + " but there are " +
                                    std::to_string(remap ? remap->size() : size_t(n)) + " vertices");
      if (remap) {
        v = (*remap)[v];
        if (v < 0) ok = false;
      }
      if (ok) kept.push_back(int32_t(v));
    }
    if (!ok) kept.resize(kept.size() - (kept.size() % 3));
  }
  cloud.faces = Eigen::Map<RowMatX3i>(kept.data(), Eigen::Index(kept.size() / 3), 3);
}

// Station ids index `stations`: beyond this, an id is not a station but garbage (100000 stations
// are ~17 MB of Station records; a 5e6 id in a 152-byte file must not allocate gigabytes).
constexpr int32_t kMaxStationId = 99999;

void apply_station_labels(PointCloud& cloud, const std::vector<Station>& header_stations,
                          const std::string& name) {
  if (!cloud.labels.count("station")) {
    if (!header_stations.empty() && cloud.size() > 0) cloud.stations = header_stations;
    if (!cloud.stations.empty()) cloud.station = VecXi::Zero(cloud.size());
    return;
  }
  cloud.station = std::move(cloud.labels["station"]);
  cloud.labels.erase("station");
  int32_t most = cloud.station.size() ? cloud.station.maxCoeff() : -1;
  const int32_t least = cloud.station.size() ? cloud.station.minCoeff() : 0;
  if (least < 0 || most > kMaxStationId)
    throw std::invalid_argument(name + ": vertex station ids must be from 0 to " + std::to_string(kMaxStationId) +
                                ", got " + std::to_string(least < 0 ? least : most));
  cloud.stations = header_stations;
  if (int(cloud.stations.size()) < most + 1) cloud.stations.resize(most + 1);
}

}  // namespace

ReadResult read_ply(const char* data, size_t size, const std::string& name, const ReadOptions& o,
                    const ProgressCallback& progress) {
  PlyHeader h = parse_header(data, size, name);
  ReadResult result;
  result.report.scans = 1;
  PointCloud& cloud = result.cloud;
  const char* end = data + size;
  std::vector<int32_t> faces;

  if (h.format == PlyFormat::ascii) {
    result.report.format = "ply-ascii";
    const char* p = data + h.data_offset;
    long long line = h.data_line;
    for (const PlyElement& e : h.elements) {
      const long long element_line = line;
      long long counted = 0, line_count = 0;
      const char* e_end = skip_items(p, end, e.count, &counted, &line_count);
      if (counted < e.count)
        throw std::invalid_argument(name + ": header declares " + std::to_string(e.count) + " " +
                                    e.name + " items, but the file ends after " +
                                    std::to_string(counted));
      if (e.name == "vertex") {
        VertexLayout L = vertex_layout(e, name);
        TextRowsOptions opt;
        ColumnMap& m = opt.map;
        m.columns = int(e.props.size());
        m.x = L.x, m.y = L.y, m.z = L.z;
        m.red = L.red, m.green = L.green, m.blue = L.blue;
        m.nx = L.nx, m.ny = L.ny, m.nz = L.nz;
        m.intensity = L.intensity;
        m.labels = L.labels;
        if (L.station >= 0) m.labels.emplace_back("station", L.station);
        opt.colors_unit_range = L.color_scale == 255.0;
        opt.first_line = line;
        opt.mapped_fd = o.mapped_file_descriptor;
        opt.name = name;
        opt.progress = progress;
        opt.offset = choose_offset(sample_rows(p, e_end, m), o);
        cloud.offset = opt.offset;
        auto rows = parse_text_rows(p, e_end, opt, cloud);
        if (rows.rows != e.count)
          throw std::invalid_argument(name + ": header declares " + std::to_string(e.count) +
                                      " vertices, but " + std::to_string(rows.rows) + " vertex lines follow");
        result.report.dropped_nonfinite = rows.dropped_nonfinite;
      } else {
        const bool is_face = e.name == "face";
        Tokens tokens;
        const char* q = p;
        for (long long i = 0; i < e.count; ++i, ++line) {
          const char* nl = static_cast<const char*>(std::memchr(q, '\n', e_end - q));
          const char* eol = nl ? nl : e_end;
          if (q >= e_end)  // the data ended before the declared count (blank lines do not count)
            throw std::invalid_argument(name + ": header declares " + std::to_string(e.count) + " " + e.name +
                                        " items, but " + std::to_string(i) + " lines follow");
          if (!is_face) { q = nl ? nl + 1 : e_end; continue; }
          split_tokens(q, eol, tokens);
          if (tokens.empty()) {  // a blank line: not an item
            q = nl ? nl + 1 : e_end;
            --i;
            continue;
          }
          size_t t = 0;
          auto next = [&](double& v) {
            if (t >= tokens.size())
              throw std::invalid_argument(name + ": line " + std::to_string(line) + ": face " +
                                          std::to_string(i) + " has too few values");
            if (!parse_double(tokens[t].first, tokens[t].second, v))
              throw std::invalid_argument(name + ": line " + std::to_string(line) + ": '" +
                                          std::string(tokens[t].first, tokens[t].second) +
                                          "' is not a number");
            ++t;
          };
          for (const auto& prop : e.props) {
            double v;
            next(v);
            if (!prop.is_list) continue;
            if (v < 0 || v > 1000 || v != std::floor(v))
              throw std::invalid_argument(name + ": line " + std::to_string(line) +
                                          ": bad list length " + std::to_string(v));
            std::vector<long long> idx(static_cast<size_t>(v));
            for (auto& k : idx) {
              double d;
              next(d);
              if (!(d >= 0 && d < 2147483647.0))
                throw std::invalid_argument(name + ": line " + std::to_string(line) + ": face " +
                                            std::to_string(i) + " names vertex " + std::to_string(d));
              k = static_cast<long long>(d);
            }
            if (is_face_list(prop)) add_triangles(faces, idx.data(), (long long)idx.size());
          }
          q = nl ? nl + 1 : e_end;
        }
      }
      p = e_end;
      line = element_line + line_count;
    }
    // Nothing but blank space may follow the last element.
    for (const char* q = p; q < end; ++q)
      if (!std::isspace((unsigned char)*q))
        throw std::invalid_argument(name + ": the header's counts do not match the data: more lines "
                                    "follow the last declared element (byte offset " +
                                    std::to_string(q - data) + ")");
    if (result.report.dropped_nonfinite > 0 && !faces.empty())
      throw std::invalid_argument(name + ": a mesh with non-finite vertex coordinates");
    finish_faces(cloud, faces, name, nullptr);
  } else {
    const bool swap = h.format == PlyFormat::binary_be;
    result.report.format = swap ? "ply-binary-be" : "ply-binary-le";
    size_t at = h.data_offset;
    std::vector<int32_t> remap;
    bool use_remap = false;
    for (const PlyElement& e : h.elements) {
      const int stride = e.stride();
      auto truncated = [&](long long item) {
        return std::invalid_argument(name + ": truncated: " + e.name + " " + std::to_string(item) +
                                     " of " + std::to_string(e.count) +
                                     " declared in the header extends past the end of the file (byte offset " +
                                     std::to_string(at) + ", file size " + std::to_string(size) + ")");
      };
      if (e.name == "vertex") {
        VertexLayout L = vertex_layout(e, name);
        std::vector<int> off(e.props.size());
        for (size_t k = 0, s = 0; k < e.props.size(); ++k) { off[k] = int(s); s += type_size(e.props[k].type); }
        if (stride == 0 && e.count > 0)
          throw std::invalid_argument(name + ": the vertex element has no properties");
        if (size_t(e.count) > (size - at) / size_t(stride))
          throw truncated((long long)((size - at) / size_t(stride)));
        const char* base = data + at;
        const long long n = e.count;
        auto value = [&](long long i, int k) { return read_binary(base + i * stride + off[k], e.props[k].type, swap); };
        std::vector<Eigen::Vector3d> samples;
        const long long sampled = std::min<long long>(n, kOffsetSamples);
        for (long long s = 0; s < sampled; ++s) {
          const long long i = (long long)((__int128)s * n / sampled);
          samples.emplace_back(value(i, L.x), value(i, L.y), value(i, L.z));
        }
        cloud.offset = choose_offset(samples, o);
        cloud.positions.resize(n, 3);
        if (L.red >= 0) cloud.colors.resize(n, 3);
        if (L.nx >= 0) cloud.normals.resize(n, 3);
        if (L.intensity >= 0) cloud.intensity.resize(n);
        if (L.station >= 0) L.labels.emplace_back("station", L.station);
        for (auto& [lname, k] : L.labels) cloud.labels[lname].resize(n);
        std::vector<VecXi*> label_arrays;
        for (auto& [lname, k] : L.labels) label_arrays.push_back(&cloud.labels[lname]);
        std::vector<uint8_t> finite(n, 1);
        std::atomic<bool> bad_label{false};
        const Eigen::Vector3d offset = cloud.offset;
        const long long block = 1 << 18;
        for (long long b0 = 0; b0 < n; b0 += block * 8) {
          const long long b1 = std::min(n, b0 + block * 8);
          tbb::parallel_for(b0, b1, [&](long long i) {
            const double x = value(i, L.x), y = value(i, L.y), z = value(i, L.z);
            if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) finite[i] = 0;
            cloud.positions(i, 0) = float(x - offset.x());
            cloud.positions(i, 1) = float(y - offset.y());
            cloud.positions(i, 2) = float(z - offset.z());
            if (L.red >= 0) {
              const int cols[3] = {L.red, L.green, L.blue};
              for (int c = 0; c < 3; ++c) {
                const double v = value(i, cols[c]) * L.color_scale;
                cloud.colors(i, c) = v >= 0 ? uint8_t(std::min(v + 0.5, 255.0)) : uint8_t(0);
              }
            }
            if (L.nx >= 0) {
              cloud.normals(i, 0) = float(value(i, L.nx));
              cloud.normals(i, 1) = float(value(i, L.ny));
              cloud.normals(i, 2) = float(value(i, L.nz));
            }
            if (L.intensity >= 0) cloud.intensity[i] = float(value(i, L.intensity));
            for (size_t k = 0; k < L.labels.size(); ++k) {
              const double label = value(i, L.labels[k].second);
              if (label >= -2147483648.0 && label <= 2147483647.0) {
                (*label_arrays[k])[i] = int32_t(label);
              } else {
                (*label_arrays[k])[i] = 0;
                bad_label = true;
              }
            }
          }, tbb::static_partitioner());
          if (o.mapped_file_descriptor >= 0) release_pages(base + b0 * stride, base + b1 * stride);
          report_progress(progress, 0.9f * float(b1) / float(n));
        }
        if (bad_label)
          throw std::invalid_argument(name + ": a vertex label (" + L.labels[0].first +
                                      "...) is not a 32-bit integer");
        // Drop non-finite vertices (remapping faces).
        long long w = 0;
        remap.assign(n, -1);
        for (long long i = 0; i < n; ++i) {
          if (!finite[i]) continue;
          remap[i] = int32_t(w);
          if (w != i) {
            cloud.positions.row(w) = cloud.positions.row(i);
            if (L.red >= 0) cloud.colors.row(w) = cloud.colors.row(i);
            if (L.nx >= 0) cloud.normals.row(w) = cloud.normals.row(i);
            if (L.intensity >= 0) cloud.intensity[w] = cloud.intensity[i];
            for (auto* a : label_arrays) (*a)[w] = (*a)[i];
          }
          ++w;
        }
        result.report.dropped_nonfinite = size_t(n - w);
        use_remap = w != n;
        if (use_remap) {
          cloud.positions.conservativeResize(w, 3);
          if (L.red >= 0) cloud.colors.conservativeResize(w, 3);
          if (L.nx >= 0) cloud.normals.conservativeResize(w, 3);
          if (L.intensity >= 0) cloud.intensity.conservativeResize(w);
          for (auto* a : label_arrays) a->conservativeResize(w);
        }
        at += size_t(n) * size_t(stride);
      } else if (stride >= 0) {
        if (stride > 0 && size_t(e.count) > (size - at) / size_t(stride))
          throw truncated((long long)((size - at) / size_t(stride)));
        at += size_t(e.count) * size_t(stride);
      } else {
        const bool is_face = e.name == "face";
        std::vector<long long> idx;
        for (long long i = 0; i < e.count; ++i) {
          for (const auto& prop : e.props) {
            if (!prop.is_list) {
              if (size - at < size_t(type_size(prop.type))) throw truncated(i);
              at += type_size(prop.type);
              continue;
            }
            const int cs = type_size(prop.count_type), is = type_size(prop.type);
            if (size - at < size_t(cs)) throw truncated(i);
            const double len = read_binary(data + at, prop.count_type, swap);
            at += cs;
            if (!(len >= 0 && len <= 1e6))
              throw std::invalid_argument(name + ": " + e.name + " " + std::to_string(i) +
                                          ": bad list length " + std::to_string(len) + " (byte offset " +
                                          std::to_string(at - cs) + ")");
            const size_t bytes = size_t(len) * size_t(is);
            if (size - at < bytes) throw truncated(i);
            if (is_face && is_face_list(prop)) {
              idx.resize(size_t(len));
              for (size_t k = 0; k < idx.size(); ++k) {
                const double d = read_binary(data + at + k * is, prop.type, swap);
                if (!(d >= 0 && d < 2147483647.0))
                  throw std::invalid_argument(name + ": face " + std::to_string(i) + " names vertex " +
                                              std::to_string(d) + " (byte offset " + std::to_string(at) + ")");
                idx[k] = static_cast<long long>(d);
              }
              add_triangles(faces, idx.data(), (long long)idx.size());
            }
            at += bytes;
          }
        }
      }
    }
    if (at < size) {
      for (size_t q = at; q < size; ++q)
        if (!std::isspace((unsigned char)data[q]))
          throw std::invalid_argument(name + ": the header's counts do not match the data: " +
                                      std::to_string(size - at) +
                                      " bytes remain after the last declared element (byte offset " +
                                      std::to_string(at) + ")");
    }
    if (result.report.dropped_nonfinite > 0 && !faces.empty())
      throw std::invalid_argument(name + ": a mesh with non-finite vertex coordinates (" +
                                  std::to_string(result.report.dropped_nonfinite) + " vertices)");
    finish_faces(cloud, faces, name, use_remap ? &remap : nullptr);
  }
  bool has_vertex = false;
  for (const auto& e : h.elements) has_vertex |= e.name == "vertex";
  if (!has_vertex) throw std::invalid_argument(name + ": no vertex element in the header");
  apply_station_labels(cloud, h.stations, name);
  return result;
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------

namespace {
template <class T>
inline char* put(char* p, T v) {
  std::memcpy(p, &v, sizeof(T));
  return p + sizeof(T);
}
}  // namespace

void write_ply(const std::string& path, const PointCloud& cloud, const WriteOptions& options,
               const ProgressCallback& progress) {
  validate(cloud);
  const bool dbl = options.double_precision.value_or(!cloud.offset.isZero());
  detail::AtomicFile f(path);
  const Eigen::Index n = cloud.size();
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by Reliquary\n";
  char line[256];
  for (size_t s = 0; s < cloud.stations.size(); ++s)
    if (cloud.stations[s].has_position) {
      std::snprintf(line, sizeof line, "comment station %zu %.6f %.6f %.6f\n", s,
                    cloud.stations[s].position.x(), cloud.stations[s].position.y(),
                    cloud.stations[s].position.z());
      header += line;
    }
  for (size_t s = 0; s < cloud.stations.size(); ++s) {
    std::string name = cloud.stations[s].name;
    std::replace_if(name.begin(), name.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    if (!name.empty()) header += "comment station_name " + std::to_string(s) + " " + name + "\n";
  }
  header += "element vertex " + std::to_string(n) + "\n";
  const char* pt = dbl ? "double" : "float";
  header += std::string("property ") + pt + " x\nproperty " + pt + " y\nproperty " + pt + " z\n";
  if (cloud.has_normals()) header += "property float nx\nproperty float ny\nproperty float nz\n";
  if (cloud.has_colors()) header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (cloud.has_intensity()) header += "property float intensity\n";
  if (cloud.has_stations()) header += "property int station\n";
  for (const auto& [lname, values] : cloud.labels) header += "property int " + lname + "\n";
  if (cloud.faces.rows() > 0)
    header += "element face " + std::to_string(cloud.faces.rows()) + "\nproperty list uchar int vertex_indices\n";
  header += "end_header\n";
  f.write(header.data(), header.size());

  const size_t stride = (dbl ? 24 : 12) + (cloud.has_normals() ? 12 : 0) + (cloud.has_colors() ? 3 : 0) +
                        (cloud.has_intensity() ? 4 : 0) + (cloud.has_stations() ? 4 : 0) + 4 * cloud.labels.size();
  std::vector<const VecXi*> labels;
  for (const auto& [lname, values] : cloud.labels) labels.push_back(&values);
  // Blocks of 64 k rows through one buffer that stays in cache: a buffer the size of the file
  // cost more in first-touch page faults and zeroing than the conversion itself.
  const Eigen::Index block = 1 << 16;
  const Eigen::Index nf = cloud.faces.rows();
  std::unique_ptr<char[]> buf(new char[size_t(block) * std::max<size_t>(stride, 13)]);  // not zeroed
  for (Eigen::Index b0 = 0; b0 < n; b0 += block) {
    const Eigen::Index b1 = std::min(n, b0 + block);
    tbb::parallel_for(b0, b1, [&](Eigen::Index i) {
      char* p = buf.get() + size_t(i - b0) * stride;
      for (int c = 0; c < 3; ++c) {
        if (dbl) p = put(p, double(cloud.positions(i, c)) + cloud.offset[c]);
        else p = put(p, float(double(cloud.positions(i, c)) + cloud.offset[c]));
      }
      if (cloud.has_normals()) for (int c = 0; c < 3; ++c) p = put(p, cloud.normals(i, c));
      if (cloud.has_colors()) for (int c = 0; c < 3; ++c) p = put(p, cloud.colors(i, c));
      if (cloud.has_intensity()) p = put(p, cloud.intensity[i]);
      if (cloud.has_stations()) p = put(p, cloud.station[i]);
      for (const VecXi* l : labels) p = put(p, (*l)[i]);
    });
    f.write(buf.get(), size_t(b1 - b0) * stride);
    report_progress(progress, (nf > 0 ? 0.6f : 1.f) * float(b1) / float(n));
  }
  for (Eigen::Index b0 = 0; b0 < nf; b0 += block) {
    const Eigen::Index b1 = std::min(nf, b0 + block);
    tbb::parallel_for(b0, b1, [&](Eigen::Index i) {
      char* p = buf.get() + size_t(i - b0) * 13;
      p = put(p, uint8_t(3));
      for (int k = 0; k < 3; ++k) p = put(p, cloud.faces(i, k));
    });
    f.write(buf.get(), size_t(b1 - b0) * 13);
    report_progress(progress, 0.6f + 0.4f * float(b1) / float(nf));
  }
  report_progress(progress, 1.f);
  f.commit();
}

}  // namespace rq
