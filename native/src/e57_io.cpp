// E57 (ASTM E2807) reader and writer.
//
// Layout: 1024-byte pages, each 1020 logical bytes + a big-endian CRC-32C. "Physical" offsets
// count every byte of the file, "logical" ones skip the CRCs. A 48-byte header at physical 0
// points to the XML section (scans, poses, record prototypes); each scan's records are a binary
// section of data packets, each packet holding one bytestream per prototype field. Integer and
// ScaledInteger fields are bit-packed (LSB first, ceil(log2(max - min + 1)) bits), Floats are raw
// IEEE little-endian; a field's bytestream continues from packet to packet, so a record can
// straddle two packets and two pages.
//
// Reading: the packet headers are walked once (cheap: a few bytes per 64 KiB packet) to list,
// per field, where each run of its bytestream lies in the mapped file ("pieces", each inside one
// page). Record i of a field then starts at bit i * bits of that stream, so any block of records
// can be decoded independently: blocks are decoded in parallel straight into the output arrays.
// A first pass over the invalid-state field alone counts each block's kept points, so the
// output is allocated once at its exact size. Mapped pages are handed back to the kernel as the
// decode moves on (peak memory ~ the returned arrays).
#include "reliquary/e57_io.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

#include "detail/e57_xml.h"
#include "detail/huge_pages.h"
#include "detail/mapped_file.h"
#include "detail/scan_formats.h"

#if defined(__x86_64__)
#include <nmmintrin.h>
#endif

namespace rq {

// ---------------------------------------------------------------------------------------------
// CRC-32C

namespace {

struct CrcTable {
  uint32_t t[8][256];
  CrcTable() {
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
      t[0][i] = c;
    }
    for (uint32_t i = 0; i < 256; ++i)
      for (int s = 1; s < 8; ++s) t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xff];
  }
};

uint32_t crc_software(const uint8_t* p, size_t n, uint32_t crc) {
  static const CrcTable table;
  const auto& t = table.t;
  crc = ~crc;
  while (n >= 8) {
    uint64_t w;
    std::memcpy(&w, p, 8);
    w ^= crc;
    crc = t[7][w & 0xff] ^ t[6][(w >> 8) & 0xff] ^ t[5][(w >> 16) & 0xff] ^ t[4][(w >> 24) & 0xff] ^
          t[3][(w >> 32) & 0xff] ^ t[2][(w >> 40) & 0xff] ^ t[1][(w >> 48) & 0xff] ^ t[0][w >> 56];
    p += 8;
    n -= 8;
  }
  while (n--) crc = (crc >> 8) ^ t[0][(crc ^ *p++) & 0xff];
  return ~crc;
}

#if defined(__x86_64__)
__attribute__((target("sse4.2"))) uint32_t crc_hardware(const uint8_t* p, size_t n, uint32_t crc) {
  uint64_t c = ~crc;
  while (n >= 8) {
    uint64_t w;
    std::memcpy(&w, p, 8);
    c = _mm_crc32_u64(c, w);
    p += 8;
    n -= 8;
  }
  uint32_t c32 = uint32_t(c);
  while (n--) c32 = _mm_crc32_u8(c32, *p++);
  return ~c32;
}
#endif

}  // namespace

uint32_t crc32c(const void* data, size_t size, uint32_t crc) {
  const auto* p = static_cast<const uint8_t*>(data);
#if defined(__x86_64__)
  static const bool hardware = __builtin_cpu_supports("sse4.2");
  if (hardware) return crc_hardware(p, size, crc);
#endif
  return crc_software(p, size, crc);
}

namespace detail {
namespace {

constexpr uint64_t kPage = 1024, kLogicalPage = 1020;
constexpr int64_t kBlock = 8192;          // records decoded per task
constexpr int64_t kBlocksPerWave = 64;    // tasks between progress reports / page releases

template <class T>
T load_le(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

std::string hex32(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08x", v);
  return b;
}

// The file as pages: logical <-> physical offsets, bounds-checked reads, CRC checks.
struct PagedFile {
  const uint8_t* data;
  uint64_t size;
  const std::string& name;
  int fd;

  uint64_t pages() const { return size / kPage; }
  uint64_t logical_size() const { return pages() * kLogicalPage; }
  static uint64_t physical(uint64_t logical) { return logical / kLogicalPage * kPage + logical % kLogicalPage; }
  uint64_t logical(uint64_t phys, const std::string& what) const {
    if (phys >= size || phys % kPage >= kLogicalPage)
      throw std::invalid_argument(name + ": " + what + " at byte " + std::to_string(phys) +
                                  (phys >= size ? " lies past the end of the file (" + std::to_string(size) + " bytes)"
                                                : " points into a page's checksum"));
    return phys / kPage * kLogicalPage + phys % kPage;
  }
  // Copies n logical bytes from `logical` (across pages).
  void read(uint64_t logical, void* dst, uint64_t n, const std::string& what) const {
    if (logical > logical_size() || n > logical_size() - logical)
      throw std::invalid_argument(name + ": " + what + ": " + std::to_string(n) + " bytes at logical offset " +
                                  std::to_string(logical) + " run past the end of the file");
    auto* out = static_cast<uint8_t*>(dst);
    while (n > 0) {
      const uint64_t in_page = logical % kLogicalPage;
      const uint64_t take = std::min(n, kLogicalPage - in_page);
      std::memcpy(out, data + physical(logical), take);
      out += take;
      logical += take;
      n -= take;
    }
  }
  // Checks the CRC of pages [first, end), in parallel waves; releases them when mapped.
  void check_pages(uint64_t first, uint64_t end, const ProgressCallback& progress, float p0, float p1,
                   bool release = true) const {
    const uint64_t wave = 8192;  // 8 MiB
    for (uint64_t w0 = first; w0 < end; w0 += wave) {
      const uint64_t w1 = std::min(end, w0 + wave);
      std::atomic<uint64_t> bad{~uint64_t(0)};
      tbb::parallel_for(tbb::blocked_range<uint64_t>(w0, w1, 256), [&](const tbb::blocked_range<uint64_t>& r) {
        for (uint64_t pg = r.begin(); pg < r.end(); ++pg) {
          const uint8_t* p = data + pg * kPage;
          const uint32_t stored = uint32_t(p[1020]) << 24 | uint32_t(p[1021]) << 16 | uint32_t(p[1022]) << 8 | p[1023];
          if (crc32c(p, kLogicalPage) != stored) {
            uint64_t cur = bad.load();
            while (pg < cur && !bad.compare_exchange_weak(cur, pg)) {}
          }
        }
      });
      if (bad.load() != ~uint64_t(0)) {
        const uint64_t pg = bad.load();
        const uint8_t* p = data + pg * kPage;
        const uint32_t stored = uint32_t(p[1020]) << 24 | uint32_t(p[1021]) << 16 | uint32_t(p[1022]) << 8 | p[1023];
        throw std::invalid_argument(name + ": page " + std::to_string(pg) + " (bytes " + std::to_string(pg * kPage) +
                                    "-" + std::to_string(pg * kPage + kPage - 1) + "): CRC-32C mismatch (stored " +
                                    hex32(stored) + ", computed " + hex32(crc32c(p, kLogicalPage)) +
                                    "): the file is damaged");
      }
      if (fd >= 0 && release) release_pages(reinterpret_cast<const char*>(data + w0 * kPage), reinterpret_cast<const char*>(data + w1 * kPage));
      report_progress(progress, p0 + (p1 - p0) * float(w1 - first) / float(std::max<uint64_t>(1, end - first)));
    }
  }
};

E57Info read_info(const PagedFile& f) {
  E57Info info;
  if (f.size < 48) throw std::invalid_argument(f.name + ": not an E57 file (" + std::to_string(f.size) + " bytes, shorter than the 48-byte header)");
  if (std::memcmp(f.data, "ASTM-E57", 8) != 0) throw std::invalid_argument(f.name + ": not an E57 file (no 'ASTM-E57' signature at byte 0)");
  info.version_major = load_le<uint32_t>(f.data + 8);
  info.version_minor = load_le<uint32_t>(f.data + 12);
  info.physical_length = load_le<uint64_t>(f.data + 16);
  info.xml_offset = load_le<uint64_t>(f.data + 24);
  info.xml_length = load_le<uint64_t>(f.data + 32);
  info.page_size = load_le<uint64_t>(f.data + 40);
  if (info.version_major != 1)
    throw std::invalid_argument(f.name + ": header: E57 version " + std::to_string(info.version_major) + "." +
                                std::to_string(info.version_minor) + " (expected 1.x)");
  if (info.page_size != kPage)
    throw std::invalid_argument(f.name + ": header: page size " + std::to_string(info.page_size) + " (expected 1024)");
  if (info.physical_length != f.size)
    throw std::invalid_argument(f.name + ": header declares " + std::to_string(info.physical_length) +
                                " bytes but the file has " + std::to_string(f.size) +
                                (info.physical_length > f.size ? " (truncated?)" : ""));
  if (f.size % kPage != 0)
    throw std::invalid_argument(f.name + ": file length " + std::to_string(f.size) + " is not a whole number of 1024-byte pages");
  const uint64_t xml_logical = f.logical(info.xml_offset, "XML section");
  if (info.xml_length > f.logical_size() - xml_logical)
    throw std::invalid_argument(f.name + ": header: XML section of " + std::to_string(info.xml_length) +
                                " bytes at byte " + std::to_string(info.xml_offset) + " runs past the end of the file");
  f.check_pages(0, 1, {}, 0, 0);
  const uint64_t first_page = info.xml_offset / kPage;
  const uint64_t end_page = info.xml_length ? PagedFile::physical(xml_logical + info.xml_length - 1) / kPage + 1 : first_page;
  f.check_pages(first_page, end_page, {}, 0, 0);
  std::string xml(info.xml_length, '\0');
  f.read(xml_logical, xml.data(), info.xml_length, "XML section");
  parse_e57_xml(xml.data(), xml.size(), f.name, info);
  return info;
}

// --- decoding -------------------------------------------------------------------------------

enum Role { kNone, kX, kY, kZ, kRange, kAzimuth, kElevation, kInvalid, kIntensity, kRed, kGreen, kBlue,
            kRow, kColumn, kNx, kNy, kNz, kRoles };

Role role_of(const std::string& n, const std::string& coordinates) {
  if (coordinates == "cartesian") {
    if (n == "cartesianX") return kX;
    if (n == "cartesianY") return kY;
    if (n == "cartesianZ") return kZ;
    if (n == "cartesianInvalidState") return kInvalid;
  } else if (coordinates == "spherical") {
    if (n == "sphericalRange") return kRange;
    if (n == "sphericalAzimuth") return kAzimuth;
    if (n == "sphericalElevation") return kElevation;
    if (n == "sphericalInvalidState") return kInvalid;
  }
  if (n == "intensity") return kIntensity;
  if (n == "colorRed") return kRed;
  if (n == "colorGreen") return kGreen;
  if (n == "colorBlue") return kBlue;
  if (n == "rowIndex") return kRow;
  if (n == "columnIndex") return kColumn;
  if (n == "nor:normalX") return kNx;
  if (n == "nor:normalY") return kNy;
  if (n == "nor:normalZ") return kNz;
  return kNone;
}

// A run of one field's bytestream, inside one page of the mapped file.
struct Piece {
  uint64_t pos;  // byte position in the field's whole bytestream
  const uint8_t* data;
  uint32_t len;
};

struct Stream {
  std::vector<Piece> pieces;
  uint64_t bytes = 0;
  // Appends the logical range [logical, logical + n) split at page ends.
  void add(const PagedFile& f, uint64_t logical, uint64_t n) {
    while (n > 0) {
      const uint64_t take = std::min(n, kLogicalPage - logical % kLogicalPage);
      pieces.push_back({bytes, f.data + PagedFile::physical(logical), uint32_t(take)});
      bytes += take;
      logical += take;
      n -= take;
    }
  }
  // Physical address of byte `pos` of the stream (or nullptr past the end).
  const uint8_t* address(uint64_t pos) const {
    auto it = std::upper_bound(pieces.begin(), pieces.end(), pos, [](uint64_t p, const Piece& x) { return p < x.pos; });
    if (it == pieces.begin()) return nullptr;
    --it;
    return pos < it->pos + it->len ? it->data + (pos - it->pos) : nullptr;
  }
};

// Reads fixed-width values from a stream, LSB first, across pieces.
class BitReader {
 public:
  BitReader(const Stream& s, uint64_t bit, const std::string& what) : what_(what) {
    const uint64_t byte = bit / 8;
    auto it = std::upper_bound(s.pieces.begin(), s.pieces.end(), byte, [](uint64_t p, const Piece& x) { return p < x.pos; });
    if (it == s.pieces.begin() || byte >= s.bytes) throw std::invalid_argument(what_ + ": data ends early");
    --it;
    piece_ = &*it;
    end_piece_ = s.pieces.data() + s.pieces.size();
    cur_ = it->data + (byte - it->pos);
    end_ = it->data + it->len;
    refill();
    const int skip = int(bit % 8);
    acc_ >>= skip;
    n_ -= skip;
  }
  uint64_t get(int w) {
    if (n_ < w) {
      refill();
      if (n_ < w) throw std::invalid_argument(what_ + ": data ends early");
    }
    const uint64_t v = w == 64 ? uint64_t(acc_) : uint64_t(acc_) & ((uint64_t(1) << w) - 1);
    acc_ >>= w;
    n_ -= w;
    return v;
  }

 private:
  void refill() {
    while (n_ <= 64) {
      if (end_ - cur_ >= 8) {
        acc_ |= static_cast<unsigned __int128>(load_le<uint64_t>(cur_)) << n_;
        cur_ += 8;
        n_ += 64;
      } else if (cur_ < end_) {
        acc_ |= static_cast<unsigned __int128>(*cur_++) << n_;
        n_ += 8;
      } else if (piece_ + 1 < end_piece_) {
        ++piece_;
        cur_ = piece_->data;
        end_ = cur_ + piece_->len;
      } else {
        break;
      }
    }
  }
  const std::string& what_;
  const Piece* piece_ = nullptr;
  const Piece* end_piece_ = nullptr;
  const uint8_t* cur_ = nullptr;
  const uint8_t* end_ = nullptr;
  unsigned __int128 acc_ = 0;
  int n_ = 0;
};

struct FieldPlan {
  const E57Field* field;
  Role role;
  std::string what;  // "file: scan 'x': field cartesianX"
  bool is_float() const { return field->type == "Float"; }
  // Decodes records [a, b) into out (as double).
  void decode(const Stream& s, int64_t a, int64_t b, double* out) const {
    const E57Field& f = *field;
    if (f.bits == 0) {
      const double v = f.type == "ScaledInteger" ? double(f.minimum) * f.scale + f.offset : double(f.minimum);
      std::fill(out, out + (b - a), v);
      return;
    }
    BitReader r(s, uint64_t(a) * uint64_t(f.bits), what);
    const int w = f.bits;
    if (f.type == "Float") {
      if (w == 32)
        for (int64_t i = a; i < b; ++i) {
          const uint32_t u = uint32_t(r.get(32));
          float x;
          std::memcpy(&x, &u, 4);
          out[i - a] = x;
        }
      else
        for (int64_t i = a; i < b; ++i) {
          const uint64_t u = r.get(64);
          double x;
          std::memcpy(&x, &u, 8);
          out[i - a] = x;
        }
    } else {
      const uint64_t m = uint64_t(f.minimum);
      if (f.type == "ScaledInteger")
        for (int64_t i = a; i < b; ++i) out[i - a] = double(int64_t(r.get(w) + m)) * f.scale + f.offset;
      else
        for (int64_t i = a; i < b; ++i) out[i - a] = double(int64_t(r.get(w) + m));
    }
  }
};

struct ScanPlan {
  int index = 0;       // in the file
  int output = 0;      // station index in the cloud
  const E57Scan* scan = nullptr;
  std::string label;
  std::vector<FieldPlan> fields;    // every prototype field, in bytestream order
  std::vector<Stream> streams;      // one per field
  int role[kRoles];                 // field index of each role, -1 when absent
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  uint64_t first_page = 0, end_page = 0;  // the pages of its binary section
  std::vector<int64_t> kept_before;       // per block: kept points before it (in the output)
  int64_t kept = 0;
  double intensity_lo = 0, intensity_hi = 0;
  double color_lo[3] = {0, 0, 0}, color_hi[3] = {255, 255, 255};
  int64_t blocks() const { return (scan->records + kBlock - 1) / kBlock; }
};

// Walks a scan's binary section: its header, then the packets until every stream holds its records.
void plan_section(const PagedFile& f, ScanPlan& p) {
  const E57Scan& s = *p.scan;
  const std::string where = "scan '" + p.label + "': compressed-vector section";
  const uint64_t start = f.logical(s.file_offset, where);
  uint8_t h[32];
  f.read(start, h, 32, where + " header");
  if (h[0] != 1)
    throw std::invalid_argument(f.name + ": " + where + " header at byte " + std::to_string(s.file_offset) +
                                ": section id " + std::to_string(h[0]) + " (expected 1, a compressed vector)");
  const uint64_t length = load_le<uint64_t>(h + 8);
  const uint64_t data_phys = load_le<uint64_t>(h + 16);
  if (length < 32 || length > f.logical_size() - start)
    throw std::invalid_argument(f.name + ": " + where + " header at byte " + std::to_string(s.file_offset) +
                                ": section length " + std::to_string(length) + " does not fit in the file");
  const uint64_t end = start + length;
  p.first_page = s.file_offset / kPage;
  p.end_page = PagedFile::physical(end - 1) / kPage + 1;
  if (s.records == 0) return;  // an empty scan: a valid header is all there is to check
  // A declared record count the section cannot hold is refused before anything is allocated.
  for (const auto& fp : p.fields) {
    const long double need_bits = (long double)s.records * fp.field->bits;
    if (need_bits > (long double)length * 8)
      throw std::invalid_argument(f.name + ": scan '" + p.label + "' declares " + std::to_string(s.records) +
                                  " records, but its section of " + std::to_string(length) +
                                  " bytes cannot hold them (field " + fp.field->name + " alone needs " +
                                  std::to_string(uint64_t(need_bits / 8)) + " bytes)");
  }
  if ((long double)s.records > (long double)length * 8)
    throw std::invalid_argument(f.name + ": scan '" + p.label + "' declares " + std::to_string(s.records) +
                                " records, more than its section of " + std::to_string(length) + " bytes can hold");
  uint64_t at = f.logical(data_phys, where + " data");
  if (at < start + 32 || at > end)
    throw std::invalid_argument(f.name + ": " + where + " header at byte " + std::to_string(s.file_offset) +
                                ": data offset " + std::to_string(data_phys) + " lies outside the section");
  const size_t nf = p.fields.size();
  std::vector<uint64_t> need(nf);
  for (size_t k = 0; k < nf; ++k) need[k] = (uint64_t(s.records) * uint64_t(p.fields[k].field->bits) + 7) / 8;
  p.streams.assign(nf, Stream{});
  auto done = [&] {
    for (size_t k = 0; k < nf; ++k)
      if (p.streams[k].bytes < need[k]) return false;
    return true;
  };
  std::vector<uint8_t> lengths;
  while (!done()) {
    if (at + 4 > end)
      throw std::invalid_argument(f.name + ": " + where + ": the packets end (at logical byte " + std::to_string(at) +
                                  ") before all " + std::to_string(s.records) + " records are stored");
    uint8_t ph[6];
    f.read(at, ph, 4, where + " packet header");
    const uint64_t plen = uint64_t(load_le<uint16_t>(ph + 2)) + 1;
    const std::string packet_at = where + ": packet at byte " + std::to_string(PagedFile::physical(at));
    if (at + plen > end)
      throw std::invalid_argument(f.name + ": " + packet_at + ": length " + std::to_string(plen) + " runs past the section end");
    if (ph[0] == 1) {
      if (plen < 6) throw std::invalid_argument(f.name + ": " + packet_at + ": data packet of " + std::to_string(plen) + " bytes");
      f.read(at, ph, 6, where + " packet header");
      const uint64_t count = load_le<uint16_t>(ph + 4);
      if (count != nf)
        throw std::invalid_argument(f.name + ": " + packet_at + ": " + std::to_string(count) +
                                    " bytestreams, but the prototype has " + std::to_string(nf) + " fields");
      if (6 + 2 * count > plen) throw std::invalid_argument(f.name + ": " + packet_at + ": header longer than the packet");
      lengths.resize(2 * count);
      f.read(at + 6, lengths.data(), 2 * count, where + " packet header");
      uint64_t pos = at + 6 + 2 * count;
      for (size_t k = 0; k < nf; ++k) {
        const uint64_t n = load_le<uint16_t>(lengths.data() + 2 * k);
        if (pos + n > at + plen)
          throw std::invalid_argument(f.name + ": " + packet_at + ": bytestream " + std::to_string(k) + " runs past the packet");
        p.streams[k].add(f, pos, n);
        pos += n;
      }
    } else if (ph[0] != 0 && ph[0] != 2) {
      throw std::invalid_argument(f.name + ": " + packet_at + ": unknown packet type " + std::to_string(ph[0]));
    }
    at += plen;
  }
}

void local_coordinates(const ScanPlan& p, const double* const* v, int64_t i, double& x, double& y, double& z) {
  if (p.role[kX] >= 0) {
    x = v[p.role[kX]][i], y = v[p.role[kY]][i], z = v[p.role[kZ]][i];
  } else {
    const double r = v[p.role[kRange]][i], az = v[p.role[kAzimuth]][i], el = v[p.role[kElevation]][i];
    x = r * std::cos(el) * std::cos(az);
    y = r * std::cos(el) * std::sin(az);
    z = r * std::sin(el);
  }
}

std::vector<size_t> select_scans(const E57Info& info, const std::vector<std::string>& wanted, const std::string& name) {
  std::vector<size_t> out;
  if (wanted.empty()) {
    for (size_t i = 0; i < info.scans.size(); ++i) out.push_back(i);
    return out;
  }
  for (const std::string& w : wanted) {
    bool found = false;
    for (size_t i = 0; i < info.scans.size(); ++i)
      if (info.scans[i].name == w) out.push_back(i), found = true;
    if (!found) {
      char* end = nullptr;
      const long long k = std::strtoll(w.c_str(), &end, 10);
      if (!w.empty() && *end == '\0' && k >= 0 && size_t(k) < info.scans.size()) {
        out.push_back(size_t(k));
        found = true;
      }
    }
    if (!found) {
      std::string names;
      for (size_t i = 0; i < info.scans.size() && i < 20; ++i)
        names += (i ? ", " : "") + std::to_string(i) + " '" + info.scans[i].name + "'";
      throw std::invalid_argument(name + ": no scan named or numbered '" + w + "' (the file has " +
                                  std::to_string(info.scans.size()) + " scans" + (names.empty() ? "" : ": " + names) + ")");
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

ReadResult read_e57(const char* bytes, size_t size, const std::string& name, const ReadOptions& o,
                    const ProgressCallback& progress) {
  PagedFile f{reinterpret_cast<const uint8_t*>(bytes), size, name, o.mapped_file_descriptor};
  const E57Info info = read_info(f);
  if (info.scans.empty())
    throw std::invalid_argument(name + ": no point clouds in this E57 file (0 data3D scans, " +
                                std::to_string(info.images.size()) + " images)");
  const std::vector<size_t> chosen = select_scans(info, o.scans, name);

  // Plan every chosen scan: fields, roles, pose, packet layout.
  std::vector<ScanPlan> plans(chosen.size());
  long double total_records = 0;
  for (size_t c = 0; c < chosen.size(); ++c) {
    ScanPlan& p = plans[c];
    p.index = int(chosen[c]);
    p.output = int(c);
    p.scan = &info.scans[chosen[c]];
    p.label = p.scan->name.empty() ? "#" + std::to_string(p.index) : p.scan->name;
    std::fill(p.role, p.role + kRoles, -1);
    for (const E57Field& fld : p.scan->fields) {
      FieldPlan fp{&fld, role_of(fld.name, p.scan->coordinates), name + ": scan '" + p.label + "': field " + fld.name};
      if (fp.role != kNone && p.role[fp.role] < 0) p.role[fp.role] = int(p.fields.size());
      p.fields.push_back(std::move(fp));
    }
    if (p.scan->records > 0 && p.scan->coordinates.empty())
      throw std::invalid_argument(name + ": scan '" + p.label +
                                  "' has neither cartesianX/Y/Z nor sphericalRange/Azimuth/Elevation fields");
    p.R = p.scan->pose.topLeftCorner<3, 3>();
    p.t = p.scan->pose.topRightCorner<3, 1>();
    // Intensity and colour ranges: the declared limits, else the field's own range.
    if (p.role[kIntensity] >= 0) {
      const E57Field& fi = *p.fields[p.role[kIntensity]].field;
      if (p.scan->has_intensity_limits) {
        p.intensity_lo = p.scan->intensity_minimum, p.intensity_hi = p.scan->intensity_maximum;
      } else if (fi.type == "Float") {
        p.intensity_lo = fi.has_limits ? fi.float_minimum : 0, p.intensity_hi = fi.has_limits ? fi.float_maximum : 0;
      } else {
        const double s = fi.type == "ScaledInteger" ? fi.scale : 1.0, off = fi.type == "ScaledInteger" ? fi.offset : 0.0;
        p.intensity_lo = double(fi.minimum) * s + off, p.intensity_hi = double(fi.maximum) * s + off;
        if (p.intensity_lo > p.intensity_hi) std::swap(p.intensity_lo, p.intensity_hi);
      }
    }
    for (int c3 = 0; c3 < 3; ++c3) {
      const int k = p.role[kRed + c3];
      if (k < 0) continue;
      const E57Field& fc = *p.fields[k].field;
      if (p.scan->has_color_limits) {
        p.color_lo[c3] = p.scan->color_minimum[c3], p.color_hi[c3] = p.scan->color_maximum[c3];
      } else if (fc.type == "Float") {
        p.color_lo[c3] = fc.has_limits ? fc.float_minimum : 0, p.color_hi[c3] = fc.has_limits ? fc.float_maximum : 1;
      } else {
        p.color_lo[c3] = double(fc.minimum), p.color_hi[c3] = double(fc.maximum);
      }
    }
    // Zero-record scans written with fileOffset 0 (old writers) have no section to check.
    if (p.scan->records > 0 || p.scan->file_offset != 0) plan_section(f, p);
    total_records += p.scan->records;
  }
  (void)total_records;

  const bool mapped = o.mapped_file_descriptor >= 0;
  const long double all = std::max<long double>(1, total_records);
  long double done_records = 0;
  // Progress: pass 1 (CRCs, kept counts) fills [0, 0.25], pass 2 (decoding) [0.25, 1].
  int pass = 1;
  auto scan_progress = [&](const ScanPlan& p, float fraction) {
    const float f = float((done_records + p.scan->records * (long double)fraction) / all);
    return pass == 1 ? 0.25f * f : 0.25f + 0.75f * f;
  };

  bool any_color = false, any_intensity = false, any_normals = false, any_row = false, any_column = false;
  for (const ScanPlan& p : plans) {
    any_color |= p.role[kRed] >= 0 && p.role[kGreen] >= 0 && p.role[kBlue] >= 0;
    any_intensity |= p.role[kIntensity] >= 0;
    any_normals |= p.role[kNx] >= 0 && p.role[kNy] >= 0 && p.role[kNz] >= 0;
    any_row |= p.role[kRow] >= 0;
    any_column |= p.role[kColumn] >= 0;
  }
  // Memory: the output arrays are written in file order while the decode hands back the mapped
  // pages behind it, so resident = (file not yet decoded) + (arrays written) <= max(file, arrays).
  // When the sections are no larger than the arrays, the CRC pass leaves its pages mapped (no
  // second page fault per page); otherwise it hands them back as it goes.
  long double section_bytes = 0;
  for (const ScanPlan& p : plans) section_bytes += (long double)(p.end_page - p.first_page) * kPage;
  const long double point_bytes = 12 + 4 + (any_color ? 3 : 0) + (any_intensity ? 4 : 0) + (any_normals ? 12 : 0) +
                                  (any_row ? 4 : 0) + (any_column ? 4 : 0);
  const bool keep_mapped = section_bytes <= total_records * point_bytes;

  // Pass 1: CRC of each section's pages, and the kept points per block (invalid states dropped).
  ReadResult result;
  result.report.format = "e57";
  result.report.scans = plans.size();
  int64_t total_kept = 0;
  for (ScanPlan& p : plans) {
    const int64_t n = p.scan->records, nb = p.blocks();
    p.kept_before.assign(size_t(nb) + 1, 0);
    if (n == 0) continue;
    f.check_pages(p.first_page, p.end_page, progress, scan_progress(p, 0), scan_progress(p, 0.6f), !keep_mapped);
    std::vector<int64_t> kept(size_t(nb), 0);
    if (p.role[kInvalid] >= 0) {
      const FieldPlan& fp = p.fields[p.role[kInvalid]];
      const Stream& st = p.streams[p.role[kInvalid]];
      for (int64_t w0 = 0; w0 < nb; w0 += kBlocksPerWave) {
        const int64_t w1 = std::min(nb, w0 + kBlocksPerWave);
        tbb::parallel_for(w0, w1, [&](int64_t b) {
          const int64_t a = b * kBlock, e = std::min(n, a + kBlock);
          std::vector<double> v(size_t(e - a));
          fp.decode(st, a, e, v.data());
          kept[b] = std::count(v.begin(), v.end(), 0.0);
        });
        report_progress(progress, scan_progress(p, 0.6f + 0.4f * float(w1) / float(nb)));
      }
      if (mapped && !keep_mapped)
        release_pages(reinterpret_cast<const char*>(f.data + p.first_page * kPage), reinterpret_cast<const char*>(f.data + p.end_page * kPage));
    } else {
      for (int64_t b = 0; b < nb; ++b) kept[b] = std::min(n, (b + 1) * kBlock) - b * kBlock;
    }
    for (int64_t b = 0; b < nb; ++b) p.kept_before[b + 1] = p.kept_before[b] + kept[b];
    p.kept = p.kept_before[nb];
    result.report.no_return += size_t(n - p.kept);
    total_kept += p.kept;
    done_records += n;
  }

  // The offset: the readers' common rule (detail/global_offset.h) over the first points of every
  // scan in world coordinates (after its pose), so one bad point cannot decide it.
  PointCloud& cloud = result.cloud;
  std::vector<Eigen::Vector3d> samples;
  for (const ScanPlan& p : plans) {
    const int64_t m = std::min<int64_t>(p.scan->records, std::max<int64_t>(1, kOffsetSamples / int64_t(plans.size())));
    if (m <= 0) continue;
    std::vector<std::vector<double>> vals(p.fields.size(), std::vector<double>(size_t(m), 0.0));
    std::vector<const double*> ptr(p.fields.size());
    for (size_t k = 0; k < p.fields.size(); ++k) {
      const Role r = p.fields[k].role;
      if (r == kX || r == kY || r == kZ || r == kRange || r == kAzimuth || r == kElevation)
        p.fields[k].decode(p.streams[k], 0, m, vals[k].data());
      ptr[k] = vals[k].data();
    }
    for (int64_t i = 0; i < m; ++i) {
      double x, y, z;
      local_coordinates(p, ptr.data(), i, x, y, z);
      samples.push_back(p.R * Eigen::Vector3d(x, y, z) + p.t);
    }
  }
  cloud.offset = choose_offset(samples, o);

  // Allocate the output once, at its exact size.
  cloud.positions.resize(total_kept, 3);
  cloud.station.resize(total_kept);
  // Not initialised here: every element is written in pass 2, in order (so pages are touched
  // as the decode moves on; a scan without an attribute writes its default).
  if (any_color) cloud.colors.resize(total_kept, 3);
  if (any_intensity) cloud.intensity.resize(total_kept);
  if (any_normals) cloud.normals.resize(total_kept, 3);
  int32_t* row_out = nullptr;
  int32_t* column_out = nullptr;
  if (any_row) row_out = (cloud.labels["row"] = VecXi(total_kept)).data();
  if (any_column) column_out = (cloud.labels["column"] = VecXi(total_kept)).data();
  // First-touch faults of fresh arrays dominate on VMs: huge pages before the first write.
  advise_huge_pages(cloud.positions.data(), size_t(total_kept) * 12);
  advise_huge_pages(cloud.station.data(), size_t(total_kept) * 4);
  if (any_color) advise_huge_pages(cloud.colors.data(), size_t(total_kept) * 3);
  if (any_intensity) advise_huge_pages(cloud.intensity.data(), size_t(total_kept) * 4);
  if (any_normals) advise_huge_pages(cloud.normals.data(), size_t(total_kept) * 12);
  if (row_out) advise_huge_pages(row_out, size_t(total_kept) * 4);
  if (column_out) advise_huge_pages(column_out, size_t(total_kept) * 4);

  // Pass 2: decode blocks in parallel straight into the arrays.
  done_records = 0;
  pass = 2;
  int64_t scan_base = 0;
  std::atomic<int64_t> nonfinite{0};
  std::vector<std::pair<int64_t, int64_t>> holes;  // (output end of block's points, count missing)
  std::mutex holes_mutex;
  for (ScanPlan& p : plans) {
    Station st;
    st.name = p.scan->name;
    st.guid = p.scan->guid;
    st.transform = p.scan->pose;
    st.position = p.t;
    st.has_position = p.scan->has_pose;
    cloud.stations.push_back(st);
    const int64_t n = p.scan->records, nb = p.blocks();
    if (n == 0) continue;
    const Eigen::Vector3d shift = p.t - cloud.offset;
    const bool has_color = p.role[kRed] >= 0 && p.role[kGreen] >= 0 && p.role[kBlue] >= 0;
    const bool has_normals = p.role[kNx] >= 0 && p.role[kNy] >= 0 && p.role[kNz] >= 0;
    const double ilo = p.intensity_lo, ispan = p.intensity_hi - p.intensity_lo;
    // Fields to decode: those with a role.
    std::vector<int> used;
    for (size_t k = 0; k < p.fields.size(); ++k)
      if (p.fields[k].role != kNone && (p.fields[k].role != kNx || has_normals) &&
          (p.fields[k].role != kNy || has_normals) && (p.fields[k].role != kNz || has_normals))
        used.push_back(int(k));
    size_t released_to = 0;
    const uint8_t* section_begin = f.data + p.first_page * kPage;
    for (int64_t w0 = 0; w0 < nb; w0 += kBlocksPerWave) {
      const int64_t w1 = std::min(nb, w0 + kBlocksPerWave);
      tbb::parallel_for(w0, w1, [&](int64_t b) {
        const int64_t a = b * kBlock, e = std::min(n, a + kBlock), m = e - a;
        std::unique_ptr<double[]> buf(new double[size_t(m) * used.size()]);  // uninitialised
        std::vector<const double*> v(p.fields.size(), nullptr);
        for (size_t u = 0; u < used.size(); ++u) {
          const int k = used[u];
          double* out = buf.get() + u * size_t(m);
          p.fields[k].decode(p.streams[k], a, e, out);
          v[k] = out;
        }
        int64_t o_at = scan_base + p.kept_before[b];
        const int64_t o_end = scan_base + p.kept_before[b + 1];
        const double* inv = p.role[kInvalid] >= 0 ? v[p.role[kInvalid]] : nullptr;
        int64_t bad = 0;
        for (int64_t i = 0; i < m; ++i) {
          if (inv && inv[i] != 0.0) continue;
          double x, y, z;
          local_coordinates(p, v.data(), i, x, y, z);
          const Eigen::Vector3d w = p.R * Eigen::Vector3d(x, y, z) + shift;
          if (!w.allFinite()) {
            ++bad;
            continue;
          }
          cloud.positions.row(o_at) = w.cast<float>().transpose();
          cloud.station[o_at] = p.output;
          if (p.role[kIntensity] >= 0) {
            const double val = v[p.role[kIntensity]][i];
            cloud.intensity[o_at] = float(ispan > 0 ? (val - ilo) / ispan : val);
          } else if (any_intensity) {
            cloud.intensity[o_at] = 0.f;
          }
          if (has_color) {
            for (int c3 = 0; c3 < 3; ++c3) {
              const double span = p.color_hi[c3] - p.color_lo[c3];
              const double val = v[p.role[kRed + c3]][i];
              const double u = std::clamp(span > 0 ? (val - p.color_lo[c3]) / span * 255.0 : val, 0.0, 255.0);
              cloud.colors(o_at, c3) = uint8_t(u + 0.5);  // u >= 0: rounds half up
            }
          } else if (any_color) {
            cloud.colors.row(o_at).setZero();
          }
          if (has_normals) {
            const Eigen::Vector3d nrm = p.R * Eigen::Vector3d(v[p.role[kNx]][i], v[p.role[kNy]][i], v[p.role[kNz]][i]);
            cloud.normals.row(o_at) = nrm.cast<float>().transpose();
          } else if (any_normals) {
            cloud.normals.row(o_at).setZero();
          }
          if (row_out) row_out[o_at] = p.role[kRow] >= 0 ? int32_t(v[p.role[kRow]][i]) : -1;
          if (column_out) column_out[o_at] = p.role[kColumn] >= 0 ? int32_t(v[p.role[kColumn]][i]) : -1;
          ++o_at;
        }
        if (bad) {
          nonfinite += bad;
          std::lock_guard<std::mutex> lock(holes_mutex);
          holes.push_back({o_end, bad});
        }
      });
      // Hand back the pages every stream has moved past.
      if (mapped && w1 < nb) {
        const uint8_t* low = nullptr;
        for (size_t k = 0; k < p.fields.size(); ++k) {
          if (p.fields[k].field->bits == 0) continue;
          const uint8_t* at = p.streams[k].address(uint64_t(w1 * kBlock) * uint64_t(p.fields[k].field->bits) / 8);
          if (at && (!low || at < low)) low = at;
        }
        if (low && size_t(low - section_begin) > released_to) {
          release_pages(reinterpret_cast<const char*>(section_begin + released_to), reinterpret_cast<const char*>(low));
          released_to = size_t(low - section_begin);
        }
      }
      report_progress(progress, scan_progress(p, float(w1) / float(nb)));
    }
    if (mapped) release_pages(reinterpret_cast<const char*>(f.data + p.first_page * kPage), reinterpret_cast<const char*>(f.data + p.end_page * kPage));
    scan_base += p.kept;
    done_records += n;
  }

  // Rare: points with NaN/inf coordinates left gaps at the ends of their blocks; close them.
  if (!holes.empty()) {
    std::sort(holes.begin(), holes.end());
    std::vector<char> keep(size_t(total_kept), 1);
    for (auto [end, count] : holes)
      for (int64_t i = end - count; i < end; ++i) keep[size_t(i)] = 0;
    int64_t to = 0;
    for (int64_t i = 0; i < total_kept; ++i) {
      if (!keep[size_t(i)]) continue;
      if (to != i) {
        cloud.positions.row(to) = cloud.positions.row(i);
        cloud.station[to] = cloud.station[i];
        if (any_color) cloud.colors.row(to) = cloud.colors.row(i);
        if (any_intensity) cloud.intensity[to] = cloud.intensity[i];
        if (any_normals) cloud.normals.row(to) = cloud.normals.row(i);
        for (auto& [k, lab] : cloud.labels) lab[to] = lab[i];
      }
      ++to;
    }
    cloud.positions.conservativeResize(to, 3);
    cloud.station.conservativeResize(to);
    if (any_color) cloud.colors.conservativeResize(to, 3);
    if (any_intensity) cloud.intensity.conservativeResize(to);
    if (any_normals) cloud.normals.conservativeResize(to, 3);
    for (auto& [k, lab] : cloud.labels) lab.conservativeResize(to);
    result.report.dropped_nonfinite = size_t(nonfinite.load());
  }
  // The fields read into the cloud are what info reports as read.
  return result;
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// info

E57Info e57_info_from_memory(const char* data, size_t size, const std::string& name) {
  detail::PagedFile f{reinterpret_cast<const uint8_t*>(data), size, name, -1};
  E57Info info = detail::read_info(f);
  for (E57Scan& s : info.scans) {
    bool cart = s.coordinates == "cartesian", sph = s.coordinates == "spherical";
    bool has[detail::kRoles] = {};
    for (const E57Field& fld : s.fields) has[detail::role_of(fld.name, s.coordinates)] = true;
    for (E57Field& fld : s.fields) {
      const auto r = detail::role_of(fld.name, s.coordinates);
      fld.read = r != detail::kNone && (cart || sph);
      if ((r == detail::kNx || r == detail::kNy || r == detail::kNz) && !(has[detail::kNx] && has[detail::kNy] && has[detail::kNz])) fld.read = false;
      if ((r == detail::kRed || r == detail::kGreen || r == detail::kBlue) && !(has[detail::kRed] && has[detail::kGreen] && has[detail::kBlue])) fld.read = false;
    }
  }
  return info;
}

E57Info e57_info(const std::string& path) {
  // Mapped, but only the header's and the XML's pages are touched (instant on a 10 GB file).
  detail::MappedFile file(path, /*whole=*/false);
  return e57_info_from_memory(file.data(), file.size(), path);
}

// ---------------------------------------------------------------------------------------------
// writer

namespace {

constexpr uint64_t kPage = 1024, kLogicalPage = 1020;

// Writes logical bytes as CRC-checked pages.
class PagedWriter {
 public:
  PagedWriter(FILE* f, const std::string& path) : f_(f), path_(path), page_(kPage, 0) {}
  static uint64_t physical_of(uint64_t logical) { return logical / kLogicalPage * kPage + logical % kLogicalPage; }
  uint64_t logical() const { return pages_ * kLogicalPage + fill_; }
  uint64_t physical() const { return pages_ * kPage + fill_; }
  void write(const void* data, size_t n) {
    const auto* p = static_cast<const uint8_t*>(data);
    while (n > 0) {
      const size_t take = std::min<size_t>(n, kLogicalPage - fill_);
      std::memcpy(page_.data() + fill_, p, take);
      fill_ += take;
      p += take;
      n -= take;
      if (fill_ == kLogicalPage) flush();
    }
  }
  void zeros(size_t n) {
    static const uint8_t z[64] = {};
    while (n > 0) {
      const size_t take = std::min<size_t>(n, sizeof z);
      write(z, take);
      n -= take;
    }
  }
  void align(size_t a) { zeros((a - logical() % a) % a); }
  void finish() {
    if (fill_ > 0) zeros(kLogicalPage - fill_);
  }
  uint64_t pages() const { return pages_; }
  // Rewrites page 0 with `header` in its first bytes.
  void rewrite_first_page(const uint8_t* header, size_t n) {
    std::memcpy(first_.data(), header, n);
    seal(first_.data());
    if (std::fseek(f_, 0, SEEK_SET) != 0 || std::fwrite(first_.data(), 1, kPage, f_) != kPage)
      throw std::runtime_error("cannot write '" + path_ + "': " + std::strerror(errno));
  }

 private:
  static void seal(uint8_t* page) {
    const uint32_t c = crc32c(page, kLogicalPage);
    page[1020] = uint8_t(c >> 24), page[1021] = uint8_t(c >> 16), page[1022] = uint8_t(c >> 8), page[1023] = uint8_t(c);
  }
  void flush() {
    seal(page_.data());
    if (pages_ == 0) first_ = page_;
    if (std::fwrite(page_.data(), 1, kPage, f_) != kPage)
      throw std::runtime_error("cannot write '" + path_ + "': " + std::strerror(errno) + " (disk full?)");
    ++pages_;
    fill_ = 0;
    std::fill(page_.begin(), page_.end(), 0);
  }
  FILE* f_;
  std::string path_;
  std::vector<uint8_t> page_, first_;
  uint64_t pages_ = 0;
  size_t fill_ = 0;
};

class BitWriter {
 public:
  explicit BitWriter(uint8_t* out) : out_(out) {}
  void put(uint64_t v, int w) {
    if (w == 0) return;
    acc_ |= static_cast<unsigned __int128>(v) << n_;
    n_ += w;
    if (n_ >= 64) {
      const uint64_t lo = uint64_t(acc_);
      std::memcpy(out_, &lo, 8);
      out_ += 8;
      acc_ >>= 64;
      n_ -= 64;
    }
  }
  uint8_t* flush() {
    while (n_ > 0) {
      *out_++ = uint8_t(acc_);
      acc_ >>= 8;
      n_ -= 8;
    }
    n_ = 0;
    return out_;
  }

 private:
  uint8_t* out_;
  unsigned __int128 acc_ = 0;
  int n_ = 0;
};

std::string new_guid(std::mt19937_64& rng) {
  const uint64_t a = rng(), b = rng();
  char s[48];
  std::snprintf(s, sizeof s, "{%08X-%04X-%04X-%04X-%012llX}", uint32_t(a >> 32), uint32_t(a >> 16) & 0xffff,
                (uint32_t(a) & 0x0fff) | 0x4000, (uint32_t(b >> 48) & 0x3fff) | 0x8000,
                (unsigned long long)(b & 0xffffffffffffull));
  return s;
}

std::string cdata(const std::string& s) {
  std::string out = "<![CDATA[";
  size_t from = 0;
  for (size_t at; (at = s.find("]]>", from)) != std::string::npos; from = at + 3)
    out += s.substr(from, at - from) + "]]]]><![CDATA[>";
  return out + s.substr(from) + "]]>";
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// One prototype field of the writer: bits and raw value of record j of the scan.
struct OutField {
  std::string name, type;  // type: Integer, ScaledInteger, Float
  int bits = 0;
  bool single = true;      // Float precision
  int64_t minimum = 0, maximum = 0;
  double scale = 1.0;
};

int bits_of(int64_t lo, int64_t hi) {
  const uint64_t r = uint64_t(hi) - uint64_t(lo);
  return r == 0 ? 0 : 64 - __builtin_clzll(r);
}

int word_bytes(int bits) { return bits <= 8 ? 1 : bits <= 16 ? 2 : bits <= 32 ? 4 : 8; }

}  // namespace

void write_e57(const std::string& path, const PointCloud& cloud, const E57WriteOptions& options,
               const ProgressCallback& progress) {
  validate(cloud);
  const double res = options.resolution;
  if (!(res > 0) || !std::isfinite(res))
    throw std::invalid_argument("e57 resolution: expected a positive number of metres, got " + num(res));
  const int64_t n = cloud.size();

  // Scans: one per station (points grouped by station), else one.
  int64_t nscans = 1;
  if (cloud.has_stations()) {
    nscans = std::max<int64_t>(int64_t(cloud.stations.size()), n ? int64_t(cloud.station.maxCoeff()) + 1 : 0);
    if (n && cloud.station.minCoeff() < 0) throw std::invalid_argument("station: expected indices >= 0, got " + std::to_string(cloud.station.minCoeff()));
    nscans = std::max<int64_t>(1, nscans);
  }
  std::vector<int64_t> scan_begin(size_t(nscans) + 1, 0), order;
  if (cloud.has_stations()) {
    for (int64_t i = 0; i < n; ++i) ++scan_begin[size_t(cloud.station[i]) + 1];
    for (int64_t s = 0; s < nscans; ++s) scan_begin[s + 1] += scan_begin[s];
    order.resize(size_t(n));
    std::vector<int64_t> at(scan_begin.begin(), scan_begin.end() - 1);
    for (int64_t i = 0; i < n; ++i) order[size_t(at[size_t(cloud.station[i])]++)] = i;
  } else {
    scan_begin[1] = n;
  }
  auto point_of = [&](int64_t k) { return order.empty() ? k : order[size_t(k)]; };

  // Intensity: Integer when every value is whole, else Float single.
  bool int_intensity = false;
  double imin = 0, imax = 0;
  if (cloud.has_intensity() && n) {
    imin = cloud.intensity.minCoeff(), imax = cloud.intensity.maxCoeff();
    if (!std::isfinite(imin) || !std::isfinite(imax)) throw std::invalid_argument("intensity: contains NaN or inf");
    int_intensity = std::abs(imin) < 1e15 && std::abs(imax) < 1e15 &&
                    (cloud.intensity.array() == cloud.intensity.array().round()).all();
  }
  const bool unit_intensity = imin >= 0 && imax <= 1;
  const double ilim_lo = unit_intensity ? 0.0 : imin, ilim_hi = unit_intensity ? 1.0 : imax;
  const VecXi* rows = cloud.labels.count("row") ? &cloud.labels.at("row") : nullptr;
  const VecXi* cols = cloud.labels.count("column") ? &cloud.labels.at("column") : nullptr;

  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  FILE* fp = std::fopen(tmp.c_str(), "wb");
  if (!fp) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  std::unique_ptr<char[]> iobuf(new char[1 << 20]);
  std::setvbuf(fp, iobuf.get(), _IOFBF, 1 << 20);
  std::random_device rd;
  std::mt19937_64 rng((uint64_t(rd()) << 32) ^ rd() ^ uint64_t(std::chrono::steady_clock::now().time_since_epoch().count()));
  try {
    PagedWriter out(fp, path);
    out.zeros(48);  // header, written last
    std::ostringstream scans_xml;
    for (int64_t s = 0; s < nscans; ++s) {
      const int64_t b0 = scan_begin[s], count = scan_begin[s + 1] - b0;
      const Station* st = cloud.has_stations() && s < int64_t(cloud.stations.size()) ? &cloud.stations[size_t(s)] : nullptr;
      // Pose: the station's rigid transform, else a translation to its position (or the offset).
      Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
      Eigen::Vector3d t = cloud.offset;
      bool rigid_pose = false;
      if (st) {
        const Eigen::Matrix4d& T = st->transform;
        const Eigen::Matrix3d A = T.topLeftCorner<3, 3>();
        const bool rigid = T.allFinite() && (A.transpose() * A - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
                           A.determinant() > 0 && T.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1));
        if (rigid && !T.isIdentity(0)) {
          R = A;
          t = T.topRightCorner<3, 1>();
          rigid_pose = true;
        } else if (st->has_position) {
          t = st->position;
        }
      }
      (void)rigid_pose;
      const Eigen::Vector3d d = cloud.offset - t;
      const Eigen::Matrix3d Rt = R.transpose();
      auto local = [&](int64_t i) {
        return Eigen::Vector3d(Rt * (cloud.positions.row(i).transpose().cast<double>() + d));
      };
      // Bounds of the local coordinates (parallel).
      using Box = std::pair<Eigen::Vector3d, Eigen::Vector3d>;
      const double inf = std::numeric_limits<double>::infinity();
      Box box = tbb::parallel_reduce(
          tbb::blocked_range<int64_t>(0, count, 1 << 16), Box{Eigen::Vector3d::Constant(inf), Eigen::Vector3d::Constant(-inf)},
          [&](const tbb::blocked_range<int64_t>& r, Box b) {
            for (int64_t k = r.begin(); k < r.end(); ++k) {
              const Eigen::Vector3d l = local(point_of(b0 + k));
              b.first = b.first.cwiseMin(l);
              b.second = b.second.cwiseMax(l);
            }
            return b;
          },
          [](Box a, const Box& b) { return Box{a.first.cwiseMin(b.first), a.second.cwiseMax(b.second)}; });
      if (count == 0) box = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
      if ((box.first.cwiseAbs().maxCoeff() / res) > 4e18 || (box.second.cwiseAbs().maxCoeff() / res) > 4e18)
        throw std::invalid_argument("e57: coordinates of scan " + std::to_string(s) + " are too large for a resolution of " + num(res) + " m");

      std::vector<OutField> fields;
      for (int c = 0; c < 3; ++c) {
        OutField fo;
        fo.name = std::string("cartesian") + char('X' + c);
        fo.type = "ScaledInteger";
        fo.minimum = std::llround(box.first[c] / res);
        fo.maximum = std::llround(box.second[c] / res);
        fo.scale = res;
        fo.bits = bits_of(fo.minimum, fo.maximum);
        fields.push_back(fo);
      }
      const int f_int = cloud.has_intensity() ? int(fields.size()) : -1;
      if (cloud.has_intensity()) {
        OutField fo;
        fo.name = "intensity";
        if (int_intensity) {
          fo.type = "Integer", fo.minimum = std::llround(imin), fo.maximum = std::llround(imax);
          fo.bits = bits_of(fo.minimum, fo.maximum);
        } else {
          fo.type = "Float", fo.bits = 32;
        }
        fields.push_back(fo);
      }
      const int f_col = cloud.has_colors() ? int(fields.size()) : -1;
      if (cloud.has_colors())
        for (const char* c : {"colorRed", "colorGreen", "colorBlue"}) {
          OutField fo;
          fo.name = c, fo.type = "Integer", fo.minimum = 0, fo.maximum = 255, fo.bits = 8;
          fields.push_back(fo);
        }
      const int f_nor = cloud.has_normals() ? int(fields.size()) : -1;
      if (cloud.has_normals())
        for (const char* c : {"nor:normalX", "nor:normalY", "nor:normalZ"}) {
          OutField fo;
          fo.name = c, fo.type = "Float", fo.bits = 32;
          fields.push_back(fo);
        }
      const int f_row = rows ? int(fields.size()) : -1;
      const int f_colidx = cols ? int(fields.size()) + (rows ? 1 : 0) : -1;
      for (const VecXi* lab : {rows, cols}) {
        if (!lab) continue;
        OutField fo;
        fo.name = lab == rows ? "rowIndex" : "columnIndex";
        fo.type = "Integer";
        fo.minimum = 0, fo.maximum = 0;
        for (int64_t k = 0; k < count; ++k) {
          const int64_t v = (*lab)[point_of(b0 + k)];
          fo.minimum = k ? std::min(fo.minimum, v) : v;
          fo.maximum = k ? std::max(fo.maximum, v) : v;
        }
        fo.bits = bits_of(fo.minimum, fo.maximum);
        fields.push_back(fo);
      }
      const int nf = int(fields.size());
      int sum_bits = 0;
      for (const auto& fo : fields) sum_bits += fo.bits;

      // Packets: a multiple of 64 records each (so every stream is whole 8-byte words), <= 64 KiB.
      const int64_t header_bytes = 6 + 2 * nf;
      int64_t per_packet = count;
      if (sum_bits > 0) per_packet = std::max<int64_t>(64, (65536 - header_bytes - 3) * 8 / sum_bits / 64 * 64);
      const int64_t packets = sum_bits > 0 && count > 0 ? (count + per_packet - 1) / per_packet : 0;
      auto stream_bytes = [&](int64_t records, int bits) {
        if (bits == 0) return int64_t(0);
        const int64_t wb = word_bytes(bits);
        return ((records * bits + 7) / 8 + wb - 1) / wb * wb;
      };
      auto packet_bytes = [&](int64_t records) {
        int64_t b = header_bytes;
        for (const auto& fo : fields) b += stream_bytes(records, fo.bits);
        return (b + 3) / 4 * 4;
      };
      uint64_t section_length = 32;
      if (packets > 0) section_length += uint64_t(packets - 1) * packet_bytes(per_packet) + packet_bytes(count - (packets - 1) * per_packet);
      out.align(4);
      const uint64_t section_phys = out.physical();
      uint8_t sh[32] = {};
      sh[0] = 1;
      std::memcpy(sh + 8, &section_length, 8);
      const uint64_t data_phys = PagedWriter::physical_of(out.logical() + 32);
      std::memcpy(sh + 16, &data_phys, 8);
      out.write(sh, 32);

      const int64_t batch = 64;
      std::vector<std::vector<uint8_t>> bufs(static_cast<size_t>(batch));
      for (int64_t p0 = 0; p0 < packets; p0 += batch) {
        const int64_t p1 = std::min(packets, p0 + batch);
        tbb::parallel_for(p0, p1, [&](int64_t pk) {
          const int64_t r0 = pk * per_packet, r1 = std::min(count, r0 + per_packet), m = r1 - r0;
          std::vector<uint8_t>& buf = bufs[size_t(pk - p0)];
          const int64_t total = packet_bytes(m);
          buf.assign(size_t(total) + 16, 0);
          buf[0] = 1;
          const uint16_t lm1 = uint16_t(total - 1), nfs = uint16_t(nf);
          std::memcpy(&buf[2], &lm1, 2);
          std::memcpy(&buf[4], &nfs, 2);
          std::vector<BitWriter> w;
          int64_t at = header_bytes;
          for (int k = 0; k < nf; ++k) {
            const uint16_t len = uint16_t(stream_bytes(m, fields[k].bits));
            std::memcpy(&buf[6 + 2 * k], &len, 2);
            w.emplace_back(buf.data() + at);
            at += len;
          }
          for (int64_t j = r0; j < r1; ++j) {
            const int64_t i = point_of(b0 + j);
            const Eigen::Vector3d l = local(i);
            for (int c = 0; c < 3; ++c) w[c].put(uint64_t(std::llround(l[c] / res)) - uint64_t(fields[c].minimum), fields[c].bits);
            if (f_int >= 0) {
              if (int_intensity) {
                w[f_int].put(uint64_t(std::llround(cloud.intensity[i])) - uint64_t(fields[f_int].minimum), fields[f_int].bits);
              } else {
                uint32_t u;
                const float v = cloud.intensity[i];
                std::memcpy(&u, &v, 4);
                w[f_int].put(u, 32);
              }
            }
            if (f_col >= 0)
              for (int c = 0; c < 3; ++c) w[f_col + c].put(cloud.colors(i, c), 8);
            if (f_nor >= 0) {
              const Eigen::Vector3f nl = (Rt * cloud.normals.row(i).transpose().cast<double>()).cast<float>();
              for (int c = 0; c < 3; ++c) {
                uint32_t u;
                std::memcpy(&u, &nl[c], 4);
                w[f_nor + c].put(u, 32);
              }
            }
            if (f_row >= 0) w[f_row].put(uint64_t(int64_t((*rows)[i])) - uint64_t(fields[f_row].minimum), fields[f_row].bits);
            if (f_colidx >= 0) w[f_colidx].put(uint64_t(int64_t((*cols)[i])) - uint64_t(fields[f_colidx].minimum), fields[f_colidx].bits);
          }
          for (auto& bw : w) bw.flush();
          buf.resize(size_t(total));
        });
        for (int64_t pk = p0; pk < p1; ++pk) out.write(bufs[size_t(pk - p0)].data(), bufs[size_t(pk - p0)].size());
        report_progress(progress, (float(b0) + float(std::min(count, p1 * per_packet))) / float(std::max<int64_t>(1, n)));
      }

      // Its XML.
      const Eigen::Quaterniond q(R);
      std::ostringstream x;
      x << "    <vectorChild type=\"Structure\">\n";
      x << "      <guid type=\"String\">" << cdata(st && !st->guid.empty() ? st->guid : new_guid(rng)) << "</guid>\n";
      x << "      <name type=\"String\">" << cdata(st && !st->name.empty() ? st->name : "scan " + std::to_string(s)) << "</name>\n";
      x << "      <pose type=\"Structure\">\n        <rotation type=\"Structure\">\n"
        << "          <w type=\"Float\">" << num(q.w()) << "</w>\n          <x type=\"Float\">" << num(q.x())
        << "</x>\n          <y type=\"Float\">" << num(q.y()) << "</y>\n          <z type=\"Float\">" << num(q.z())
        << "</z>\n        </rotation>\n        <translation type=\"Structure\">\n"
        << "          <x type=\"Float\">" << num(t.x()) << "</x>\n          <y type=\"Float\">" << num(t.y())
        << "</y>\n          <z type=\"Float\">" << num(t.z()) << "</z>\n        </translation>\n      </pose>\n";
      if (count > 0) {
        x << "      <cartesianBounds type=\"Structure\">\n";
        const char* ax[] = {"x", "y", "z"};
        for (int c = 0; c < 3; ++c)
          x << "        <" << ax[c] << "Minimum type=\"Float\">" << num(box.first[c]) << "</" << ax[c] << "Minimum>\n"
            << "        <" << ax[c] << "Maximum type=\"Float\">" << num(box.second[c]) << "</" << ax[c] << "Maximum>\n";
        x << "      </cartesianBounds>\n";
      }
      if (f_int >= 0) {
        const char* ty = int_intensity ? "Integer" : "Float";
        auto v = [&](double a) { return int_intensity ? std::to_string(std::llround(a)) : num(a); };
        x << "      <intensityLimits type=\"Structure\">\n        <intensityMinimum type=\"" << ty << "\">" << v(ilim_lo)
          << "</intensityMinimum>\n        <intensityMaximum type=\"" << ty << "\">" << v(ilim_hi)
          << "</intensityMaximum>\n      </intensityLimits>\n";
      }
      if (f_col >= 0) {
        x << "      <colorLimits type=\"Structure\">\n";
        for (const char* c : {"Red", "Green", "Blue"})
          x << "        <color" << c << "Minimum type=\"Integer\">0</color" << c << "Minimum>\n        <color" << c
            << "Maximum type=\"Integer\">255</color" << c << "Maximum>\n";
        x << "      </colorLimits>\n";
      }
      x << "      <points type=\"CompressedVector\" fileOffset=\"" << section_phys << "\" recordCount=\"" << count << "\">\n";
      x << "        <prototype type=\"Structure\">\n";
      for (const auto& fo : fields) {
        x << "          <" << fo.name << " type=\"" << fo.type << "\"";
        if (fo.type == "Float") x << " precision=\"" << (fo.single ? "single" : "double") << "\"";
        else x << " minimum=\"" << fo.minimum << "\" maximum=\"" << fo.maximum << "\"";
        if (fo.type == "ScaledInteger") x << " scale=\"" << num(fo.scale) << "\" offset=\"0\"";
        x << "/>\n";
      }
      x << "        </prototype>\n        <codecs type=\"Vector\" allowHeterogeneousChildren=\"1\">\n        </codecs>\n";
      x << "      </points>\n    </vectorChild>\n";
      scans_xml << x.str();
    }

    std::ostringstream xml;
    xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<e57Root type=\"Structure\" xmlns=\"http://www.astm.org/COMMIT/E57/2010-e57-v1.0\""
        << " xmlns:nor=\"http://www.libe57.org/E57_NOR_surface_normals.txt\">\n"
        << "  <formatName type=\"String\">" << cdata("ASTM E57 3D Imaging Data File") << "</formatName>\n"
        << "  <guid type=\"String\">" << cdata(new_guid(rng)) << "</guid>\n"
        << "  <versionMajor type=\"Integer\">1</versionMajor>\n  <versionMinor type=\"Integer\">0</versionMinor>\n"
        << "  <e57LibraryVersion type=\"String\">" << cdata("Reliquary") << "</e57LibraryVersion>\n"
        << "  <coordinateMetadata type=\"String\">" << cdata("") << "</coordinateMetadata>\n"
        << "  <data3D type=\"Vector\" allowHeterogeneousChildren=\"1\">\n" << scans_xml.str() << "  </data3D>\n"
        << "  <images2D type=\"Vector\" allowHeterogeneousChildren=\"1\">\n  </images2D>\n</e57Root>\n";
    const std::string text = xml.str();
    out.align(4);
    const uint64_t xml_phys = out.physical(), xml_len = text.size();
    out.write(text.data(), text.size());
    out.finish();
    const uint64_t length = out.pages() * kPage;
    uint8_t h[48] = {};
    std::memcpy(h, "ASTM-E57", 8);
    const uint32_t major = 1, minor = 0;
    const uint64_t page = kPage;
    std::memcpy(h + 8, &major, 4);
    std::memcpy(h + 12, &minor, 4);
    std::memcpy(h + 16, &length, 8);
    std::memcpy(h + 24, &xml_phys, 8);
    std::memcpy(h + 32, &xml_len, 8);
    std::memcpy(h + 40, &page, 8);
    out.rewrite_first_page(h, 48);
    if (std::fclose(fp) != 0) {
      fp = nullptr;
      throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
    }
    fp = nullptr;
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  } catch (...) {
    if (fp) std::fclose(fp);
    std::remove(tmp.c_str());
    throw;
  }
  report_progress(progress, 1.f);
}

}  // namespace rq
