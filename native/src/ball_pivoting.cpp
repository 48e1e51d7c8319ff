// Ball pivoting (Bernardini et al. 1999) on a uniform grid of cell size 2*rho, parallel over
// slabs (Digne, IPOL 2014) with a sequential stitch of the slab borders.
//
// Manifoldness is structural: an edge stores the third vertex of each of its (at most two)
// faces, one per direction, so a face is only added when its three directed edges are free
// (consistent orientation, never a third face on an edge). Pinched vertices (two fans meeting at
// a vertex, which the front needs to merge or split) are allowed while meshing and resolved at
// the end by removing the smaller fans.
#include "reliquary/ball_pivoting.h"

#include "reliquary/spacing.h"

#include "detail/huge_pages.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <new>
#include <numeric>
#include <sstream>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>

namespace rq {

namespace {

struct PhaseTimer {  // RQ_BPA_TIMING=1 prints phase wall and process CPU times to stderr (profiling)
  bool on = std::getenv("RQ_BPA_TIMING") != nullptr;
  std::chrono::steady_clock::time_point t = std::chrono::steady_clock::now();
  std::clock_t c = std::clock();
  void lap(const char* what) {
    if (!on) return;
    const auto now = std::chrono::steady_clock::now();
    const std::clock_t cnow = std::clock();
    std::fprintf(stderr, "bpa %-24s %8.3f s wall %8.3f s cpu\n", what,
                 std::chrono::duration<double>(now - t).count(), double(cnow - c) / CLOCKS_PER_SEC);
    t = now;
    c = cnow;
  }
};

using V3 = Eigen::Vector3d;

// Large buffers get transparent huge pages: on the VMs we run on a 4 KiB first-touch fault costs
// several microseconds, and a 1 M-point run touches ~400 MB of fresh memory (10% of the CPU time).
template <class T>
struct HugeAlloc {
  using value_type = T;
  static constexpr size_t kMin = size_t(4) << 20, kAlign = size_t(2) << 20;
  HugeAlloc() = default;
  template <class U>
  HugeAlloc(const HugeAlloc<U>&) {}
  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    if (bytes < kMin) return static_cast<T*>(::operator new(bytes));
    void* p = ::operator new(bytes, std::align_val_t(kAlign));
    detail::advise_huge_pages(p, bytes);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t n) {
    if (n * sizeof(T) < kMin) ::operator delete(p);
    else ::operator delete(p, std::align_val_t(kAlign));
  }
  template <class U>
  bool operator==(const HugeAlloc<U>&) const { return true; }
  template <class U>
  bool operator!=(const HugeAlloc<U>&) const { return false; }
};
template <class T>
using Vec = std::vector<T, HugeAlloc<T>>;

// The per-slab tables and lists (about 3 MB a slab) are cut from one huge-page buffer: a bump
// arena per slab, used by one thread at a time. Freeing inside it is a no-op; what does not fit
// comes from the heap.
struct Arena {
  char* base = nullptr;
  size_t size = 0, used = 0;
};
template <class T>
struct ArenaAlloc {
  using value_type = T;
  using propagate_on_container_move_assignment = std::true_type;
  using propagate_on_container_copy_assignment = std::true_type;
  using propagate_on_container_swap = std::true_type;
  Arena* arena = nullptr;
  ArenaAlloc() = default;
  explicit ArenaAlloc(Arena* a) : arena(a) {}
  template <class U>
  ArenaAlloc(const ArenaAlloc<U>& o) : arena(o.arena) {}
  T* allocate(size_t n) {
    if (arena) {
      const size_t off = (arena->used + alignof(T) - 1) / alignof(T) * alignof(T);
      if (off + n * sizeof(T) <= arena->size) {
        arena->used = off + n * sizeof(T);
        return reinterpret_cast<T*>(arena->base + off);
      }
    }
    return HugeAlloc<T>().allocate(n);
  }
  void deallocate(T* p, size_t n) {
    const char* c = reinterpret_cast<const char*>(p);
    if (arena && c >= arena->base && c < arena->base + arena->size) return;
    HugeAlloc<T>().deallocate(p, n);
  }
  template <class U>
  bool operator==(const ArenaAlloc<U>& o) const { return arena == o.arena; }
  template <class U>
  bool operator!=(const ArenaAlloc<U>& o) const { return arena != o.arena; }
};
template <class T>
using AVec = std::vector<T, ArenaAlloc<T>>;

inline uint64_t mix64(uint64_t x) {
  x ^= x >> 30; x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27; x *= 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// Uniform grid over a subset of points, sorted by cell: columns (x, y) found by a dense table or
// open addressing, cells within a column by binary search on z.
struct GridPoint {
  float x, y, z;
  int32_t idx;
};

class Grid {
 public:
  template <class Pos>  // std::vector of Eigen 3-vectors
  void build(const Pos& pos, const Vec<int32_t>& subset, double cell, const V3& lo) {
    cell_ = cell;
    inv_ = 1.0 / cell;
    origin_ = lo - V3::Constant(2.0 * cell);
    const size_t n = subset.size();
    Vec<std::pair<uint64_t, int32_t>>& keyed = keyed_;  // reused across passes: no fresh pages
    keyed.resize(n);
    tbb::parallel_for(size_t(0), n, [&](size_t t) {
      const int32_t i = subset[t];
      keyed[t] = {key_of(cell_of(pos[i].template cast<double>())), i};
    });
    tbb::parallel_sort(keyed.begin(), keyed.end());
    pts_.resize(n);
    tbb::parallel_for(size_t(0), n, [&](size_t t) {
      const int32_t i = keyed[t].second;
      pts_[t] = {float(pos[i].x()), float(pos[i].y()), float(pos[i].z()), i};
    });
    // Cells (contiguous in pts_, one entry each: z and first point) and columns (x, y): a
    // column's cells are contiguous and sorted by z, so a query searches a few cells per column.
    cz_.resize(n + 1);
    cb_.resize(n + 1);
    size_t cells = 0, columns = 0;
    for (size_t t = 0; t < n; ++t)
      if (t == 0 || keyed[t].first != keyed[t - 1].first) {
        cz_[cells] = int32_t(keyed[t].first & 0x1fffff);
        cb_[cells++] = uint32_t(t);
        if (t == 0 || (keyed[t].first >> 21) != (keyed[t - 1].first >> 21)) ++columns;
      }
    cb_[cells] = uint32_t(n);
    // A dense (x, y) table of columns when it is small (compact clouds), else a hash table.
    uint64_t max_x = 0, max_y = 0;
    for (size_t t = 0; t < n; ++t) {
      max_x = std::max(max_x, keyed[t].first >> 42);
      max_y = std::max(max_y, (keyed[t].first >> 21) & 0x1fffff);
    }
    ny_ = max_y + 2;
    nx_ = max_x + 2;
    dense_.clear();
    const bool dense = nx_ * ny_ <= 4 * n + 4096;
    size_t cap = 16;
    while (cap < 2 * columns + 2) cap <<= 1;
    cmask_ = dense ? 0 : cap - 1;
    cols_.assign(dense ? 1 : cap, Cell{kEmpty, 0, 0});
    if (dense) dense_.assign(nx_ * ny_, {0, 0});
    size_t lastc = 0;
    for (size_t c = 0, t = 0; c < cells; ++c) {
      t = cb_[c];
      const uint64_t ck = keyed[t].first >> 21;
      const bool first = c == 0 || ck != (keyed[cb_[c - 1]].first >> 21);
      if (dense) {
        auto& d = dense_[(ck >> 21) * ny_ + (ck & 0x1fffff)];
        if (first) d.first = uint32_t(c);
        d.second = uint32_t(c + 1);
      } else {
        if (first) {
          size_t s = mix64(ck) & cmask_;
          while (cols_[s].key != kEmpty) s = (s + 1) & cmask_;
          cols_[s] = Cell{ck, uint32_t(c), uint32_t(c)};
          lastc = s;
        }
        cols_[lastc].end = uint32_t(c + 1);
      }
    }
  }

  Eigen::Vector3i cell_of(const V3& p) const {
    V3 c = (p - origin_) * inv_;
    return Eigen::Vector3i(int(std::floor(c.x())), int(std::floor(c.y())), int(std::floor(c.z())));
  }

  double cell() const { return cell_; }
  const GridPoint* points() const { return pts_.data(); }

  // Index ranges (into points()) of the 27 cells around the cell k: one range per column.
  int ranges(const Eigen::Vector3i& k, std::pair<uint32_t, uint32_t>* out) const {
    int count = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const int x = k.x() + dx, y = k.y() + dy;
        if (x < 0 || y < 0 || x >= (1 << 21) || y >= (1 << 21)) continue;
        uint32_t b0, b1;
        if (!dense_.empty()) {
          if (uint64_t(x) >= nx_ || uint64_t(y) >= ny_) continue;
          b0 = dense_[uint64_t(x) * ny_ + uint64_t(y)].first;
          b1 = dense_[uint64_t(x) * ny_ + uint64_t(y)].second;
          if (b0 == b1) continue;
        } else {
          const uint64_t ck = (uint64_t(x) << 21) | uint64_t(y);
          size_t s = mix64(ck) & cmask_;
          while (cols_[s].key != kEmpty && cols_[s].key != ck) s = (s + 1) & cmask_;
          if (cols_[s].key == kEmpty) continue;
          b0 = cols_[s].begin;
          b1 = cols_[s].end;
        }
        const int32_t* z0 = cz_.data() + b0;
        const int32_t* z1 = cz_.data() + b1;
        const int32_t* a = z0;
        if (z1 - z0 > 16) {
          a = std::lower_bound(z0, z1, k.z() - 1);
        } else {
          while (a != z1 && *a < k.z() - 1) ++a;  // most columns hold a few cells
        }
        const int32_t* b = a;
        while (b != z1 && *b <= k.z() + 1) ++b;  // at most 3
        if (a != b) out[count++] = {cb_[a - cz_.data()], cb_[b - cz_.data()]};
      }
    return count;
  }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t(0);
  static uint64_t key_of(const Eigen::Vector3i& k) {
    return (uint64_t(uint32_t(k.x()) & 0x1fffff) << 42) | (uint64_t(uint32_t(k.y()) & 0x1fffff) << 21) |
           uint64_t(uint32_t(k.z()) & 0x1fffff);
  }
  double cell_ = 1, inv_ = 1;
  V3 origin_ = V3::Zero();
  Vec<GridPoint> pts_;
  Vec<std::pair<uint64_t, int32_t>> keyed_;
  struct Cell {
    uint64_t key;
    uint32_t begin, end;
  };
  Vec<Cell> cols_;
  Vec<int32_t> cz_;   // z of each cell
  Vec<uint32_t> cb_;  // first point of each cell, then n
  Vec<std::pair<uint32_t, uint32_t>> dense_;
  uint64_t nx_ = 0, ny_ = 0;
  size_t cmask_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Edges: the third vertex of the face holding a->b (opp[0], a < b) and of the face holding b->a.
enum EdgeState : uint8_t { kActive, kBoundary, kInner, kStitch };

struct Edge {
  int32_t a, b;
  int32_t opp[2];
  uint8_t state;
  uint8_t defers;
};

class EdgeTable {
 public:
  // Bytes reserve(n) takes from an arena.
  static size_t reserve_bytes(size_t n) { return n * sizeof(Edge) + capacity_for(n) * sizeof(uint32_t) + 64; }
  void reserve(size_t n, Arena* arena = nullptr) {
    edges_ = AVec<Edge>(ArenaAlloc<Edge>(arena));
    edges_.reserve(n);
    slots_ = AVec<uint32_t>(ArenaAlloc<uint32_t>(arena));
    rehash(capacity_for(n));
  }
  int32_t find(int32_t a, int32_t b) const {
    if (a > b) std::swap(a, b);
    size_t s = hash(a, b) & mask_;
    while (slots_[s]) {
      const Edge& e = edges_[slots_[s] - 1];
      if (e.a == a && e.b == b) return int32_t(slots_[s] - 1);
      s = (s + 1) & mask_;
    }
    return -1;
  }
  int32_t insert(int32_t a, int32_t b) {  // caller checked it is absent
    if (a > b) std::swap(a, b);
    if (2 * (edges_.size() + 1) > slots_.size()) rehash(slots_.size() * 2);
    edges_.push_back({a, b, {-1, -1}, kActive, 0});
    place(uint32_t(edges_.size()));
    return int32_t(edges_.size() - 1);
  }
  Edge& operator[](int32_t i) { return edges_[i]; }
  size_t size() const { return edges_.size(); }

 private:
  static size_t capacity_for(size_t n) {
    size_t cap = 64;
    while (cap < 2 * n) cap <<= 1;
    return cap;
  }
  static size_t hash(int32_t a, int32_t b) { return mix64((uint64_t(uint32_t(a)) << 32) | uint32_t(b)); }
  void place(uint32_t id) {
    const Edge& e = edges_[id - 1];
    size_t s = hash(e.a, e.b) & mask_;
    while (slots_[s]) s = (s + 1) & mask_;
    slots_[s] = id;
  }
  void rehash(size_t cap) {
    slots_.assign(cap, 0);
    mask_ = cap - 1;
    for (size_t i = 0; i < edges_.size(); ++i) place(uint32_t(i + 1));
  }
  AVec<Edge> edges_;
  AVec<uint32_t> slots_ = AVec<uint32_t>(64, 0);
  size_t mask_ = 63;
};

struct EdgeRef {
  int32_t table, idx;
};

inline bool circumcenter(const V3& a, const V3& b, const V3& c, V3& cc, double& r2) {
  const V3 ab = b - a, ac = c - a;
  const V3 n = ab.cross(ac);
  const double n2 = n.squaredNorm();
  if (!(n2 > 0)) return false;
  const V3 off = (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2.0 * n2);
  cc = a + off;
  r2 = off.squaredNorm();
  return true;
}

// Ball of radius rho on the positive side of triangle (a, b, c); false when it does not fit.
inline bool ball_center(const V3& a, const V3& b, const V3& c, double rho2, V3& center) {
  V3 cc;
  double r2;
  if (!circumcenter(a, b, c, cc, r2) || r2 > rho2) return false;
  center = cc + std::sqrt(rho2 - r2) * (b - a).cross(c - a).normalized();
  return true;
}

// ---------------------------------------------------------------------------------------------
// Work left for a later phase: a front edge (or a seed point) and the slabs [lo, hi] it needs.
struct Deferred {
  EdgeRef ref;
  int32_t lo, hi;
};
struct DeferredSeed {
  int32_t p;
  int32_t lo, hi;
};

// The points a region may use: those of slabs [lo, hi] (lo < 0: all). A slab is [b, b]; a border
// stitch is [b, b + 1]; the final stitch is unrestricted.
struct Touch {  // pivot(): a point the rotating ball touches, with its contact terms
  double du, dw, q, S2, A2;
  int32_t k;
  uint32_t c;
};

struct Region {
  int lo = -1, hi = -1;
  AVec<EdgeRef> queue;
  size_t head = 0;
  AVec<std::array<int32_t, 3>> faces;
  Vec<Deferred> deferred;          // fronts whose ball first hits a point outside
  Vec<DeferredSeed> deferred_seeds;  // seeds that may need points outside
  Vec<int32_t> pinched;         // vertices where a face touched a fan at a vertex only
  Vec<std::pair<double, int32_t>> scratch;
  Vec<GridPoint> around;
  // The points of the 27 cells around the last queried cell: successive fronts are close.
  Eigen::Vector3i cached_cell = Eigen::Vector3i::Constant(-1);
  const void* cached_grid = nullptr;
  std::pair<uint32_t, uint32_t> ranges[9];
  int nranges = 0;
  Vec<uint32_t> candidates;  // pivot(): indices into the grid of the points within reach
  size_t ncand = 0;
  Vec<Touch> touch;
};

struct Near {
  const GridPoint* base;
  const std::pair<uint32_t, uint32_t>* ranges;
  int count;
};

// The points of the 27 cells around the cell of c (all points within one cell size of c).
Near gather(Region& rg, const Grid& grid, const V3& c) {
  const Eigen::Vector3i k = grid.cell_of(c);
  if (!(rg.cached_grid == &grid && k == rg.cached_cell)) {
    rg.cached_grid = &grid;
    rg.cached_cell = k;
    rg.nranges = grid.ranges(k, rg.ranges);
  }
  return {grid.points(), rg.ranges, rg.nranges};
}

#define RQ_FOR_NEAR(g, near)                                   \
  for (int rq_r = 0; rq_r < (near).count; ++rq_r)              \
    for (uint32_t rq_t = (near).ranges[rq_r].first; rq_t < (near).ranges[rq_r].second; ++rq_t) \
      if (const GridPoint& g = (near).base[rq_t]; true)

enum class Attempt { kAdded, kFailed, kPinch };

class Mesher {
 public:
  Mesher(const Vec<Eigen::Vector3f>& pos, const Vec<Eigen::Vector3f>& nrm,
         const Vec<int16_t>& block_of,
         int blocks, double min_dot)
      : pos_(pos), nrm_(nrm), block_of_(block_of), blocks_(blocks), tables_(2 * blocks), min_dot_(min_dot),
        bcount_(pos.size(), 0), used_(pos.size(), 0), tried_(pos.size(), 0) {}

  void set_pass(int pass, double rho, const Grid* grid) {
    pass_ = pass;
    rho_ = rho;
    rho2_ = rho * rho;
    grid_ = grid;
  }

  EdgeTable& table(int t) { return tables_[t]; }
  int border_table(int b) const { return blocks_ + b; }  // edges between slabs b and b + 1
  int stitch_table() const { return int(tables_.size()) - 1; }
  Edge& edge(EdgeRef r) { return tables_[r.table][r.idx]; }

  // Re-activates the boundary edges of table t whose ball of the current radius fits and is empty.
  void reopen(Region& rg, int t) {
    EdgeTable& tab = tables_[t];
    for (size_t i = 0; i < tab.size(); ++i) {
      Edge& e = tab[int32_t(i)];
      if (e.state != kBoundary) continue;
      const bool fwd = e.opp[0] >= 0;
      const int32_t a = fwd ? e.a : e.b, b = fwd ? e.b : e.a, o = fwd ? e.opp[0] : e.opp[1];
      V3 c;
      if (!ball_center(at(a), at(b), at(o), rho2_, c)) continue;
      if (!ball_empty(rg, c, a, b, o, 1e-2)) continue;
      e.state = kActive;
      e.defers = 0;
      rg.queue.push_back({t, int32_t(i)});
    }
  }

  // Expands the front of the region until its queue is empty.
  void expand(Region& rg) {
    while (rg.head < rg.queue.size()) {
      if (rg.head >= 4096 && 2 * rg.head >= rg.queue.size()) {  // drop the processed part: a short live queue
        rg.queue.erase(rg.queue.begin(), rg.queue.begin() + std::ptrdiff_t(rg.head));
        rg.head = 0;
      }
      const EdgeRef ref = rg.queue[rg.head++];
      Edge& e = edge(ref);
      if (e.state != kActive) continue;
      const bool fwd = e.opp[0] >= 0;
      const int32_t i = fwd ? e.a : e.b, j = fwd ? e.b : e.a, o = fwd ? e.opp[0] : e.opp[1];
      const int32_t k = pivot(rg, i, j, o);
      if (k < 0) {
        if (!close_triangle_hole(rg, i, j, o)) edge(ref).state = kBoundary;
        continue;
      }
      if (!inside(rg, k)) {
        e.state = kStitch;
        const int bi = block_of_[i], bj = block_of_[j], bk = block_of_[k];
        rg.deferred.push_back({ref, std::min({bi, bj, bk}), std::max({bi, bj, bk})});
        continue;
      }
      const bool allow_pinch = e.defers > 0;
      const Attempt at = try_face(rg, j, i, k, allow_pinch);
      if (at == Attempt::kPinch) {
        Edge& e2 = edge(ref);
        e2.defers = 1;
        rg.queue.push_back(ref);
      } else if (at == Attempt::kFailed) {
        if (!close_triangle_hole(rg, i, j, o)) edge(ref).state = kBoundary;
      }
    }
    rg.queue.clear();
    rg.head = 0;
  }

  // Seeds from free point p, then expands. True when a seed triangle was found.
  bool seed(Region& rg, int32_t p) {
    if (used_[p] || tried_[p] == pass_ + 1) return false;
    tried_[p] = uint8_t(pass_ + 1);
    const V3 pp = at(p);
    const double reach2 = 4.0 * rho2_;
    const double tiny2 = 1e-12 * rho2_;
    bool outside = false;
    int span_lo = block_of_[p], span_hi = block_of_[p];
    Vec<std::pair<double, int32_t>>& nb = rg.scratch;
    Vec<GridPoint>& around = rg.around;  // every point within 2 rho: a touching ball's content
    nb.clear();
    around.clear();
    const Near near = gather(rg, *grid_, pp);
    RQ_FOR_NEAR(g, near) {
      if (g.idx == p) continue;
      const double d2 = (V3(g.x, g.y, g.z) - pp).squaredNorm();
      if (d2 > reach2) continue;
      around.push_back(g);
      if (d2 < tiny2) continue;
      if (!inside(rg, g.idx)) {
        outside = true;
        span_lo = std::min<int>(span_lo, block_of_[g.idx]);
        span_hi = std::max<int>(span_hi, block_of_[g.idx]);
        continue;
      }
      if (used_[g.idx]) continue;
      nb.push_back({d2, g.idx});
    }
    // The nearest free neighbours, and a bounded number of emptiness tests: a point that seeds
    // nothing (under a noisy surface, an outlier) must stay cheap.
    const size_t K = std::min<size_t>(nb.size(), 10);
    std::partial_sort(nb.begin(), nb.begin() + K, nb.end());
    const double lim = rho2_ * (1.0 - 1e-6) * (1.0 - 1e-6);
    int budget = 12;
    for (size_t s = 0; s < K && budget > 0; ++s)
      for (size_t t = s + 1; t < K && budget > 0; ++t) {
        int32_t q = nb[s].second, r = nb[t].second;
        V3 n = (at(q) - pp).cross(at(r) - pp);
        if (n.norm() < 1e-9 * rho2_) continue;
        if (n.dot(nrm_[p].cast<double>()) < 0) {
          std::swap(q, r);
          n = -n;
        }
        if (!normals_agree(n, p, q, r)) continue;
        V3 c;
        if (!ball_center(pp, at(q), at(r), rho2_, c)) continue;
        --budget;
        bool empty = true;
        for (const GridPoint& g : around)
          if (g.idx != q && g.idx != r && (V3(g.x, g.y, g.z) - c).squaredNorm() < lim) {
            empty = false;
            break;
          }
        if (!empty) continue;
        add_face(rg, p, q, r);
        expand(rg);
        return true;
      }
    if (outside) {
      tried_[p] = 0;
      rg.deferred_seeds.push_back({p, span_lo, span_hi});
    }
    return false;
  }

  const Vec<uint8_t>& used() const { return used_; }

 private:
  bool normals_agree(const V3& n, int32_t a, int32_t b, int32_t c) const {
    const double len = n.norm();
    const double lim = min_dot_ * len;
    return n.dot(nrm_[a].cast<double>()) > lim && n.dot(nrm_[b].cast<double>()) > lim && n.dot(nrm_[c].cast<double>()) > lim;
  }

  bool ball_empty(Region& rg, const V3& c, int32_t a, int32_t b, int32_t d, double rel_tol) const {
    const double lim = rho2_ * (1.0 - rel_tol) * (1.0 - rel_tol);
    const Near near = gather(rg, *grid_, c);
    RQ_FOR_NEAR(g, near) {
      if (g.idx == a || g.idx == b || g.idx == d) continue;
      if ((V3(g.x, g.y, g.z) - c).squaredNorm() < lim) return false;
    }
    return true;
  }

  // First point hit by the ball rotating about edge i->j of face (i, j, o), away from o; -1 if none.
  int32_t pivot(Region& rg, int32_t i, int32_t j, int32_t o) const {
    rg.ncand = 0;
    const V3 pi = at(i), pj = at(j), po = at(o);
    const V3 m = 0.5 * (pi + pj);
    const V3 e = pj - pi;
    const double l2 = e.squaredNorm();
    const double rp2 = rho2_ - 0.25 * l2;
    if (!(rp2 > 0)) return -1;
    const double rp = std::sqrt(rp2);
    V3 cc;
    double r2;
    if (!circumcenter(pi, pj, po, cc, r2)) return -1;
    const V3 n0 = e.cross(po - pi).normalized();
    const V3 c0 = cc + std::sqrt(std::max(0.0, rho2_ - r2)) * n0;
    const V3 eh = e / std::sqrt(l2);
    V3 u = c0 - m;
    u -= u.dot(eh) * eh;
    if (!(u.squaredNorm() > 0)) return -1;
    u.normalize();
    const V3 w = eh.cross(u);  // the direction away from o (see the header comment of pivot)
    const double reach2 = 4.0 * rho2_;
    const double tiny2 = 1e-12 * rho2_;
    double best = 1e300;
    int32_t best_k = -1;
    const float mx = float(m.x()), my = float(m.y()), mz = float(m.z());
    const float reach2f = float(reach2) * 1.001f;  // float prefilter, exact test below
    const Near near = gather(rg, *grid_, m);
    // Branch-free compaction of the points within reach (about a third of those scanned).
    Vec<uint32_t>& cand = rg.candidates;
    size_t total = 0;
    for (int r = 0; r < near.count; ++r) total += near.ranges[r].second - near.ranges[r].first;
    if (cand.size() < total + 1) cand.resize(2 * total + 64);
    size_t nc = 0;
    for (int r = 0; r < near.count; ++r)
      for (uint32_t t = near.ranges[r].first; t < near.ranges[r].second; ++t) {
        const GridPoint& g = near.base[t];
        const float fx = g.x - mx, fy = g.y - my, fz = g.z - mz;
        cand[nc] = t;
        nc += (fx * fx + fy * fy + fz * fz <= reach2f);
      }
    rg.ncand = nc;
    // Which of them the rotating ball touches, branch-free (the test rejects most and is hard to
    // predict); the same arithmetic as before, so the same points pass.
    Vec<Touch>& touch = rg.touch;
    if (touch.size() < nc + 1) touch.resize(2 * nc + 64);
    size_t nt = 0;
    const double inv_q = 2.0 * rp;
    for (size_t c = 0; c < nc; ++c) {
      const GridPoint& g = near.base[cand[c]];
      const V3 d = V3(g.x, g.y, g.z) - m;
      const double dd = d.squaredNorm();
      const double du = d.dot(u), dw = d.dot(w);
      const double A2 = du * du + dw * dw;
      const double q = (dd + rp2 - rho2_) / inv_q;
      const double S2 = A2 - q * q;
      touch[nt] = {du, dw, q, S2, A2, g.idx, uint32_t(c)};
      nt += (g.idx != i) & (g.idx != j) & (g.idx != o) & (dd <= reach2) & (A2 > 0) & (S2 >= 0);
    }
    for (size_t c = 0; c < nt; ++c) {
      const Touch& h = touch[c];
      const int32_t k = h.k;
      const GridPoint& g = near.base[cand[h.c]];
      const V3 pk(g.x, g.y, g.z);
      if ((pk - pi).squaredNorm() < tiny2 || (pk - pj).squaredNorm() < tiny2) continue;
      // Entering contact at phi = alpha - beta (alpha = atan2(dw, du), cos beta = q / A), compared
      // by a pseudo-angle monotone in phi.
      const double du = h.du, dw = h.dw, q = h.q, A2 = h.A2;
      const double S = std::sqrt(h.S2);
      const double cp = (du * q + dw * S) / A2, sp = (dw * q - du * S) / A2;
      double phi = sp >= 0 ? 1.0 - cp : 3.0 + cp;
      if (sp < 0 && sp > -1e-9 && cp > 0) phi = 0;  // rounding just below zero
      if (phi < best || (phi == best && k < best_k)) {
        // Skip points collinear with the edge: they make no triangle.
        if (e.cross(pk - pi).norm() < 1e-9 * rho2_) continue;
        best = phi;
        best_k = k;
      }
    }
    return best_k;
  }

  // Adds face (a, b, c) = (j, i, k) for front edge i->j when it keeps the mesh manifold.
  Attempt try_face(Region& rg, int32_t a, int32_t b, int32_t c, bool allow_pinch) {
    const V3 n = (at(b) - at(a)).cross(at(c) - at(a));
    if (!normals_agree(n, a, b, c)) return Attempt::kFailed;
    // (The ball of radius rho touches a, b, c: pivot() found c by that contact.)
    if (used_[c] && bcount_[c] == 0) return Attempt::kFailed;  // c's fan is closed
    const EdgeRef bc = find(b, c), ca = find(c, a);
    if (bc.idx >= 0 && edge(bc).opp[slot(edge(bc), b)] >= 0) return Attempt::kFailed;
    if (ca.idx >= 0 && edge(ca).opp[slot(edge(ca), c)] >= 0) return Attempt::kFailed;
    if (used_[c] && bc.idx < 0 && ca.idx < 0) {
      if (!allow_pinch) return Attempt::kPinch;
      rg.pinched.push_back(c);
    }
    add_face(rg, a, b, c);
    return Attempt::kAdded;
  }

  static int slot(const Edge& e, int32_t from) { return from == e.a ? 0 : 1; }

  // When the ball cannot close a three-edge hole j->i->k (its first hit lies elsewhere, e.g. a
  // non-Delaunay neighbour pokes into it), close it directly: it adds no vertex and no new edge.
  // Candidates are the points pivot() found within reach (rg.candidates).
  bool close_triangle_hole(Region& rg, int32_t i, int32_t j, int32_t o) {
    const GridPoint* base = grid_->points();
    for (size_t c = 0; c < rg.ncand; ++c) {
      const int32_t k = base[rg.candidates[c]].idx;
      if (k == i || k == j || k == o || !inside(rg, k)) continue;  // others' state may be changing
      if (!used_[k] || bcount_[k] < 2) continue;
      const EdgeRef ik = find(i, k), kj = find(k, j);
      if (ik.idx < 0 || kj.idx < 0) continue;
      const Edge &eik = edge(ik), &ekj = edge(kj);
      if (eik.opp[slot(eik, i)] >= 0 || eik.opp[slot(eik, k)] < 0) continue;  // need a face with k->i
      if (ekj.opp[slot(ekj, k)] >= 0 || ekj.opp[slot(ekj, j)] < 0) continue;  // need a face with j->k
      if (eik.opp[slot(eik, k)] == j) continue;  // that would duplicate face (k, i, j)
      const V3 n = (at(i) - at(j)).cross(at(k) - at(j));
      if (!normals_agree(n, j, i, k)) continue;
      add_face(rg, j, i, k);
      return true;
    }
    return false;
  }

  bool inside(const Region& rg, int32_t k) const {
    return rg.lo < 0 || (block_of_[k] >= rg.lo && block_of_[k] <= rg.hi);
  }

  // Edges within slab b: table b; between slabs b and b + 1: table blocks + b; others (none
  // while slabs are wider than a ball's diameter): the last table.
  int table_of(int32_t a, int32_t b) const {
    const int ba = block_of_[a], bb = block_of_[b];
    if (ba == bb) return ba;
    if (std::abs(ba - bb) == 1) return blocks_ + std::min(ba, bb);
    return stitch_table();
  }

  EdgeRef find(int32_t a, int32_t b) const {
    const int t = table_of(a, b);
    return {t, tables_[t].find(a, b)};
  }

  void add_face(Region& rg, int32_t a, int32_t b, int32_t c) {
    const int32_t v[3] = {a, b, c};
    for (int s = 0; s < 3; ++s) {
      const int32_t from = v[s], to = v[(s + 1) % 3], third = v[(s + 2) % 3];
      const int t = table_of(from, to);
      EdgeTable& tab = tables_[t];
      int32_t id = tab.find(from, to);
      if (id < 0) {
        id = tab.insert(from, to);
        Edge& e = tab[id];
        e.opp[slot(e, from)] = third;
        ++bcount_[from];
        ++bcount_[to];
        rg.queue.push_back({t, id});
      } else {
        Edge& e = tab[id];
        e.opp[slot(e, from)] = third;
        e.state = kInner;
        --bcount_[from];
        --bcount_[to];
      }
    }
    used_[a] = used_[b] = used_[c] = 1;
    rg.faces.push_back({a, b, c});
  }

  V3 at(int32_t i) const { return pos_[i].cast<double>(); }
  const Vec<Eigen::Vector3f>& pos_;
  const Vec<Eigen::Vector3f>& nrm_;
  const Vec<int16_t>& block_of_;
  int blocks_;
  Vec<EdgeTable> tables_;
  double min_dot_;
  Vec<int32_t> bcount_;
  Vec<uint8_t> used_;
  Vec<uint8_t> tried_;
  int pass_ = 0;
  double rho_ = 0, rho2_ = 0;
  const Grid* grid_ = nullptr;
};

// ---------------------------------------------------------------------------------------------
// Clean-up on the final face list: split pinched vertices, drop small components, count.
struct VertexFaces {
  explicit VertexFaces(Arena* a = nullptr) : start(ArenaAlloc<int64_t>(a)), faces(ArenaAlloc<int32_t>(a)) {}
  AVec<int64_t> start;
  AVec<int32_t> faces;
  void build(const Vec<std::array<int32_t, 3>>& F, const Vec<uint8_t>& alive, size_t nv) {
    // Sequential: measured faster than atomics plus per-vertex sorts (for a fixed order) here.
    start.assign(nv + 1, 0);
    for (size_t f = 0; f < F.size(); ++f)
      if (alive[f])
        for (int s = 0; s < 3; ++s) ++start[F[f][s] + 1];
    for (size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    faces.resize(start[nv]);
    AVec<int64_t> fill(start.begin(), start.end() - 1, start.get_allocator());
    for (size_t f = 0; f < F.size(); ++f)
      if (alive[f])
        for (int s = 0; s < 3; ++s) faces[fill[F[f][s]]++] = int32_t(f);
  }
};

inline int corner(const std::array<int32_t, 3>& f, int32_t v) { return f[0] == v ? 0 : (f[1] == v ? 1 : 2); }

// Removes faces until each vertex in `check` (and each vertex of a removed face) has its faces in
// one fan: the largest is kept (ties: the one with the first face). `vf` is left describing the
// remaining faces. Returns the number removed.
long long split_pinched_vertices(const Vec<std::array<int32_t, 3>>& F, Vec<uint8_t>& alive,
                                 size_t nv, VertexFaces& vf, Vec<int32_t> check) {
  long long removed = 0;
  vf.build(F, alive, nv);
  Vec<int> parent, size;
  Vec<int32_t> kill;
  for (int iter = 0; iter < 64 && !check.empty(); ++iter) {
    std::sort(check.begin(), check.end());
    check.erase(std::unique(check.begin(), check.end()), check.end());
    kill.clear();
    for (int32_t v : check) {
      const int64_t s0 = vf.start[v], s1 = vf.start[v + 1];
      const int deg = int(s1 - s0);
      if (deg <= 1) continue;
      parent.resize(deg);
      std::iota(parent.begin(), parent.end(), 0);
      auto root = [&](int x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
      };
      for (int x = 0; x < deg; ++x) {
        const auto& f = F[vf.faces[s0 + x]];
        const int32_t next = f[(corner(f, v) + 1) % 3];  // f holds v->next
        for (int y = 0; y < deg; ++y) {
          if (y == x) continue;
          const auto& g = F[vf.faces[s0 + y]];
          if (g[(corner(g, v) + 2) % 3] == next) parent[root(x)] = root(y);  // g holds next->v
        }
      }
      size.assign(deg, 0);
      int fans = 0;
      for (int x = 0; x < deg; ++x)
        if (size[root(x)]++ == 0) ++fans;
      if (fans <= 1) continue;
      int keep = -1;
      for (int x = 0; x < deg; ++x)
        if (keep < 0 || size[root(x)] > size[keep]) keep = root(x);
      for (int x = 0; x < deg; ++x)
        if (root(x) != keep) kill.push_back(vf.faces[s0 + x]);
    }
    check.clear();
    for (int32_t f : kill)
      if (alive[f]) {
        alive[f] = 0;
        ++removed;
        for (int s = 0; s < 3; ++s) check.push_back(F[f][s]);
      }
    if (!kill.empty()) vf.build(F, alive, nv);
  }
  return removed;
}

// Index of the alive face other than f holding directed edge a->b, or -1.
inline int32_t face_with(const VertexFaces& vf, const Vec<std::array<int32_t, 3>>& F, int32_t a, int32_t b,
                         int32_t not_f) {
  for (int64_t t = vf.start[a]; t < vf.start[a + 1]; ++t) {
    const int32_t g = vf.faces[t];
    if (g == not_f) continue;
    const auto& fg = F[g];
    if (fg[(corner(fg, a) + 1) % 3] == b) return g;
  }
  return -1;
}

}  // namespace

// -----------------------------------------------------------------------------------------------
BallPivotingResult ball_pivoting(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const RowMatX3f>& N,
                                 const BallPivotingOptions& options,
    const ProgressCallback& progress) {
  const Eigen::Index n = P.rows();
  if (n < 3) throw std::invalid_argument("ball_pivoting: expected at least 3 points, got " + std::to_string(n));
  if (n > std::numeric_limits<int32_t>::max() / 2)
    throw std::invalid_argument("ball_pivoting: too many points (" + std::to_string(n) + ")");
  if (N.rows() != n)
    throw std::invalid_argument("ball_pivoting: expected " + std::to_string(n) + " normals (one per point), got " +
                                std::to_string(N.rows()));
  if (!P.allFinite()) throw std::invalid_argument("ball_pivoting: positions contain NaN or inf");
  if (options.min_normal_dot < 0 || options.min_normal_dot >= 1)
    throw std::invalid_argument("ball_pivoting: min_normal_dot must be in [0, 1), got " + fmt(options.min_normal_dot));
  report_progress(progress, 0.f);
  PhaseTimer timer;

  BallPivotingResult result;
  BallPivotingReport& rep = result.report;
  Vec<Eigen::Vector3f> pos(n), nrm(n);
  Vec<uint8_t> ok(n);
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 1 << 14), [&](const auto& r) {
    for (Eigen::Index i = r.begin(); i < r.end(); ++i) {
      pos[i] = P.row(i).transpose();
      const Eigen::Vector3f nn = N.row(i).transpose();
      const float len = nn.norm();
      ok[i] = std::isfinite(len) && len > 1e-12f;
      nrm[i] = ok[i] ? Eigen::Vector3f(nn / len) : Eigen::Vector3f::Zero();
    }
  });
  Vec<int32_t> usable;
  usable.reserve(n);
  for (Eigen::Index i = 0; i < n; ++i)
    if (ok[i]) usable.push_back(int32_t(i));
  Vec<uint8_t>().swap(ok);
  using Box = std::pair<V3, V3>;
  const Box box = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, usable.size(), 1 << 14), Box(V3::Constant(1e300), V3::Constant(-1e300)),
      [&](const tbb::blocked_range<size_t>& r, Box b) {
        for (size_t t = r.begin(); t < r.end(); ++t) {
          const V3 p = pos[usable[t]].cast<double>();
          b.first = b.first.cwiseMin(p);
          b.second = b.second.cwiseMax(p);
        }
        return b;
      },
      [](const Box& x, const Box& y) { return Box(x.first.cwiseMin(y.first), x.second.cwiseMax(y.second)); });
  const V3 lo = box.first, hi = box.second;
  rep.unusable_normals = n - (long long)usable.size();
  if (usable.size() < 3)
    throw std::invalid_argument("ball_pivoting: only " + std::to_string(usable.size()) + " of " + std::to_string(n) +
                                " points have a usable (finite, non-zero) normal; at least 3 are needed");
  const double diag = (hi - lo).norm();
  if (!(diag > 0)) throw std::invalid_argument("ball_pivoting: all points coincide");
  {  // Collinear points make no triangle: say so rather than return nothing.
    using Sum = std::pair<V3, Eigen::Matrix3d>;  // about the first point: no cancellation
    const V3 p0 = pos[usable[0]].cast<double>();
    const Sum sum = tbb::parallel_deterministic_reduce(
        tbb::blocked_range<size_t>(0, usable.size(), 1 << 14), Sum(V3::Zero(), Eigen::Matrix3d::Zero()),
        [&](const tbb::blocked_range<size_t>& r, Sum acc) {
          for (size_t t = r.begin(); t < r.end(); ++t) {
            const V3 d = pos[usable[t]].cast<double>() - p0;
            acc.first += d;
            acc.second += d * d.transpose();
          }
          return acc;
        },
        [](const Sum& x, const Sum& y) { return Sum(x.first + y.first, x.second + y.second); });
    const double m = double(usable.size());
    const V3 mean = sum.first / m;
    const Eigen::Matrix3d cov = sum.second - m * mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    const V3 ev = es.eigenvalues();  // ascending
    if (!(ev(1) > 1e-12 * ev(2))) {
      // Collinear at this scale: truly on a line, or a few far points (distant clusters,
      // outliers) make the rest look like one; the message gives both numbers.
      const V3 axis = es.eigenvectors().col(2), centre = p0 + mean;
      double across = 0;
      for (size_t t = 0; t < usable.size(); ++t) {
        const V3 d = pos[usable[t]].cast<double>() - centre;
        across = std::max(across, (d - d.dot(axis) * axis).norm());
      }
      throw std::invalid_argument("ball_pivoting: the points are collinear at this scale: they span " + fmt(diag) +
                                  " but lie within " + fmt(across) +
                                  " of one line (no surface to mesh; if that is far outliers or distant "
                                  "clusters, remove them first, e.g. with `outliers`, or mesh each cluster on its own)");
    }
  }

  // Radii.
  std::vector<double> radii;
  if (!options.radii_abs.empty()) {
    radii = options.radii_abs;
  } else {
    if (options.radii.empty()) throw std::invalid_argument("ball_pivoting: expected at least one radius, got none");
    for (double k : options.radii)
      if (!(std::isfinite(k) && k > 0))
        throw std::invalid_argument("ball_pivoting: radii (multiples of the mean spacing) must be > 0, got " + fmt(k));
  }
  timer.lap("setup");
  {  // r on a subsample (enough for a unit of length), duplicates ignored (they are skipped below)
    SpacingOptions so;
    so.max_queries = 20000;
    so.ignore_duplicates = true;
    if ((Eigen::Index)usable.size() == n) {
      rep.mean_spacing = mean_spacing(P, so);
    } else {
      RowMatX3f U(usable.size(), 3);
      for (size_t t = 0; t < usable.size(); ++t) U.row(t) = P.row(usable[t]);
      rep.mean_spacing = mean_spacing(U, so);
    }
  }
  timer.lap("mean spacing");
  if (radii.empty())
    for (double k : options.radii) radii.push_back(k * rep.mean_spacing);
  for (size_t p = 0; p < radii.size(); ++p) {
    const double r = radii[p];
    if (!(std::isfinite(r) && r > 0))
      throw std::invalid_argument("ball_pivoting: radii must be > 0, got " + fmt(r));
    if (p > 0 && !(r > radii[p - 1]))
      throw std::invalid_argument("ball_pivoting: radii must be strictly increasing, got " + fmt(radii[p - 1]) +
                                  " then " + fmt(r));
    if (r > diag)
      throw std::invalid_argument("ball_pivoting: radius " + fmt(r) + " is larger than the bounding box diagonal " +
                                  fmt(diag));
    if (r < 1e-6 * diag)
      throw std::invalid_argument("ball_pivoting: radius " + fmt(r) + " is below 1e-6 of the bounding box diagonal " +
                                  fmt(diag) + " (float precision)");
    if (r > 100.0 * rep.mean_spacing)
      throw std::invalid_argument("ball_pivoting: radius " + fmt(r) + " is " + fmt(r / rep.mean_spacing) +
                                  " times the mean spacing r = " + fmt(rep.mean_spacing) +
                                  "; at most 100r is supported (downsample the cloud instead)");
  }
  if (radii.size() > 32)
    throw std::invalid_argument("ball_pivoting: at most 32 radii (passes), got " + std::to_string(radii.size()));
  rep.radii = radii;
  if (options.min_component_faces < 0)
    throw std::invalid_argument("ball_pivoting: min_component_faces must be >= 0, got " +
                                std::to_string(options.min_component_faces));

  // Slabs along the longest axis at quantiles of the points, at least 4 * the largest radius wide.
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  Vec<double> cuts;
  if (options.points_per_block > 0) {
    const long long want = std::clamp<long long>((long long)usable.size() / options.points_per_block, 1, 512);
    const size_t samples = std::min<size_t>(usable.size(), 100000);
    Vec<double> coord(samples);
    for (size_t s = 0; s < samples; ++s) coord[s] = pos[usable[s * usable.size() / samples]][axis];
    std::sort(coord.begin(), coord.end());
    const double min_width = 4.0 * radii.back();
    double last = lo[axis];
    for (long long b = 1; b < want; ++b) {
      const double c = coord[size_t(b * samples / want)];
      if (c - last >= min_width && hi[axis] - c >= min_width) {
        cuts.push_back(c);
        last = c;
      }
    }
  }
  const int blocks = int(cuts.size()) + 1;
  rep.blocks = blocks;
  timer.lap("slabs cut");
  // Internal numbering: usable points by slab, then in Morton order of cells of the first ball's
  // size, so the per-point arrays are read with spatial locality (the input order may be random).
  const size_t nu = usable.size();
  struct Ordered {
    int32_t block;
    uint64_t morton;
    int32_t idx;
    bool operator<(const Ordered& o) const {
      return block != o.block ? block < o.block : (morton != o.morton ? morton < o.morton : idx < o.idx);
    }
  };
  Vec<Ordered> ord(nu);
  {
    const double inv = 1.0 / (2.0 * radii.front());
    tbb::parallel_for(size_t(0), nu, [&](size_t t) {
      const int32_t i = usable[t];
      uint64_t m = 0;
      for (int a = 0; a < 3; ++a) {
        uint64_t c = uint64_t(std::clamp((pos[i][a] - lo[a]) * inv, 0.0, double((1 << 21) - 1)));
        for (int bit = 0; bit < 21; ++bit) m |= ((c >> bit) & 1ull) << (3 * bit + a);
      }
      const int b = int(std::upper_bound(cuts.begin(), cuts.end(), pos[i][axis]) - cuts.begin());
      ord[t] = {b, m, i};
    });
    tbb::parallel_sort(ord.begin(), ord.end());
  }
  Vec<int32_t> original(nu);
  Vec<Eigen::Vector3f> ipos(nu), inrm(nu);
  Vec<int16_t> block_of(nu);
  Vec<std::pair<int32_t, int32_t>> block_range(blocks, {0, 0});
  tbb::parallel_for(size_t(0), nu, [&](size_t t) {
    original[t] = ord[t].idx;
    ipos[t] = pos[ord[t].idx];
    inrm[t] = nrm[ord[t].idx];
    block_of[t] = int16_t(ord[t].block);
    if (t == 0 || ord[t].block != ord[t - 1].block) block_range[ord[t].block].first = int32_t(t);
    if (t + 1 == nu || ord[t].block != ord[t + 1].block) block_range[ord[t].block].second = int32_t(t + 1);
  });
  Vec<Ordered>().swap(ord);
  Vec<Eigen::Vector3f>().swap(pos);
  Vec<Eigen::Vector3f>().swap(nrm);
  Vec<int32_t> all(nu);
  std::iota(all.begin(), all.end(), 0);
  timer.lap("reorder");

  // One arena per slab for its edge table and the first pass's face list and queue.
  Vec<Arena> arenas(blocks);
  size_t arena_bytes = 0;
  auto slab_points = [&](int b) { return size_t(block_range[b].second - block_range[b].first); };
  for (int b = 0; b < blocks; ++b) {
    const size_t pts = slab_points(b);
    arenas[b].size = EdgeTable::reserve_bytes(3 * pts + 16) + (2 * pts + 64) * sizeof(std::array<int32_t, 3>) +
                     (pts / 4 + 8192) * sizeof(EdgeRef) + 256;
    arenas[b].size = (arenas[b].size + 63) / 64 * 64;  // slices stay aligned
    arena_bytes += arenas[b].size;
  }
  HugeAlloc<char> arena_alloc;
  std::unique_ptr<char, std::function<void(char*)>> arena_mem(
      arena_alloc.allocate(arena_bytes), [&](char* p) { arena_alloc.deallocate(p, arena_bytes); });
  for (size_t b = 0, off = 0; b < size_t(blocks); off += arenas[b].size, ++b) arenas[b].base = arena_mem.get() + off;
  Mesher mesher(ipos, inrm, block_of, blocks, options.min_normal_dot);  // after the arenas: freed first
  for (int b = 0; b < blocks; ++b) mesher.table(b).reserve(3 * slab_points(b) + 16, &arenas[b]);
  Vec<std::array<int32_t, 3>> faces;
  Vec<int32_t> pinched;
  const int passes = int(radii.size());
  const int wave = std::max(8, 8 * tbb::this_task_arena::max_concurrency());
  Grid grid;
  faces.reserve(2 * nu + nu / 8 + 64);  // about 2 per point on a closed surface: no regrowth
  timer.lap("mesher");
  for (int pass = 0; pass < passes; ++pass) {
    const double rho = radii[pass];
    grid.build(ipos, all, 2.0 * rho, lo);
    mesher.set_pass(pass, rho, &grid);
    timer.lap("grid");
    const size_t before = faces.size();
    Vec<Region> regions(blocks);
    // Slabs in parallel: each touches only its own points and edges, so the result does not
    // depend on the schedule. Waves let progress be reported on this thread.
    for (int b0 = 0; b0 < blocks; b0 += wave) {
      const int b1 = std::min(blocks, b0 + wave);
      tbb::parallel_for(b0, b1, [&](int b) {
        Region& rg = regions[b];
        rg.lo = rg.hi = blocks > 1 ? b : -1;
        const size_t pts = slab_points(b);
        rg.faces = AVec<std::array<int32_t, 3>>(ArenaAlloc<std::array<int32_t, 3>>(&arenas[b]));
        rg.queue = AVec<EdgeRef>(ArenaAlloc<EdgeRef>(&arenas[b]));
        rg.faces.reserve(pass == 0 ? 2 * pts + 64 : pts / 4 + 64);
        rg.queue.reserve(pass == 0 ? pts / 4 + 8192 : pts / 8 + 1024);
        if (pass > 0) {
          mesher.reopen(rg, b);
          mesher.expand(rg);
        }
        for (int32_t p = block_range[b].first; p < block_range[b].second; ++p) mesher.seed(rg, p);
      }, tbb::simple_partitioner());
      report_progress(progress, (pass + 0.8f * float(b1) / float(blocks)) / float(passes));
    }
    Vec<Deferred> pending;
    Vec<DeferredSeed> pending_seeds;
    auto collect = [&](Vec<Region>& done) {
      size_t total = faces.size();
      for (Region& rg : done) total += rg.faces.size();
      faces.reserve(total + total / 16);
      for (Region& rg : done) {
        faces.insert(faces.end(), rg.faces.begin(), rg.faces.end());
        rg.faces.clear();
        rg.faces.shrink_to_fit();
        pinched.insert(pinched.end(), rg.pinched.begin(), rg.pinched.end());
        pending.insert(pending.end(), rg.deferred.begin(), rg.deferred.end());
        pending_seeds.insert(pending_seeds.end(), rg.deferred_seeds.begin(), rg.deferred_seeds.end());
      }
    };
    collect(regions);
    timer.lap("slabs");
    if (blocks > 1) {
      // Stitch the borders like a checkerboard: border b (slabs b and b + 1) for even b in
      // parallel, then for odd b. Borders of one parity share no slab, so no point or edge,
      // and each takes its work from `pending` in a fixed order: the schedule changes nothing.
      // What needs three slabs is left to a final sequential stitch.
      for (int parity = 0; parity < 2; ++parity) {
        Vec<int> borders;
        for (int b = parity; b + 1 < blocks; b += 2) borders.push_back(b);
        Vec<Region> st(borders.size());
        Vec<Vec<size_t>> take(borders.size()), take_seeds(borders.size());
        Vec<uint8_t> handled(pending.size(), 0), handled_seeds(pending_seeds.size(), 0);
        for (size_t d = 0; d < pending.size(); ++d)
          if (pending[d].hi == pending[d].lo + 1 && pending[d].lo % 2 == parity) {
            take[size_t(pending[d].lo / 2)].push_back(d);
            handled[d] = 1;
          }
        for (size_t d = 0; d < pending_seeds.size(); ++d)
          if (pending_seeds[d].hi == pending_seeds[d].lo + 1 && pending_seeds[d].lo % 2 == parity) {
            take_seeds[size_t(pending_seeds[d].lo / 2)].push_back(d);
            handled_seeds[d] = 1;
          }
        tbb::parallel_for(size_t(0), borders.size(), [&](size_t t) {
          Region& rg = st[t];
          rg.lo = borders[t];
          rg.hi = borders[t] + 1;
          if (pass > 0) mesher.reopen(rg, mesher.border_table(borders[t]));
          for (size_t d : take[t]) {
            Edge& e = mesher.edge(pending[d].ref);
            if (e.state == kStitch) {
              e.state = kActive;
              rg.queue.push_back(pending[d].ref);
            }
          }
          mesher.expand(rg);
          for (size_t d : take_seeds[t]) mesher.seed(rg, pending_seeds[d].p);
        }, tbb::simple_partitioner());
        size_t keep = 0;
        for (size_t d = 0; d < pending.size(); ++d)
          if (!handled[d]) pending[keep++] = pending[d];
        pending.resize(keep);
        keep = 0;
        for (size_t d = 0; d < pending_seeds.size(); ++d)
          if (!handled_seeds[d]) pending_seeds[keep++] = pending_seeds[d];
        pending_seeds.resize(keep);
        collect(st);
        report_progress(progress, (pass + 0.8f + 0.05f * float(parity + 1)) / float(passes));
      }
      Region last;  // unrestricted
      if (pass > 0) mesher.reopen(last, mesher.stitch_table());
      for (const Deferred& d : pending) {
        Edge& e = mesher.edge(d.ref);
        if (e.state == kStitch) {
          e.state = kActive;
          last.queue.push_back(d.ref);
        }
      }
      mesher.expand(last);
      for (const DeferredSeed& d : pending_seeds) mesher.seed(last, d.p);
      faces.insert(faces.end(), last.faces.begin(), last.faces.end());
      pinched.insert(pinched.end(), last.pinched.begin(), last.pinched.end());
      if (std::getenv("RQ_BPA_TIMING"))
        std::fprintf(stderr, "bpa final stitch: %zu fronts, %zu seeds, %zu faces\n", pending.size(),
                     pending_seeds.size(), last.faces.size());
    }
    timer.lap("stitch");
    rep.faces_per_pass.push_back((long long)(faces.size() - before));
    report_progress(progress, (pass + 0.95f) / float(passes));
  }
  rep.passes = passes;

  // Clean-up: pinched vertices, small components; then boundary count.
  // The slabs' arena is free now (the edge tables are not read again): the clean-up's buffers
  // reuse its pages instead of faulting in fresh ones.
  Arena reuse{arena_mem.get(), arena_bytes, 0};
  Vec<uint8_t> alive(faces.size(), 1);
  VertexFaces vf(&reuse);
  rep.nonmanifold_faces_removed = split_pinched_vertices(faces, alive, nu, vf, std::move(pinched));
  timer.lap("pinched vertices");
  const size_t nf = faces.size();
  AVec<int32_t> adj(3 * nf, -1, ArenaAlloc<int32_t>(&reuse));  // face across each edge (a->b is answered by b->a)
  tbb::parallel_for(size_t(0), nf, [&](size_t f) {
    if (!alive[f]) return;
    for (int s = 0; s < 3; ++s)
      adj[3 * f + s] = face_with(vf, faces, faces[f][(s + 1) % 3], faces[f][s], int32_t(f));
  });
  if (options.min_component_faces > 1) {
    Vec<int32_t> comp(nf, -1);
    Vec<int32_t> stack;
    Vec<int32_t> members;
    for (size_t f0 = 0; f0 < nf; ++f0) {
      if (!alive[f0] || comp[f0] >= 0) continue;
      members.clear();
      stack.push_back(int32_t(f0));
      comp[f0] = int32_t(f0);
      while (!stack.empty()) {
        const int32_t f = stack.back();
        stack.pop_back();
        members.push_back(f);
        for (int s = 0; s < 3; ++s) {
          const int32_t g = adj[3 * f + s];
          if (g >= 0 && comp[g] < 0) {
            comp[g] = int32_t(f0);
            stack.push_back(g);
          }
        }
      }
      if ((long long)members.size() < options.min_component_faces) {
        ++rep.dropped_components;
        rep.dropped_component_faces += (long long)members.size();
        for (int32_t f : members) alive[f] = 0;
      }
    }
  }
  const long long boundary = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, nf, 1 << 14), 0LL,
      [&](const tbb::blocked_range<size_t>& r, long long acc) {
        for (size_t f = r.begin(); f < r.end(); ++f)
          if (alive[f])
            for (int s = 0; s < 3; ++s) {
              const int32_t g = adj[3 * f + s];
              if (g < 0 || !alive[g]) ++acc;
            }
        return acc;
      },
      std::plus<long long>());
  AVec<int64_t> row_of(nf + 1, 0, ArenaAlloc<int64_t>(&reuse));  // output row of each alive face
  for (size_t f = 0; f < nf; ++f) row_of[f + 1] = row_of[f] + alive[f];
  const long long kept = row_of[nf];
  rep.boundary_edges = boundary;
  timer.lap("components, boundary");
  rep.faces = kept;
  result.faces.resize(kept, 3);
  detail::advise_huge_pages(result.faces.data(), size_t(kept) * 3 * sizeof(int32_t));
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 1 << 14), [&](const auto& r) {
    for (size_t f = r.begin(); f < r.end(); ++f)
      if (alive[f])
        for (int s = 0; s < 3; ++s) result.faces(row_of[f], s) = original[faces[f][s]];
  });
  {  // vf lists the faces left by the vertex split; later drops only remove whole components
    Vec<uint8_t> vused(nu, 0);
    for (size_t f = 0; f < nf; ++f)
      if (alive[f]) vused[faces[f][0]] = vused[faces[f][1]] = vused[faces[f][2]] = 1;
    rep.unused_points = n - (long long)std::count(vused.begin(), vused.end(), uint8_t(1));
  }
  if (kept == 0) {
    rep.message = "no triangle found: the smallest ball (radius " + fmt(radii.front()) +
                  ") fits no three points with agreeing normals; mean spacing r = " + fmt(rep.mean_spacing) +
                  " (try larger radii)";
  } else if (rep.unused_points > n / 2) {
    rep.message = "more than half of the points are no vertex of the mesh: compare the radii with the mean "
                  "spacing r = " + fmt(rep.mean_spacing) + " (a ball much larger than the spacing rests on the "
                  "outermost noisy points only; one smaller than the gaps falls through them)";
  }
  report_progress(progress, 1.f);
  return result;
}

}  // namespace rq
