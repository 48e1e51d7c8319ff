#include "detail/text_rows.h"

#include "detail/huge_pages.h"
#include "detail/mapped_file.h"

#include <unistd.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fast_float/fast_float.h>

namespace rq::detail {

namespace {

constexpr size_t kChunkBytes = size_t(4) << 20;
constexpr int kMaxColumns = 32;

inline bool is_separator(char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r'; }
inline bool is_digit(char c) { return static_cast<unsigned char>(c - '0') < 10; }

constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

// Parses one number starting at p (no leading separators); returns its end or nullptr.
// Fast path for plain decimals ([-]ddd[.ddd], at most 15 digits): the digits form an exact
// integer m < 2^53 and m / 10^k is then correctly rounded (Clinger's fast path), which is what
// fast_float would return. Anything else (exponents, long mantissas, nan, inf) goes to fast_float.
inline const char* parse_number(const char* p, const char* end, double& v) {
  const char* q = p;
  bool negative = false;
  if (*q == '-') negative = true, ++q;
  else if (*q == '+') ++q;
  uint64_t m = 0;
  const char* digits = q;
  while (q < end && is_digit(*q)) m = m * 10 + uint64_t(*q++ - '0');
  long total = q - digits;
  long frac = 0;
  if (q < end && *q == '.') {
    const char* f = ++q;
    while (q < end && is_digit(*q)) m = m * 10 + uint64_t(*q++ - '0');
    frac = q - f;
    total += frac;
  }
  if (total > 0 && total <= 15 && (q == end || is_separator(*q) || *q == '\n')) {
    v = frac ? double(m) / kPow10[frac] : double(m);  // integers (intensity, colours): no division
    if (negative) v = -v;
    return q;
  }
  if (*p == '+') ++p;
  auto r = fast_float::from_chars(p, end, v);
  if (r.ec != std::errc()) return nullptr;
  if (r.ptr < end && !is_separator(*r.ptr) && *r.ptr != '\n') return nullptr;
  return r.ptr;
}

std::string token_at(const char* p, const char* end) {
  const char* q = p;
  while (q < end && !is_separator(*q) && q - p < 40) ++q;
  return std::string(p, q);
}

// Newlines in [p, end): byte lanes compared 32 at a time (vectorises; std::count did not).
long long count_newlines(const char* p, const char* end) {
  long long total = 0;
  while (p < end) {
    const size_t len = std::min<size_t>(size_t(end - p), 255 * 32);
    uint8_t lanes[32] = {0};
    size_t i = 0;
    for (; i + 32 <= len; i += 32)
      for (int k = 0; k < 32; ++k) lanes[k] += uint8_t(p[i + k] == '\n');
    for (int k = 0; k < 32; ++k) total += lanes[k];
    for (; i < len; ++i) total += p[i] == '\n';
    p += len;
  }
  return total;
}

// The same count, reading the file (pread into a small buffer) instead of touching the mapping:
// page faults are expensive on VMs, and this way each page of the mapping is faulted only once,
// by the parse, which hands it back right after. -1 when reading fails.
long long count_newlines_by_reading(int fd, long long offset, long long bytes) {
  thread_local std::vector<char> buffer(size_t(1) << 20);
  long long total = 0;
  while (bytes > 0) {
    const ssize_t got = ::pread(fd, buffer.data(), size_t(std::min<long long>(bytes, buffer.size())), offset);
    if (got <= 0) return -1;
    total += count_newlines(buffer.data(), buffer.data() + got);
    offset += got;
    bytes -= got;
  }
  return total;
}

struct ChunkState {
  long long kept = 0, rows = 0;
  size_t dropped = 0, no_return = 0;
  std::vector<CountLine> counts;
  long long error_line = -1;
  std::string error;
};

void set_error(ChunkState& s, long long line, std::string message) {
  s.error_line = line;
  s.error = std::move(message);
}

}  // namespace

void split_tokens(const char* p, const char* end, std::vector<std::pair<const char*, const char*>>& tokens) {
  tokens.clear();
  while (p < end) {
    while (p < end && (is_separator(*p) || *p == '\n')) ++p;
    if (p >= end) break;
    const char* q = p;
    while (q < end && !is_separator(*q) && *q != '\n') ++q;
    tokens.emplace_back(p, q);
    p = q;
  }
}

bool parse_double(const char* begin, const char* end, double& value) {
  if (begin < end && *begin == '+') ++begin;
  auto r = fast_float::from_chars(begin, end, value);
  return r.ec == std::errc() && r.ptr == end;
}

const char* skip_lines(const char* p, const char* end, long long count, long long* counted) {
  long long n = 0;
  while (n < count && p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', end - p));
    p = nl ? nl + 1 : end;
    ++n;
  }
  if (counted) *counted = n;
  return p;
}

TextRowsResult parse_text_rows(const char* begin, const char* end, const TextRowsOptions& opt,
                               PointCloud& out) {
  const ColumnMap& m = opt.map;
  if (m.columns < 1 || m.columns > kMaxColumns)
    throw std::invalid_argument(opt.name + ": rows of " + std::to_string(m.columns) +
                                " columns are not supported (at most " +
                                std::to_string(kMaxColumns) + ")");
  // Cut into chunks at line ends.
  std::vector<const char*> cuts{begin};
  for (const char* p = begin + kChunkBytes; p < end;) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', end - p));
    if (!nl || nl + 1 >= end) break;
    cuts.push_back(nl + 1);
    p = nl + 1 + kChunkBytes;
  }
  cuts.push_back(end);
  const size_t chunks = cuts.size() - 1;

  // Pass 1: lines per chunk (line numbers for messages, capacity for the output).
  std::vector<long long> lines(chunks);
  tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
    long long n = opt.mapped_fd >= 0
                      ? count_newlines_by_reading(opt.mapped_fd, opt.mapped_offset + (cuts[c] - begin), cuts[c + 1] - cuts[c])
                      : count_newlines(cuts[c], cuts[c + 1]);
    if (n < 0) n = count_newlines(cuts[c], cuts[c + 1]);  // read failed: count in the mapping
    if (cuts[c + 1] > cuts[c] && cuts[c + 1][-1] != '\n') ++n;
    lines[c] = n;
  });
  std::vector<long long> first_line(chunks + 1, 0);
  for (size_t c = 0; c < chunks; ++c) first_line[c + 1] = first_line[c] + lines[c];
  const long long capacity = first_line[chunks];

  const Eigen::Index base = out.size();
  const bool want_colors = m.red >= 0, want_intensity = m.intensity >= 0, want_normals = m.nx >= 0;
  auto grow = [&](Eigen::Index rows) {
    out.positions.conservativeResize(rows, 3);
    if (want_colors) out.colors.conservativeResize(rows, 3);
    if (want_intensity) out.intensity.conservativeResize(rows);
    if (want_normals) out.normals.conservativeResize(rows, 3);
    for (const auto& [name, col] : m.labels) out.labels[name].conservativeResize(rows);
  };
  if (base > 0 && (want_colors != out.has_colors() || want_intensity != out.has_intensity() ||
                   want_normals != out.has_normals()))
    throw std::invalid_argument(opt.name + ": line " + std::to_string(opt.first_line) +
                                ": this scan's columns differ from the previous scan's");
  grow(base + capacity);
  // Fresh output pages: ask for huge pages before the first touch (4 KiB faults dominate here).
  advise_huge_pages(out.positions.data(), sizeof(float) * out.positions.size());
  if (want_colors) advise_huge_pages(out.colors.data(), out.colors.size());
  if (want_intensity) advise_huge_pages(out.intensity.data(), sizeof(float) * out.intensity.size());
  if (want_normals) advise_huge_pages(out.normals.data(), sizeof(float) * out.normals.size());
  float* P = out.positions.data();
  uint8_t* C = want_colors ? out.colors.data() : nullptr;
  float* I = want_intensity ? out.intensity.data() : nullptr;
  float* N = want_normals ? out.normals.data() : nullptr;
  std::vector<int32_t*> L;
  for (const auto& [name, col] : m.labels) L.push_back(out.labels[name].data());

  const Eigen::Matrix4d T = opt.transform;
  std::vector<ChunkState> state(chunks);

  auto parse_chunk = [&](size_t c) {
    ChunkState& s = state[c];
    const char* p = cuts[c];
    const char* chunk_end = cuts[c + 1];
    long long line = opt.first_line + first_line[c];
    Eigen::Index w = base + first_line[c];
    double v[kMaxColumns];
    for (; p < chunk_end; ++line) {
      int n = 0;
      while (true) {  // the numbers of one line, up to its '\n'
        while (p < chunk_end && is_separator(*p)) ++p;
        if (p >= chunk_end || *p == '\n') break;
        if (n == kMaxColumns) {
          n = kMaxColumns + 1;
          break;
        }
        const char* r = parse_number(p, chunk_end, v[n]);
        if (!r) {
          const char* eol = static_cast<const char*>(std::memchr(p, '\n', chunk_end - p));
          set_error(s, line, "column " + std::to_string(n + 1) + ": '" + token_at(p, eol ? eol : chunk_end) +
                                 "' is not a number");
          return;
        }
        ++n;
        p = r;
      }
      if (n > kMaxColumns) {
        const char* eol = static_cast<const char*>(std::memchr(p, '\n', chunk_end - p));
        p = eol ? eol : chunk_end;
      }
      if (p < chunk_end) ++p;  // past the '\n'
      if (n == 0) continue;  // blank line
      if (n == 1 && opt.allow_count_lines && v[0] >= 0 && v[0] < 9e15 && v[0] == std::floor(v[0])) {
        s.counts.push_back({line, static_cast<long long>(v[0]), s.rows, s.kept});
        continue;
      }
      if (n != m.columns) {
        set_error(s, line, "expected " + std::to_string(m.columns) + " columns, got " +
                               (n > kMaxColumns ? "more than " + std::to_string(kMaxColumns)
                                                : std::to_string(n)));
        return;
      }
      ++s.rows;
      double x = v[m.x], y = v[m.y], z = v[m.z];
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) { ++s.dropped; continue; }
      if (opt.skip_zero_points && x == 0 && y == 0 && z == 0) { ++s.no_return; continue; }
      if (opt.transform_points) {
        const double tx = T(0, 0) * x + T(0, 1) * y + T(0, 2) * z + T(0, 3);
        const double ty = T(1, 0) * x + T(1, 1) * y + T(1, 2) * z + T(1, 3);
        const double tz = T(2, 0) * x + T(2, 1) * y + T(2, 2) * z + T(2, 3);
        x = tx, y = ty, z = tz;
      }
      P[3 * w + 0] = static_cast<float>(x - opt.offset.x());
      P[3 * w + 1] = static_cast<float>(y - opt.offset.y());
      P[3 * w + 2] = static_cast<float>(z - opt.offset.z());
      if (C) {
        const int cols[3] = {m.red, m.green, m.blue};
        for (int k = 0; k < 3; ++k) {
          double value = v[cols[k]];
          if (opt.colors_unit_range) value *= 255.0;
          if (!(value >= 0 && value <= 255.5)) {
            set_error(s, line, "colour value " + std::to_string(v[cols[k]]) +
                                   " outside 0..255 (column " + std::to_string(cols[k] + 1) + ")");
            return;
          }
          C[3 * w + k] = static_cast<uint8_t>(std::min(255.0, value + 0.5));
        }
      }
      if (I) I[w] = static_cast<float>(v[m.intensity]);
      if (N) {
        N[3 * w + 0] = static_cast<float>(v[m.nx]);
        N[3 * w + 1] = static_cast<float>(v[m.ny]);
        N[3 * w + 2] = static_cast<float>(v[m.nz]);
      }
      for (size_t k = 0; k < L.size(); ++k) {
        const double label = v[m.labels[k].second];
        if (!(label >= -2147483648.0 && label <= 2147483647.0 && label == std::floor(label))) {
          set_error(s, line, "'" + m.labels[k].first + "' value " + std::to_string(label) +
                                 " is not a 32-bit integer");
          return;
        }
        L[k][w] = static_cast<int32_t>(label);
      }
      ++w;
      ++s.kept;
    }
  };

  // Pass 2 in batches, so progress and cancel are handled on the calling thread.
  const size_t batch = std::max<size_t>(8, 4 * tbb::this_task_arena::max_concurrency());
  const size_t total_bytes = std::max<size_t>(1, end - begin);
  for (size_t c0 = 0; c0 < chunks; c0 += batch) {
    const size_t c1 = std::min(chunks, c0 + batch);
    tbb::parallel_for(c0, c1, [&](size_t c) { parse_chunk(c); });
    for (size_t c = c0; c < c1; ++c)
      if (state[c].error_line >= 0) {
        grow(base);
        throw std::invalid_argument(opt.name + ": line " + std::to_string(state[c].error_line) +
                                    ": " + state[c].error);
      }
    if (opt.mapped_fd >= 0) release_pages(cuts[c0], cuts[c1]);
    const float done = float(cuts[c1] - begin) / float(total_bytes);
    try {
      report_progress(opt.progress, opt.progress_from + (opt.progress_to - opt.progress_from) * done);
    } catch (...) {
      grow(base);
      throw;
    }
  }

  // Compact the chunks' rows to be contiguous.
  TextRowsResult result;
  Eigen::Index w = base;
  for (size_t c = 0; c < chunks; ++c) {
    const ChunkState& s = state[c];
    for (const CountLine& cl : s.counts)
      result.count_lines.push_back({cl.line, cl.declared, result.rows + cl.rows_before,
                                    result.kept + cl.kept_before});
    const Eigen::Index from = base + first_line[c];
    if (from != w && s.kept > 0) {
      std::memmove(P + 3 * w, P + 3 * from, sizeof(float) * 3 * s.kept);
      if (C) std::memmove(C + 3 * w, C + 3 * from, 3 * s.kept);
      if (I) std::memmove(I + w, I + from, sizeof(float) * s.kept);
      if (N) std::memmove(N + 3 * w, N + 3 * from, sizeof(float) * 3 * s.kept);
      for (int32_t* l : L) std::memmove(l + w, l + from, sizeof(int32_t) * s.kept);
    }
    w += s.kept;
    result.rows += s.rows;
    result.kept += s.kept;
    result.dropped_nonfinite += s.dropped;
    result.no_return += s.no_return;
  }
  grow(w);
  return result;
}

}  // namespace rq::detail
