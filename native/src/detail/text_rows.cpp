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

constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
constexpr uint64_t kPow10Int[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

// Byte classes for the line scanner: 1 separator, 2 newline, 0 anything else.
struct ByteClasses {
  uint8_t c[256] = {};
  constexpr ByteClasses() {
    c[uint8_t(' ')] = c[uint8_t('\t')] = c[uint8_t(',')] = c[uint8_t(';')] = c[uint8_t('\r')] = 1;
    c[uint8_t('\n')] = 2;
  }
};
constexpr ByteClasses kClass;
inline int byte_class(char c) { return kClass.c[uint8_t(c)]; }

constexpr uint64_t kZeros = 0x3030303030303030ULL;

inline uint64_t load8(const char* p) {
  uint64_t x;
  std::memcpy(&x, p, 8);
  return x;
}

// Leading decimal digits in 8 bytes (first byte lowest, little-endian), 0..8, given a = bytes ^ '0'
// (digits become 0..9; every other byte has a lane value >= 10 or its top bit set).
inline int digit_run(uint64_t a) {
  const uint64_t non_digit = (((a & 0x7f7f7f7f7f7f7f7fULL) + 0x7676767676767676ULL) | a) & 0x8080808080808080ULL;
  return non_digit ? __builtin_ctzll(non_digit) >> 3 : 8;
}

// Value of the first n (0..8) digits of a (as above): shifted so they are the last of eight digits
// (the dropped bytes become leading zeros), then the usual SWAR 8-digit conversion.
inline uint64_t digits_value(uint64_t a, int n) {
  uint64_t v = n ? a << (64 - 8 * n) : 0;
  v = v * 10 + (v >> 8);
  return (((v & 0x000000FF000000FFULL) * (100 + (1000000ULL << 32))) +
          (((v >> 16) & 0x000000FF000000FFULL) * (1 + (10000ULL << 32)))) >> 32;
}

// See parse_plain_decimal (inlined into the line loop).
__attribute__((always_inline)) inline bool plain_decimal(const char*& p, double& v) {
  const char* q = p;
  const bool negative = *q == '-';
  q += negative | (*q == '+');
  const uint64_t a = load8(q) ^ kZeros;
  const int whole = digit_run(a);
  uint64_t m = digits_value(a, whole);
  q += whole;
  int frac = 0;
  if (*q == '.') {
    const uint64_t b = load8(++q) ^ kZeros;
    frac = digit_run(b);
    m = m * kPow10Int[frac] + digits_value(b, frac);
    q += frac;
  }
  // A ninth digit, an exponent or any other character ends the fast path, as do no digits at all.
  // m <= 2^53 and frac <= 8: m and 10^frac are exact doubles, so the quotient is correctly rounded
  // (Clinger), exactly what fast_float returns.
  if (whole + frac == 0 || byte_class(*q) == 0 || m > (uint64_t(1) << 53)) return false;
  double d = double(m);
  if (frac) d /= kPow10[frac];  // integers (intensity, colours): no division
  v = negative ? -d : d;
  p = q;
  return true;
}

}  // namespace

bool parse_plain_decimal(const char*& p, double& v) { return plain_decimal(p, v); }

const char* parse_number(const char* p, const char* end, double& v) {
  if (*p == '+') ++p;
  auto r = fast_float::from_chars(p, end, v);
  if (r.ec != std::errc()) return nullptr;
  if (r.ptr < end && byte_class(*r.ptr) == 0) return nullptr;
  return r.ptr;
}

namespace {

// One line of exactly `columns` numbers of the plain shape, each after optional separators, then
// optional separators and '\n'. Returns the pointer past the '\n', or nullptr when the line has
// any other shape (the caller parses it again the general way). Reads only below limit + 32.
inline const char* parse_plain_line(const char* p, const char* limit, int columns, double* v) {
  for (int k = 0; k < columns; ++k) {
    while (p < limit && byte_class(*p) == 1) ++p;
    if (p >= limit || !plain_decimal(p, v[k])) return nullptr;
  }
  while (p < limit && byte_class(*p) == 1) ++p;
  return p < limit && *p == '\n' ? p + 1 : nullptr;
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

  // Lines of the plain shape take the fast path; reading up to 32 bytes ahead stays inside [begin, end).
  const char* plain_limit = end - begin > 64 ? end - 64 : begin;
  const bool plain_lines = !(opt.allow_count_lines && m.columns == 1);
  auto parse_chunk = [&](size_t c) {
    ChunkState& s = state[c];
    const char* p = cuts[c];
    const char* chunk_end = cuts[c + 1];
    long long line = opt.first_line + first_line[c];
    Eigen::Index w = base + first_line[c];
    double v[kMaxColumns];
    for (; p < chunk_end; ++line) {
      int n = m.columns;
      if (const char* next = plain_lines ? parse_plain_line(p, plain_limit, n, v) : nullptr) {
        p = next;
      } else {
        n = 0;
        while (true) {  // the numbers of one line, up to its '\n'
          while (p < chunk_end && byte_class(*p) == 1) ++p;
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
