#include "detail/text_rows.h"

#include "detail/huge_pages.h"
#include "detail/mapped_file.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <fast_float/fast_float.h>

namespace rq::detail {

namespace {

// 1 MiB chunks, a batch of 4 per thread: a batch's staged rows (~3 MB) stay in cache until copied.
constexpr size_t kChunkBytes = size_t(1) << 20;
constexpr size_t kBatchFactor = 4;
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
  uint64_t bits;  // the sign set without a branch (intensity signs are random), before the division:
  std::memcpy(&bits, &d, 8);  // (-m) / 10^k == -(m / 10^k) exactly, and nothing waits on the quotient
  bits |= uint64_t(negative) << 63;
  std::memcpy(&d, &bits, 8);
  v = frac ? d / kPow10[frac] : d;  // integers (intensity, colours): no division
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
  while (q < end && !is_separator(*q) && *q != '\n' && q - p < 40) ++q;
  return printable(p, q);
}

// Lines and positions are relative to the chunk until its batch is done.
struct ChunkState {
  long long lines = 0;  // lines parsed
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

std::string printable(const char* begin, const char* end, size_t limit) {
  std::string s;
  static const char hex[] = "0123456789abcdef";
  for (const char* p = begin; p < end && size_t(p - begin) < limit; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (c >= 0x20 && c < 0x7f) {
      s += char(c);
    } else {
      s += "\\x";
      s += hex[c >> 4];
      s += hex[c & 15];
    }
  }
  return s;
}

std::vector<Eigen::Vector3d> sample_rows(const char* begin, const char* end, const ColumnMap& m,
                                         const Eigen::Matrix4d* T, bool skip_zero, int count) {
  std::vector<Eigen::Vector3d> out;
  if (end <= begin || count <= 0) return out;
  constexpr int kWindows = 64;
  const int per_window = std::max(1, count / kWindows);
  const size_t size = size_t(end - begin);
  std::vector<std::pair<const char*, const char*>> tokens;
  std::vector<double> v;
  const char* resume = begin;  // windows never overlap
  for (int w = 0; w < kWindows; ++w) {
    const char* p = begin + size_t(double(size) * w / kWindows);
    if (p < resume) p = resume;
    if (w > 0 && p > begin && p[-1] != '\n') {  // start at a line's start
      const char* nl = static_cast<const char*>(std::memchr(p, '\n', end - p));
      if (!nl) break;
      p = nl + 1;
    }
    for (int taken = 0, lines = 0; taken < per_window && lines < 4 * per_window && p < end; ++lines) {
      const char* nl = static_cast<const char*>(std::memchr(p, '\n', end - p));
      const char* eol = nl ? nl : end;
      split_tokens(p, eol, tokens);
      p = nl ? nl + 1 : end;
      if (int(tokens.size()) != m.columns) continue;
      v.resize(tokens.size());
      bool ok = true;
      for (size_t k = 0; k < tokens.size() && ok; ++k) ok = parse_double(tokens[k].first, tokens[k].second, v[k]);
      if (!ok) continue;
      Eigen::Vector3d q(v[m.x], v[m.y], v[m.z]);
      if (!q.allFinite()) continue;
      if (skip_zero && q.isZero(0)) continue;
      if (T) q = (*T * q.homogeneous()).head<3>();
      out.push_back(q);
      ++taken;
    }
    resume = p;
  }
  return out;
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

  const Eigen::Index base = out.size();
  const bool want_colors = m.red >= 0, want_intensity = m.intensity >= 0, want_normals = m.nx >= 0;
  if (base > 0 && (want_colors != out.has_colors() || want_intensity != out.has_intensity() ||
                   want_normals != out.has_normals()))
    throw std::invalid_argument(opt.name + ": line " + std::to_string(opt.first_line) +
                                ": this scan's columns differ from the previous scan's");
  auto grow = [&](Eigen::Index rows) {
    out.positions.conservativeResize(rows, 3);
    if (want_colors) out.colors.conservativeResize(rows, 3);
    if (want_intensity) out.intensity.conservativeResize(rows);
    if (want_normals) out.normals.conservativeResize(rows, 3);
    for (const auto& [name, col] : m.labels) out.labels[name].conservativeResize(rows);
  };
  // Room for `rows` rows (realloc: large blocks grow by remapping, without a copy). Fresh output
  // pages: huge pages are asked for before the first touch (4 KiB faults dominate here).
  Eigen::Index capacity = base;
  auto reserve = [&](Eigen::Index rows) {
    if (rows <= capacity) return;
    grow(rows);
    capacity = rows;
    advise_huge_pages(out.positions.data(), sizeof(float) * out.positions.size());
    if (want_colors) advise_huge_pages(out.colors.data(), out.colors.size());
    if (want_intensity) advise_huge_pages(out.intensity.data(), sizeof(float) * out.intensity.size());
    if (want_normals) advise_huge_pages(out.normals.data(), sizeof(float) * out.normals.size());
  };

  // Each chunk of a batch is parsed into its own staging rows (reused, small enough to stay in
  // cache), counting its lines as it goes; once the batch is done, the rows before each chunk are
  // known and the staged rows are copied into place. The file is read once.
  const size_t batch = std::max<size_t>(kBatchFactor, kBatchFactor * tbb::this_task_arena::max_concurrency());
  size_t max_chunk_bytes = 0;
  for (size_t c = 0; c < chunks; ++c) max_chunk_bytes = std::max<size_t>(max_chunk_bytes, cuts[c + 1] - cuts[c]);
  // A data row has `columns` numbers, each of at least one byte and followed by a separator or newline.
  const size_t max_rows = (max_chunk_bytes + 1) / (2 * size_t(m.columns)) + 1;
  struct Staging {
    std::unique_ptr<float[]> P, I, N;
    std::unique_ptr<uint8_t[]> C;
    std::vector<std::unique_ptr<int32_t[]>> L;
  };
  std::vector<Staging> staging(std::min(batch, chunks));
  for (Staging& st : staging) {  // uninitialised: only the rows written are touched
    st.P.reset(new float[3 * max_rows]);
    if (want_colors) st.C.reset(new uint8_t[3 * max_rows]);
    if (want_intensity) st.I.reset(new float[max_rows]);
    if (want_normals) st.N.reset(new float[3 * max_rows]);
    for (size_t k = 0; k < m.labels.size(); ++k) st.L.emplace_back(new int32_t[max_rows]);
  }

  const Eigen::Matrix4d T = opt.transform;
  std::vector<ChunkState> state(chunks);

  // Lines of the plain shape take the fast path; reading up to 32 bytes ahead stays inside [begin, end).
  const char* plain_limit = end - begin > 64 ? end - 64 : begin;
  const bool plain_lines = !(opt.allow_count_lines && m.columns == 1);
  auto parse_chunk = [&](size_t c, Staging& st) {
    float* const P = st.P.get();  // locals: byte stores through C could otherwise alias them
    uint8_t* const C = st.C.get();
    float* const I = st.I.get();
    float* const N = st.N.get();
    int32_t* L[kMaxColumns];
    const size_t labels = st.L.size();
    for (size_t k = 0; k < labels; ++k) L[k] = st.L[k].get();
    ChunkState& s = state[c];
    const char* p = cuts[c];
    const char* chunk_end = cuts[c + 1];
    long long line = 0;  // in the chunk; s.lines when done
    Eigen::Index w = 0;
    double v[kMaxColumns];
    struct Done {  // the line count, however the chunk ends
      ChunkState& s;
      long long& line;
      ~Done() { s.lines = line; }
    } done{s, line};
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
      for (size_t k = 0; k < labels; ++k) {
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

  // In batches, so progress and cancel are handled on the calling thread.
  TextRowsResult result;
  long long lines_before = 0;  // in the range, before the current chunk
  const size_t total_bytes = std::max<size_t>(1, end - begin);
  for (size_t c0 = 0; c0 < chunks; c0 += batch) {
    const size_t c1 = std::min(chunks, c0 + batch);
    tbb::parallel_for(c0, c1, [&](size_t c) { parse_chunk(c, staging[c - c0]); });
    std::vector<Eigen::Index> row_of(c1 - c0);  // first output row of each chunk
    for (size_t c = c0; c < c1; ++c) {
      const ChunkState& s = state[c];
      if (s.error_line >= 0) {
        grow(base);
        throw std::invalid_argument(opt.name + ": line " +
                                    std::to_string(opt.first_line + lines_before + s.error_line) +
                                    ": " + s.error);
      }
      for (const CountLine& cl : s.counts)
        result.count_lines.push_back({opt.first_line + lines_before + cl.line, cl.declared,
                                      result.rows + cl.rows_before, result.kept + cl.kept_before});
      row_of[c - c0] = base + result.kept;
      lines_before += s.lines;
      result.rows += s.rows;
      result.dropped_nonfinite += s.dropped;
      result.no_return += s.no_return;
      result.kept += s.kept;
    }
    // Rows so far; after the first batch, room for the whole range at its density.
    Eigen::Index need = base + result.kept;
    if (c0 == 0 && c1 < chunks)
      need = std::max<Eigen::Index>(need, base + Eigen::Index(1.02 * double(result.kept) * double(end - begin) /
                                                              double(cuts[c1] - begin)) + 1024);
    reserve(need);
    float* const P = out.positions.data();
    uint8_t* const C = want_colors ? out.colors.data() : nullptr;
    float* const I = want_intensity ? out.intensity.data() : nullptr;
    float* const N = want_normals ? out.normals.data() : nullptr;
    std::vector<int32_t*> L;
    for (const auto& [name, col] : m.labels) L.push_back(out.labels[name].data());
    tbb::parallel_for(c0, c1, [&](size_t c) {
      const Staging& st = staging[c - c0];
      const Eigen::Index w = row_of[c - c0], k = state[c].kept;
      if (k == 0) return;
      std::memcpy(P + 3 * w, st.P.get(), sizeof(float) * 3 * k);
      if (C) std::memcpy(C + 3 * w, st.C.get(), 3 * k);
      if (I) std::memcpy(I + w, st.I.get(), sizeof(float) * k);
      if (N) std::memcpy(N + 3 * w, st.N.get(), sizeof(float) * 3 * k);
      for (size_t l = 0; l < L.size(); ++l) std::memcpy(L[l] + w, st.L[l].get(), sizeof(int32_t) * k);
    });
    if (opt.mapped_fd >= 0) release_pages(cuts[c0], cuts[c1]);
    const float done = float(cuts[c1] - begin) / float(total_bytes);
    try {
      report_progress(opt.progress, opt.progress_from + (opt.progress_to - opt.progress_from) * done);
    } catch (...) {
      grow(base);
      throw;
    }
  }
  grow(base + result.kept);
  return result;
}

}  // namespace rq::detail
