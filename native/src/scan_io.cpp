#include "reliquary/scan_io.h"

#include "reliquary/e57_io.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "detail/atomic_file.h"
#include "detail/mapped_file.h"
#include "detail/scan_formats.h"
#include "detail/text_rows.h"

namespace rq {
namespace detail {

std::string extension_of(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

namespace {

using Tokens = std::vector<std::pair<const char*, const char*>>;

// The next non-blank line from p: its tokens, its end, and its line number.
struct Line {
  const char* begin = nullptr;
  const char* end = nullptr;  // past the newline
  long long number = 0;
  Tokens tokens;
};

bool next_nonblank_line(const char*& p, const char* end, long long& line, Line& out) {
  while (p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', end - p));
    const char* eol = nl ? nl : end;
    split_tokens(p, eol, out.tokens);
    out.begin = p;
    out.end = nl ? nl + 1 : end;
    out.number = line++;
    p = out.end;
    if (!out.tokens.empty()) return true;
  }
  return false;
}

std::vector<double> numbers_of(const Line& l, const std::string& name, const char* what) {
  std::vector<double> v;
  for (auto [b, e] : l.tokens) {
    double x;
    if (!parse_double(b, e, x))
      throw std::invalid_argument(name + ": line " + std::to_string(l.number) + ": " + what +
                                  ": '" + printable(b, e) +
                                  "' is not a number");
    v.push_back(x);
  }
  return v;
}

// Column layout of .pts/.ptx rows: x y z [intensity] [r g b].
ColumnMap leica_columns(int n, const std::string& name, long long line) {
  ColumnMap m;
  m.columns = n;
  switch (n) {
    case 3: break;
    case 4: m.intensity = 3; break;
    case 6: m.red = 3, m.green = 4, m.blue = 5; break;
    case 7: m.intensity = 3, m.red = 4, m.green = 5, m.blue = 6; break;
    default:
      throw std::invalid_argument(name + ": line " + std::to_string(line) +
                                  ": expected 3, 4, 6 or 7 columns (x y z [intensity] [r g b]), got " +
                                  std::to_string(n));
  }
  return m;
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void empty_error(size_t size, const std::string& name) {
  if (size == 0) throw std::invalid_argument(name + ": empty file");
  throw std::invalid_argument(name + ": no points in file");
}

}  // namespace

ReadResult read_pts(const char* data, size_t size, const std::string& name, const ReadOptions& o,
                    const ProgressCallback& progress) {
  const char* end = data + size;
  const char* p = data;
  long long line_no = 1;
  Line l;
  bool found = false;
  while (next_nonblank_line(p, end, line_no, l)) {
    if (l.tokens.size() == 1) {  // a count line
      numbers_of(l, name, "count line");
      continue;
    }
    found = true;
    break;
  }
  if (!found) empty_error(size, name);
  ReadResult result;
  result.report.format = "pts";
  detail::TextRowsOptions opt;
  opt.map = leica_columns(int(l.tokens.size()), name, l.number);
  numbers_of(l, name, "column");
  opt.offset = choose_offset(sample_rows(l.begin, end, opt.map), o);
  opt.allow_count_lines = true;
  opt.mapped_fd = o.mapped_file_descriptor;
  opt.name = name;
  opt.progress = progress;
  PointCloud& cloud = result.cloud;
  cloud.offset = opt.offset;
  auto rows = parse_text_rows(data, end, opt, cloud);
  result.report.dropped_nonfinite = rows.dropped_nonfinite;

  // Scans: each count line starts one; its count must match the rows that follow.
  const auto& counts = rows.count_lines;
  for (size_t s = 0; s < counts.size(); ++s) {
    const long long next = s + 1 < counts.size() ? counts[s + 1].rows_before : rows.rows;
    const long long found_rows = next - counts[s].rows_before;
    if (found_rows != counts[s].declared)
      throw std::invalid_argument(name + ": line " + std::to_string(counts[s].line) +
                                  ": count line declares " + std::to_string(counts[s].declared) +
                                  " points but " + std::to_string(found_rows) + " follow");
  }
  if (!counts.empty() && counts[0].rows_before > 0)
    throw std::invalid_argument(name + ": line " + std::to_string(counts[0].line) +
                                ": count line after " + std::to_string(counts[0].rows_before) +
                                " points without one");
  result.report.scans = std::max<size_t>(1, counts.size());
  if (counts.size() > 1) {
    cloud.stations.resize(counts.size());
    cloud.station.resize(cloud.size());
    for (size_t s = 0; s < counts.size(); ++s) {
      const long long b = counts[s].kept_before;
      const long long e = s + 1 < counts.size() ? counts[s + 1].kept_before : rows.kept;
      cloud.station.segment(b, e - b).setConstant(int32_t(s));
    }
  }
  return result;
}

ReadResult read_ptx(const char* data, size_t size, const std::string& name, const ReadOptions& o,
                    const ProgressCallback& progress) {
  const char* end = data + size;
  const char* p = data;
  long long line_no = 1;
  ReadResult result;
  result.report.format = "ptx";
  PointCloud& cloud = result.cloud;
  std::vector<long long> kept_per_scan;
  bool have_offset = false;
  Line l;
  while (next_nonblank_line(p, end, line_no, l)) {
    // Header: columns, rows, scanner position, three axes, 4x4 transform (row-vector form).
    const size_t scan = kept_per_scan.size() + 1;
    auto header_error = [&](const Line& at, const std::string& what) {
      return std::invalid_argument(name + ": line " + std::to_string(at.number) + ": scan " +
                                   std::to_string(scan) + " header: " + what);
    };
    auto header_numbers = [&](size_t count, const char* what) {
      auto v = numbers_of(l, name, what);
      if (v.size() != count)
        throw header_error(l, "expected " + std::to_string(count) + " numbers (" + what + "), got " +
                                  std::to_string(v.size()));
      return v;
    };
    const double cols = header_numbers(1, "number of columns")[0];
    if (!next_nonblank_line(p, end, line_no, l)) throw header_error(l, "truncated after the column count");
    const double rows_d = header_numbers(1, "number of rows")[0];
    // Range-checked before any conversion: each count an integer in [0, 2^31), and every cell
    // needs a line (at least one byte) in what is left of the file.
    if (!(cols >= 0 && rows_d >= 0 && cols < 2147483648.0 && rows_d < 2147483648.0 &&
          cols == std::floor(cols) && rows_d == std::floor(rows_d)))
      throw header_error(l, "expected the numbers of columns and rows as integers from 0 to 2147483647, got " +
                                short_number(cols) + " and " + short_number(rows_d));
    if (cols * rows_d > double(end - p))
      throw header_error(l, std::to_string((long long)cols) + " columns x " + std::to_string((long long)rows_d) +
                                " rows = " + std::to_string((long long)cols * (long long)rows_d) +
                                " points, but only " + std::to_string(end - p) + " bytes follow");
    std::vector<std::vector<double>> h;
    const char* what[] = {"scanner position", "scanner x axis", "scanner y axis", "scanner z axis",
                          "transform row 1", "transform row 2", "transform row 3", "transform row 4"};
    for (int k = 0; k < 8; ++k) {
      if (!next_nonblank_line(p, end, line_no, l)) throw header_error(l, std::string("truncated before the ") + what[k]);
      h.push_back(header_numbers(k < 4 ? 3 : 4, what[k]));
    }
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) M(r, c) = h[4 + r][c];
    Station st;
    st.transform = M.transpose();  // ptx stores p_world = [x y z 1] * M
    st.position = Eigen::Vector3d(h[0][0], h[0][1], h[0][2]);
    st.has_position = true;
    if (!st.transform.allFinite()) throw header_error(l, "transform is not finite");

    const long long count = static_cast<long long>(cols) * static_cast<long long>(rows_d);
    long long counted = 0;
    const char* data_begin = p;
    const char* data_end = skip_lines(p, end, count, &counted);
    if (counted < count)
      throw std::invalid_argument(name + ": line " + std::to_string(line_no) + ": scan " +
                                  std::to_string(scan) + " declares " + std::to_string((long long)cols) +
                                  " columns x " + std::to_string((long long)rows_d) + " rows = " +
                                  std::to_string(count) + " points, but only " +
                                  std::to_string(counted) + " lines follow");
    detail::TextRowsOptions opt;
    Line first;
    const char* q = data_begin;
    long long q_line = line_no;
    if (count > 0 && next_nonblank_line(q, data_end, q_line, first)) {
      opt.map = leica_columns(int(first.tokens.size()), name, first.number);
      if (!have_offset) {  // from this scan's rows after its transform (the scanner may sit at 0 0 0)
        auto samples = sample_rows(data_begin, data_end, opt.map, &st.transform, true);
        if (samples.empty()) samples.push_back(st.transform.block<3, 1>(0, 3));
        cloud.offset = choose_offset(samples, o);
        have_offset = true;
      }
      opt.offset = cloud.offset;
      opt.transform_points = true;
      opt.transform = st.transform;
      opt.skip_zero_points = true;
      opt.mapped_fd = o.mapped_file_descriptor;
      opt.first_line = line_no;
      opt.name = name;
      opt.progress = progress;
      opt.progress_from = float(data_begin - data) / float(size);
      opt.progress_to = float(data_end - data) / float(size);
      auto rows = parse_text_rows(data_begin, data_end, opt, cloud);
      if (rows.rows != count)
        throw std::invalid_argument(name + ": line " + std::to_string(line_no) + ": scan " +
                                    std::to_string(scan) + " declares " + std::to_string(count) +
                                    " points, but " + std::to_string(rows.rows) + " rows follow");
      result.report.dropped_nonfinite += rows.dropped_nonfinite;
      result.report.no_return += rows.no_return;
      kept_per_scan.push_back(rows.kept);
    } else {
      kept_per_scan.push_back(0);
    }
    cloud.stations.push_back(st);
    p = data_end;
    line_no += counted;
  }
  if (kept_per_scan.empty()) empty_error(size, name);
  result.report.scans = kept_per_scan.size();
  cloud.station.resize(cloud.size());
  long long at = 0;
  for (size_t s = 0; s < kept_per_scan.size(); ++s) {
    cloud.station.segment(at, kept_per_scan[s]).setConstant(int32_t(s));
    at += kept_per_scan[s];
  }
  return result;
}

ReadResult read_xyz(const char* data, size_t size, const std::string& name, const ReadOptions& o,
                    const ProgressCallback& progress) {
  const char* end = data + size;
  const char* p = data;
  long long line_no = 1;
  Line l;
  if (!next_nonblank_line(p, end, line_no, l)) empty_error(size, name);
  detail::TextRowsOptions opt;
  ColumnMap& m = opt.map;
  double dummy;
  bool header = false;
  for (auto [b, e] : l.tokens)
    if (!parse_double(b, e, dummy)) header = true;
  const char* data_begin = data;
  long long first_line = 1;
  if (header) {
    // Column names, e.g. "x,y,z,r,g,b" or CloudCompare's "//X Y Z R G B Nx Ny Nz".
    m = ColumnMap{};
    m.x = m.y = m.z = -1;
    m.columns = int(l.tokens.size());
    for (int k = 0; k < m.columns; ++k) {
      std::string t(l.tokens[k].first, l.tokens[k].second);
      t.erase(std::remove_if(t.begin(), t.end(), [](char c) { return c == '"' || c == '\'' || c == '/' || c == '#'; }), t.end());
      std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
      if (t == "x") m.x = k;
      else if (t == "y") m.y = k;
      else if (t == "z") m.z = k;
      else if (t == "r" || t == "red") m.red = k;
      else if (t == "g" || t == "green") m.green = k;
      else if (t == "b" || t == "blue") m.blue = k;
      else if (t == "nx" || t == "normal_x") m.nx = k;
      else if (t == "ny" || t == "normal_y") m.ny = k;
      else if (t == "nz" || t == "normal_z") m.nz = k;
      else if (t == "i" || t == "intensity" || t == "scalar_intensity" || t == "reflectance") m.intensity = k;
      else if (t == "part" || t == "label") m.labels.emplace_back(t, k);
    }
    if (m.x < 0 || m.y < 0 || m.z < 0)
      throw std::invalid_argument(name + ": line " + std::to_string(l.number) +
                                  ": header line names no x, y and z columns");
    if ((m.red >= 0) != (m.green >= 0) || (m.red >= 0) != (m.blue >= 0)) m.red = m.green = m.blue = -1;
    if ((m.nx >= 0) != (m.ny >= 0) || (m.nx >= 0) != (m.nz >= 0)) m.nx = m.ny = m.nz = -1;
    data_begin = l.end;
    first_line = l.number + 1;
    if (!next_nonblank_line(p, end, line_no, l)) empty_error(size, name);
  } else {
    const int n = int(l.tokens.size());
    m.columns = n;
    switch (n) {
      case 3: break;
      case 4: m.intensity = 3; break;
      case 6: m.red = 3, m.green = 4, m.blue = 5; break;
      case 7: m.intensity = 3, m.red = 4, m.green = 5, m.blue = 6; break;
      case 9: m.red = 3, m.green = 4, m.blue = 5, m.nx = 6, m.ny = 7, m.nz = 8; break;
      default:
        throw std::invalid_argument(name + ": line " + std::to_string(l.number) + ": " +
                                    std::to_string(n) +
                                    " columns without a header line; expected 3 (x y z), 4 (+ intensity), "
                                    "6 (+ r g b), 7 (+ intensity r g b) or 9 (+ r g b nx ny nz), "
                                    "or a header line naming the columns");
    }
  }
  const auto first = numbers_of(l, name, "column");
  if (int(first.size()) != m.columns)
    throw std::invalid_argument(name + ": line " + std::to_string(l.number) + ": expected " +
                                std::to_string(m.columns) + " columns, got " + std::to_string(first.size()));
  opt.offset = choose_offset(sample_rows(data_begin, end, m), o);
  opt.first_line = first_line;
  opt.name = name;
  opt.progress = progress;
  opt.mapped_fd = o.mapped_file_descriptor;
  ReadResult result;
  result.report.format = "xyz";
  result.report.scans = 1;
  result.cloud.offset = opt.offset;
  auto rows = parse_text_rows(data_begin, end, opt, result.cloud);
  result.report.dropped_nonfinite = rows.dropped_nonfinite;
  return result;
}

}  // namespace detail

ReadResult read_point_cloud_from_memory(const char* data, size_t size, const std::string& name,
                                        const ReadOptions& options, const ProgressCallback& progress) {
  const std::string ext = detail::extension_of(name);
  if (size >= 3 && std::memcmp(data, "\xEF\xBB\xBF", 3) == 0) {  // a UTF-8 byte order mark
    data += 3;
    size -= 3;
  }
  if (!options.scans.empty() && ext != "e57")
    throw std::invalid_argument(name + ": choosing scans by name or index works for .e57 files only");
  ReadResult r;
  if (ext == "pts") r = detail::read_pts(data, size, name, options, progress);
  else if (ext == "ptx") r = detail::read_ptx(data, size, name, options, progress);
  else if (ext == "xyz" || ext == "txt" || ext == "csv" || ext == "asc") r = detail::read_xyz(data, size, name, options, progress);
  else if (ext == "ply") r = detail::read_ply(data, size, name, options, progress);
  else if (ext == "e57") r = detail::read_e57(data, size, name, options, progress);
  else
    throw std::invalid_argument(name + ": unsupported file type '." + ext +
                                "' (expected .pts, .ptx, .xyz, .txt, .csv, .ply or .e57)");
  if (r.cloud.size() == 0 && r.report.dropped_nonfinite + r.report.no_return > 0) {
    std::string why;
    if (r.report.no_return > 0) why = std::to_string(r.report.no_return) + " no-return cells (0 0 0)";
    if (r.report.dropped_nonfinite > 0)
      why += (why.empty() ? "" : ", ") + std::to_string(r.report.dropped_nonfinite) + " rows with NaN or inf";
    throw std::invalid_argument(name + (r.report.no_return ? ": no points (" : ": no finite points (") + why + ")");
  }
  report_progress(progress, 1.f);
  return r;
}

ReadResult read_point_cloud(const std::string& path, const ReadOptions& options, const ProgressCallback& progress) {
  detail::MappedFile file(path);
  ReadOptions o = options;
  o.mapped_file_descriptor = file.descriptor();
  ReadResult r;
  try {
    r = read_point_cloud_from_memory(file.data(), file.size(), path, o, progress);
  } catch (const Cancelled&) {
    throw;
  } catch (...) {
    file.throw_if_changed();  // a truncated file's zeros make odd errors: say what happened
    throw;
  }
  file.throw_if_changed();
  return r;
}

// ---------------------------------------------------------------------------------------------
// .pts writer: formatted in parallel blocks, written in order.

namespace {

char* put_double(char* p, char* end, double v, int decimals) {
  auto r = std::to_chars(p, end, v, std::chars_format::fixed, decimals);
  return r.ptr;
}

}  // namespace

void write_pts(const std::string& path, const PointCloud& cloud, const WriteOptions& options,
               const ProgressCallback& progress) {
  validate(cloud);
  const Eigen::Index n = cloud.size();
  // One count-line block per station (in station order, so the scans read back as they were);
  // a cloud without stations is one block.
  std::vector<Eigen::Index> order;
  std::vector<Eigen::Index> block_sizes{n};
  if (cloud.has_stations()) {
    const int32_t lo = n ? cloud.station.minCoeff() : 0;
    if (lo < 0) throw std::invalid_argument("write_pts: station ids must be >= 0, got " + std::to_string(lo));
    const size_t scans = std::max<size_t>(cloud.stations.size(), n ? size_t(cloud.station.maxCoeff()) + 1 : 0);
    if (scans > 1) {
      block_sizes.assign(scans, 0);
      for (Eigen::Index i = 0; i < n; ++i) ++block_sizes[size_t(cloud.station[i])];
      std::vector<Eigen::Index> at(scans, 0);
      for (size_t s = 1; s < scans; ++s) at[s] = at[s - 1] + block_sizes[s - 1];
      order.resize(size_t(n));
      for (Eigen::Index i = 0; i < n; ++i) order[size_t(at[size_t(cloud.station[i])]++)] = i;
    }
  }
  detail::AtomicFile f(path);
  const Eigen::Index block = 1 << 16;
  std::vector<std::string> bufs(16);
  char count_line[32];
  Eigen::Index written = 0;  // rows, over all blocks
  for (size_t scan = 0; scan < block_sizes.size(); ++scan) {
    const int len = std::snprintf(count_line, sizeof count_line, "%lld\n", static_cast<long long>(block_sizes[scan]));
    f.write(count_line, size_t(len));
    const Eigen::Index first = written, last = written + block_sizes[scan];
    for (Eigen::Index b0 = first; b0 < last; b0 += block * Eigen::Index(bufs.size())) {
      tbb::parallel_for(size_t(0), bufs.size(), [&](size_t k) {
        const Eigen::Index s = b0 + Eigen::Index(k) * block, e = std::min(last, s + block);
        std::string& out = bufs[k];
        out.resize(std::max<Eigen::Index>(0, e - s) * 140);
        char* p = out.data();
        char* pe = out.data() + out.size();
        for (Eigen::Index r = s; r < e; ++r) {
          const Eigen::Index i = order.empty() ? r : order[size_t(r)];
          for (int c = 0; c < 3; ++c) {
            p = put_double(p, pe, double(cloud.positions(i, c)) + cloud.offset[c], 6);
            *p++ = ' ';
          }
          if (cloud.has_intensity() || cloud.has_colors()) {
            // The value as read (954, -1203 or 0.4172): shortest text that reads back exactly.
            const float intensity = cloud.has_intensity() ? cloud.intensity[i] : 0.f;
            p = std::to_chars(p, pe, std::isfinite(intensity) ? intensity : 0.f).ptr;
            *p++ = ' ';
          }
          if (cloud.has_colors())
            for (int c = 0; c < 3; ++c) {
              p = std::to_chars(p, pe, int(cloud.colors(i, c))).ptr;
              *p++ = ' ';
            }
          p[-1] = '\n';
        }
        out.resize(p - out.data());
      });
      for (auto& s : bufs) {
        f.write(s.data(), s.size());
        s.clear();
      }
      report_progress(progress,
                      float(std::min<Eigen::Index>(last, b0 + block * Eigen::Index(bufs.size()))) /
                          float(std::max<Eigen::Index>(1, n)));
    }
    written = last;
  }
  f.commit();
}

void write_point_cloud(const std::string& path, const PointCloud& cloud, const WriteOptions& options,
                       const ProgressCallback& progress) {
  const std::string ext = detail::extension_of(path);
  if (ext == "ply") return write_ply(path, cloud, options, progress);
  if (ext == "pts") return write_pts(path, cloud, options, progress);
  if (ext == "e57") return write_e57(path, cloud, E57WriteOptions{options.e57_resolution}, progress);
  throw std::invalid_argument(path + ": cannot write '." + ext + "' files (expected .ply, .pts or .e57)");
}

}  // namespace rq
