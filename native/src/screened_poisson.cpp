// Screened Poisson reconstruction (Kazhdan & Hoppe 2013) on a brick-sparse octree of trilinear
// B-splines, cascadic conjugate gradients, marching-tetrahedra extraction. See the header.
#include "reliquary/screened_poisson.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "detail/point_grid.h"
#include "detail/point_search.h"

namespace rq {

namespace {

constexpr int kB = 8;             // nodes per brick side
constexpr int kBS = kB * kB * kB; // nodes per brick
constexpr int kP = kB + 2;        // padded side (one node each way)
constexpr int kPS = kP * kP * kP;
constexpr int kMinDepth = 2;      // the coarsest level solved
constexpr uint8_t kExists = 1, kFixed = 2;

inline int pad_index(int a, int b, int c) { return a + kP * (b + kP * c); }

// Morton key of a cell (up to 21 bits per axis).
inline uint64_t spread3(uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}
inline uint64_t morton(uint32_t i, uint32_t j, uint32_t k) { return spread3(i) | spread3(j) << 1 | spread3(k) << 2; }

// Samples aggregated per cell of a level (Kazhdan & Hoppe aggregate per octree node too).
struct CellSample {
  uint64_t key = 0;        // Morton key of the cell
  int32_t c[3] = {0, 0, 0};
  double w = 0;            // area weight (finest cell area per occupied finest cell)
  double count = 0;        // input points
  double pos[3] = {0, 0, 0};   // weighted mean position, unit-cube coordinates
  double nrm[3] = {0, 0, 0};   // mean unit normal (finest level only)
};

// A cell's sample as seen from one brick: its lower corner in padded node coordinates.
struct BrickSample {
  uint16_t cell;  // pad_index of the cell's lower corner (0..8 per axis)
  float w, count;
  float l[3];     // position inside the cell, [0, 1]
  float n[3];
};

struct Level {
  int d = 0, n = 0;   // depth, cells per axis (nodes 0..n)
  double h = 1;       // cell side, unit cube
  int nb = 0;         // bricks per axis
  bool full = false;
  std::vector<int32_t> table;   // nb^3 -> active brick index or -1
  std::vector<int32_t> bricks;  // active brick linear ids, ascending
  std::vector<uint8_t> flag;    // per slot
  std::vector<float> u, b, x;   // per slot: chi, right-hand side, correction of this level
  std::vector<CellSample> cells;
  std::vector<uint32_t> bs_start;
  std::vector<BrickSample> bs;

  size_t slots() const { return bricks.size() * kBS; }
  void brick_origin(int32_t lin, int o[3]) const {
    o[0] = kB * (lin % nb);
    o[1] = kB * ((lin / nb) % nb);
    o[2] = kB * (lin / (nb * nb));
  }
  int32_t brick_at(int bi, int bj, int bk) const {
    if (bi < 0 || bj < 0 || bk < 0 || bi >= nb || bj >= nb || bk >= nb) return -1;
    return table[size_t(bi) + size_t(nb) * (size_t(bj) + size_t(nb) * size_t(bk))];
  }
  // Slot of node (i, j, k) or -1 when outside the domain or the active bricks.
  int64_t slot(int i, int j, int k) const {
    if (i < 0 || j < 0 || k < 0 || i > n || j > n || k > n) return -1;
    const int32_t b = brick_at(i >> 3, j >> 3, k >> 3);
    if (b < 0) return -1;
    return int64_t(b) * kBS + (i & 7) + kB * ((j & 7) + kB * (k & 7));
  }
  float value(const std::vector<float>& v, int i, int j, int k) const {
    const int64_t s = slot(i, j, k);
    return s < 0 ? 0.f : v[size_t(s)];
  }
};

// 1D integrals of hat functions phi_idx and phi_{idx+o} on nodes 0..n, spacing h.
inline double mass1(int idx, int o, int n, double h) {
  if (idx + o < 0 || idx + o > n) return 0;
  if (o != 0) return h / 6;
  return (idx == 0 || idx == n) ? h / 3 : 2 * h / 3;
}
inline double stiff1(int idx, int o, int n, double h) {
  if (idx + o < 0 || idx + o > n) return 0;
  if (o != 0) return -1 / h;
  return (idx == 0 || idx == n) ? 1 / h : 2 / h;
}
inline double grad1(int idx, int o, int n) {  // integral of phi_idx' phi_{idx+o}
  if (idx + o < 0 || idx + o > n) return 0;
  if (o == 1) return -0.5;
  if (o == -1) return 0.5;
  return idx == 0 ? -0.5 : (idx == n ? 0.5 : 0.0);
}

struct Stencils {
  float K[27], D[3][27];  // interior-node Laplacian and divergence stencils
};

void node_stencils(int const idx[3], int n, double h, float K[27], float D[3][27]) {
  for (int c = -1, o = 0; c <= 1; ++c)
    for (int b = -1; b <= 1; ++b)
      for (int a = -1; a <= 1; ++a, ++o) {
        const int off[3] = {a, b, c};
        double m[3], k[3], g[3];
        for (int t = 0; t < 3; ++t) {
          m[t] = mass1(idx[t], off[t], n, h);
          k[t] = stiff1(idx[t], off[t], n, h);
          g[t] = grad1(idx[t], off[t], n);
        }
        K[o] = float(k[0] * m[1] * m[2] + m[0] * k[1] * m[2] + m[0] * m[1] * k[2]);
        if (D) {
          D[0][o] = float(g[0] * m[1] * m[2]);
          D[1][o] = float(m[0] * g[1] * m[2]);
          D[2][o] = float(m[0] * m[1] * g[2]);
        }
      }
}

// stencil index o = (a+1) + 3 (b+1) + 9 (c+1) -> padded index delta
#define RQ_SO(o) (((o) % 3 - 1) + kP * (((o) / 3) % 3 - 1) + kP * kP * ((o) / 9 - 1))
constexpr int kStencilOffset[27] = {RQ_SO(0),  RQ_SO(1),  RQ_SO(2),  RQ_SO(3),  RQ_SO(4),  RQ_SO(5),  RQ_SO(6),
                                    RQ_SO(7),  RQ_SO(8),  RQ_SO(9),  RQ_SO(10), RQ_SO(11), RQ_SO(12), RQ_SO(13),
                                    RQ_SO(14), RQ_SO(15), RQ_SO(16), RQ_SO(17), RQ_SO(18), RQ_SO(19), RQ_SO(20),
                                    RQ_SO(21), RQ_SO(22), RQ_SO(23), RQ_SO(24), RQ_SO(25), RQ_SO(26)};
#undef RQ_SO
inline int stencil_offset(int o) { return kStencilOffset[o]; }

// Copies v over brick `bi` and its one-node rim into a 10^3 buffer (0 outside active bricks).
void gather(const Level& L, const std::vector<float>& v, size_t bi, float* buf) {
  int o[3];
  L.brick_origin(L.bricks[bi], o);
  int32_t nbr[27];
  for (int c = 0; c < 3; ++c)
    for (int b = 0; b < 3; ++b)
      for (int a = 0; a < 3; ++a)
        nbr[a + 3 * (b + 3 * c)] = L.brick_at(o[0] / kB + a - 1, o[1] / kB + b - 1, o[2] / kB + c - 1);
  // the brick itself: rows of 8
  if (nbr[13] >= 0) {
    const float* src = &v[size_t(nbr[13]) * kBS];
    for (int c = 0; c < kB; ++c)
      for (int b = 0; b < kB; ++b) std::copy(src + kB * (b + kB * c), src + kB * (b + kB * c) + kB, buf + pad_index(1, b + 1, c + 1));
  }
  for (int c = 0; c < kP; ++c) {
    const int zc = c == 0 ? 0 : (c == kP - 1 ? 2 : 1), lz = (c + kB - 1) & 7;
    for (int b = 0; b < kP; ++b) {
      const int yc = b == 0 ? 0 : (b == kP - 1 ? 2 : 1), ly = (b + kB - 1) & 7;
      const bool inner = zc == 1 && yc == 1;
      for (int a = 0; a < kP; a += (inner && a == 0) ? kP - 1 : 1) {
        const int xc = a == 0 ? 0 : (a == kP - 1 ? 2 : 1), lx = (a + kB - 1) & 7;
        const int32_t nb = nbr[xc + 3 * (yc + 3 * zc)];
        buf[pad_index(a, b, c)] = nb < 0 ? 0.f : v[size_t(nb) * kBS + lx + kB * (ly + kB * lz)];
      }
    }
  }
}

inline void corner_weights(const float l[3], float w[8]) {
  for (int q = 0; q < 8; ++q)
    w[q] = ((q & 1) ? l[0] : 1 - l[0]) * ((q & 2) ? l[1] : 1 - l[1]) * ((q & 4) ? l[2] : 1 - l[2]);
}
inline int corner_pad(int q) { return (q & 1) + kP * (((q >> 1) & 1) + kP * ((q >> 2) & 1)); }

// Calls f(s, t) for each corner t of the sample's cell whose node lies inside the sample's brick
// (s: the node's slot in the brick, 0..kBS-1); the other corners belong to neighbouring bricks,
// which hold their own copy of the sample.
template <class F>
inline void for_brick_corners(const BrickSample& sm, F&& f) {
  const int ca = sm.cell % kP, cb = (sm.cell / kP) % kP, cc = sm.cell / (kP * kP);
  for (int t = 0; t < 8; ++t) {
    const int lx = ca + (t & 1) - 1, ly = cb + ((t >> 1) & 1) - 1, lz = cc + ((t >> 2) & 1) - 1;
    if (lx < 0 || ly < 0 || lz < 0 || lx >= kB || ly >= kB || lz >= kB) continue;
    f(lx + kB * (ly + kB * lz), t);
  }
}

// Calls f(slot, i, j, k) for every existing node of level L: slot indexes L's per-slot arrays,
// (i, j, k) is the node's grid index. Bricks run in parallel; f may write only its own slot.
template <class F>
void for_each_node(const Level& L, F&& f) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, L.bricks.size()), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t bi = r.begin(); bi != r.end(); ++bi) {
      int o[3];
      L.brick_origin(L.bricks[bi], o);
      for (int s = 0; s < kBS; ++s)
        if (L.flag[bi * kBS + s] & kExists)
          f(bi * kBS + s, o[0] + s % kB, o[1] + (s / kB) % kB, o[2] + s / (kB * kB));
    }
  });
}

// Splats every sample of level L trilinearly onto its cell's nodes: add(slot, sample, weight),
// slot indexing L's per-slot arrays. Bricks run in parallel; each writes only its own slots.
template <class Add>
void splat_samples(const Level& L, Add&& add) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, L.bricks.size()), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t bi = r.begin(); bi != r.end(); ++bi)
      for (uint32_t q = L.bs_start[bi]; q < L.bs_start[bi + 1]; ++q) {
        const BrickSample& sm = L.bs[q];
        float w[8];
        corner_weights(sm.l, w);
        for_brick_corners(sm, [&](int s, int t) { add(bi * kBS + s, sm, w[t]); });
      }
  });
}

// y = A x on the free nodes of level L (A = Laplacian + screening), 0 on the others.
void apply(const Level& L, const Stencils& S, double alpha, const std::vector<float>& x, std::vector<float>& y) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, L.bricks.size()), [&](const tbb::blocked_range<size_t>& r) {
    std::vector<float> buf(kPS);
    float out[kBS];
    float K[27];
    for (size_t bi = r.begin(); bi != r.end(); ++bi) {
      gather(L, x, bi, buf.data());
      int o[3];
      L.brick_origin(L.bricks[bi], o);
      const uint8_t* fl = &L.flag[bi * kBS];
      for (int lz = 0; lz < kB; ++lz)
        for (int ly = 0; ly < kB; ++ly)
          for (int lx = 0; lx < kB; ++lx) {
            const int s = lx + kB * (ly + kB * lz);
            out[s] = 0.f;
            if (fl[s] != kExists) continue;
            const int idx[3] = {o[0] + lx, o[1] + ly, o[2] + lz};
            const float* k = S.K;
            if (idx[0] == 0 || idx[1] == 0 || idx[2] == 0 || idx[0] == L.n || idx[1] == L.n || idx[2] == L.n) {
              node_stencils(idx, L.n, L.h, K, nullptr);
              k = K;
            }
            const float* c = &buf[pad_index(lx + 1, ly + 1, lz + 1)];
            float acc = 0.f;
            for (int t = 0; t < 27; ++t) acc += k[t] * c[stencil_offset(t)];
            out[s] = acc;
          }
      if (alpha > 0) {
        for (uint32_t q = L.bs_start[bi]; q < L.bs_start[bi + 1]; ++q) {
          const BrickSample& sm = L.bs[q];
          float w[8];
          corner_weights(sm.l, w);
          float chi = 0.f;
          for (int t = 0; t < 8; ++t) chi += w[t] * buf[sm.cell + corner_pad(t)];
          const float val = float(alpha) * sm.w * chi;
          for_brick_corners(sm, [&](int s, int t) {
            if (fl[s] == kExists) out[s] += val * w[t];
          });
        }
      }
      std::copy(out, out + kBS, &y[bi * kBS]);
    }
  });
}

// Dot product in a fixed order (per-brick partial sums, then a sequential sum).
double dot(const Level& L, const std::vector<float>& a, const std::vector<float>& b) {
  std::vector<double> part(L.bricks.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, L.bricks.size()), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t bi = r.begin(); bi != r.end(); ++bi) {
      double s = 0;
      for (size_t q = bi * kBS; q < (bi + 1) * kBS; ++q) s += double(a[q]) * double(b[q]);
      part[bi] = s;
    }
  });
  double s = 0;
  for (double v : part) s += v;
  return s;
}

template <class F>
void for_slots(const Level& L, F&& f) {  // f(slot range begin, end)
  tbb::parallel_for(tbb::blocked_range<size_t>(0, L.bricks.size()), [&](const tbb::blocked_range<size_t>& r) {
    f(r.begin() * kBS, r.end() * kBS);
  });
}

// Interpolation of a trilinear cell at half-steps: o = 0 lo, 2 hi, 1 the midpoint. Written so
// that a node shared by cells gets the same bits from each (it only reads the shared corners).
inline float sel(float lo, float hi, int o) { return o == 0 ? lo : (o == 2 ? hi : 0.5f * (lo + hi)); }
inline float subdivide(const float f[8], int a, int b, int c) {
  float ey[2];
  for (int z = 0; z < 2; ++z) {
    const float e0 = sel(f[0 + 4 * z], f[1 + 4 * z], a), e1 = sel(f[2 + 4 * z], f[3 + 4 * z], a);
    ey[z] = sel(e0, e1, b);
  }
  return sel(ey[0], ey[1], c);
}

struct VertRec {
  uint64_t key;
  float p[3];  // unit-cube coordinates
};
struct TriRec {
  uint64_t k[3];
};
struct Output {
  std::vector<VertRec> verts;
  std::vector<TriRec> tris;
};

// The six Kuhn tetrahedra of a cube (all share the diagonal 0-7): consistent across neighbours.
constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

class Extractor {
 public:
  Extractor(const std::vector<Level>& levels, int D, bool tetrahedra)
      : levels_(levels), D_(D), n_(levels[size_t(D)].n), tetrahedra_(tetrahedra) {}

  void visit(int d, int i, int j, int k, const float f[8], Output& out) const {
    if (d == D_) {
      if (tetrahedra_) emit(i, j, k, f, out);
      else emit_cube(i, j, k, f, out);
      return;
    }
    const Level& F = levels_[size_t(d + 1)];
    bool neg = false, pos = false;
    for (int t = 0; t < 8; ++t) (f[t] < 0.f ? neg : pos) = true;
    const bool active = has_active(F, 2 * i, 2 * j, 2 * k);
    if (!active && !(neg && pos)) return;
    float g[27];
    for (int c = 0; c < 3; ++c)
      for (int b = 0; b < 3; ++b)
        for (int a = 0; a < 3; ++a) {
          float v = subdivide(f, a, b, c);
          if (active) v += F.value(F.x, 2 * i + a, 2 * j + b, 2 * k + c);
          g[a + 3 * (b + 3 * c)] = v;
        }
    for (int q = 0; q < 8; ++q) {
      const int qa = q & 1, qb = (q >> 1) & 1, qc = (q >> 2) & 1;
      float h[8];
      for (int t = 0; t < 8; ++t) h[t] = g[(qa + (t & 1)) + 3 * ((qb + ((t >> 1) & 1)) + 3 * (qc + ((t >> 2) & 1)))];
      visit(d + 1, 2 * i + qa, 2 * j + qb, 2 * k + qc, h, out);
    }
  }

 private:
  // Any node of level F in the node box [i0, i0 + 2]^3 inside an active brick?
  static bool has_active(const Level& F, int i0, int j0, int k0) {
    for (int bk = k0 >> 3; bk <= std::min(k0 + 2, F.n) >> 3; ++bk)
      for (int bj = j0 >> 3; bj <= std::min(j0 + 2, F.n) >> 3; ++bj)
        for (int bi = i0 >> 3; bi <= std::min(i0 + 2, F.n) >> 3; ++bi)
          if (F.brick_at(bi, bj, bk) >= 0) return true;
    return false;
  }

  uint64_t key(int i, int j, int k, int lo, int dir) const {
    const uint64_t m = uint64_t(n_) + 1;
    const uint64_t x = uint64_t(i + (lo & 1)), y = uint64_t(j + ((lo >> 1) & 1)), z = uint64_t(k + ((lo >> 2) & 1));
    return ((x + m * (y + m * z)) << 3) | uint64_t(dir);
  }

  void emit(int i, int j, int k, const float f[8], Output& out) const {
    bool neg = false, pos = false;
    for (int t = 0; t < 8; ++t) (f[t] < 0.f ? neg : pos) = true;
    if (!(neg && pos)) return;
    uint64_t done = 0;  // corner pairs whose vertex is already recorded
    for (const auto& tet : kTets) {
      int in[4], outv[4], ni = 0, no = 0;
      for (int t = 0; t < 4; ++t) (f[tet[t]] < 0.f ? in[ni++] : outv[no++]) = tet[t];
      if (ni == 0 || no == 0) continue;
      // Crossing edges as (inside corner, outside corner), in cyclic order for the quad.
      int e[4][2], ne = 0;
      if (ni == 1) {
        for (int t = 0; t < 3; ++t) { e[ne][0] = in[0]; e[ne][1] = outv[t]; ++ne; }
      } else if (no == 1) {
        for (int t = 0; t < 3; ++t) { e[ne][0] = in[t]; e[ne][1] = outv[0]; ++ne; }
      } else {
        const int q[4][2] = {{in[0], outv[0]}, {in[0], outv[1]}, {in[1], outv[1]}, {in[1], outv[0]}};
        for (int t = 0; t < 4; ++t) { e[t][0] = q[t][0]; e[t][1] = q[t][1]; }
        ne = 4;
      }
      uint64_t keys[4];
      double mid[4][3];
      for (int t = 0; t < ne; ++t) {
        const int a = e[t][0], b = e[t][1];
        const int lo = ((a & b) == a) ? a : b, hi = lo == a ? b : a;
        keys[t] = key(i, j, k, lo, hi ^ lo);
        for (int ax = 0; ax < 3; ++ax) mid[t][ax] = 0.5 * (((a >> ax) & 1) + ((b >> ax) & 1));
        const int bit = lo * 8 + hi;
        if (!(done >> bit & 1)) {
          done |= uint64_t(1) << bit;
          const float t01 = f[lo] / (f[lo] - f[hi]);
          VertRec v;
          v.key = keys[t];
          const int base[3] = {i, j, k};
          for (int ax = 0; ax < 3; ++ax)
            v.p[ax] = float((double(base[ax] + ((lo >> ax) & 1)) + double(t01) * (((hi ^ lo) >> ax) & 1)) / n_);
          out.verts.push_back(v);
        }
      }
      // Outward = from the inside corners towards the outside ones.
      double dir[3] = {0, 0, 0};
      for (int t = 0; t < no; ++t)
        for (int ax = 0; ax < 3; ++ax) dir[ax] += double((outv[t] >> ax) & 1) / no;
      for (int t = 0; t < ni; ++t)
        for (int ax = 0; ax < 3; ++ax) dir[ax] -= double((in[t] >> ax) & 1) / ni;
      auto push = [&](int a, int b, int c) {
        const double u[3] = {mid[b][0] - mid[a][0], mid[b][1] - mid[a][1], mid[b][2] - mid[a][2]};
        const double w[3] = {mid[c][0] - mid[a][0], mid[c][1] - mid[a][1], mid[c][2] - mid[a][2]};
        const double nx = u[1] * w[2] - u[2] * w[1], ny = u[2] * w[0] - u[0] * w[2], nz = u[0] * w[1] - u[1] * w[0];
        TriRec tr;
        if (nx * dir[0] + ny * dir[1] + nz * dir[2] >= 0) tr = {{keys[a], keys[b], keys[c]}};
        else tr = {{keys[a], keys[c], keys[b]}};
        out.tris.push_back(tr);
      };
      push(0, 1, 2);
      if (ne == 4) push(0, 2, 3);
    }
  }

  // Marching cubes with faces resolved by the asymptotic decider (Nielson & Hamann 1991): each
  // cube face is cut into segments by its own four values only, so the two cells sharing it cut
  // it alike; the segments of a cell close into cycles (every crossed edge starts one segment and
  // ends another), each fanned into triangles. Every mesh edge lies on one cube face or inside one
  // cell, so it has exactly two triangles: watertight and edge-manifold, with about a third of
  // the six-tetrahedra triangles. A vertex is recorded only by the cell owning its edge (the cell
  // where the edge runs along its low corner), or by the cell itself at the domain's far side.
  void emit_cube(int i, int j, int k, const float f[8], Output& out) const {
    bool neg = false, pos = false;
    for (int t = 0; t < 8; ++t) (f[t] < 0.f ? neg : pos) = true;
    if (!(neg && pos)) return;
    // edge id = 4 * axis + (index of the low corner among the 4 with that axis bit clear)
    auto edge_id = [](int lo, int axis) {
      const int b = (axis + 1) % 3, c = (axis + 2) % 3;
      return 4 * axis + ((lo >> b) & 1) + 2 * ((lo >> c) & 1);
    };
    int next[12];
    for (int e = 0; e < 12; ++e) next[e] = -1;
    int edge_lo[12], edge_axis[12];
    for (int axis = 0; axis < 3; ++axis) {
      const int b = (axis + 1) % 3, c = (axis + 2) % 3;
      for (int q = 0; q < 4; ++q) {
        const int lo = ((q & 1) << b) | (((q >> 1) & 1) << c);
        edge_lo[4 * axis + q] = lo;
        edge_axis[4 * axis + q] = axis;
      }
    }
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        const int b = std::min((axis + 1) % 3, (axis + 2) % 3), c = std::max((axis + 1) % 3, (axis + 2) % 3);
        // the face's corners in cyclic order (b, c) = (0,0) (1,0) (1,1) (0,1)
        int q[4];
        for (int t = 0; t < 4; ++t) {
          const int ub = (t == 1 || t == 2) ? 1 : 0, uc = t >= 2 ? 1 : 0;
          q[t] = (side << axis) | (ub << b) | (uc << c);
        }
        float v[4];
        bool in[4];
        for (int t = 0; t < 4; ++t) v[t] = f[q[t]], in[t] = v[t] < 0.f;
        int fe[4];  // face edge t joins q[t] and q[t + 1]
        int ncross = 0;
        for (int t = 0; t < 4; ++t) {
          const int a = q[t], z = q[(t + 1) & 3];
          const int ax = (a ^ z) == (1 << b) ? b : c;
          fe[t] = in[t] != in[(t + 1) & 3] ? edge_id(a & z, ax) : -1;
          ncross += fe[t] >= 0;
        }
        if (ncross == 0) continue;
        // segments as (face edge s, face edge e) around the corners they cut off
        int seg[2][2], ns = 0;
        if (ncross == 2) {
          int a = -1, z = -1;
          for (int t = 0; t < 4; ++t)
            if (fe[t] >= 0) (a < 0 ? a : z) = t;
          seg[0][0] = a, seg[0][1] = z, ns = 1;
        } else {
          // q0, q2 on one side, q1, q3 on the other; the saddle of the bilinear face decides
          // which pair is joined across the face
          const double den = double(v[0]) + v[2] - v[1] - v[3];
          const double saddle = (double(v[0]) * v[2] - double(v[1]) * v[3]) / den;
          const bool saddle_in = saddle < 0.0;
          // corners cut off: those of the sign the saddle does not have
          const bool cut_even = in[0] != saddle_in;  // cut off q0 and q2
          if (cut_even) seg[0][0] = 3, seg[0][1] = 0, seg[1][0] = 1, seg[1][1] = 2;
          else seg[0][0] = 0, seg[0][1] = 1, seg[1][0] = 2, seg[1][1] = 3;
          ns = 2;
        }
        const double nf[3] = {axis == 0 ? (side ? 1. : -1.) : 0., axis == 1 ? (side ? 1. : -1.) : 0.,
                              axis == 2 ? (side ? 1. : -1.) : 0.};
        for (int sgi = 0; sgi < ns; ++sgi) {
          const int ta = seg[sgi][0], tz = seg[sgi][1];
          // the corners between face edges ta and tz (cyclically after ta up to tz) form one group
          double g_in[3] = {0, 0, 0}, g_out[3] = {0, 0, 0};
          int n_in = 0, n_out = 0;
          for (int t = 0; t < 4; ++t) {
            const bool grp = ((t - ta - 1 + 8) & 3) < ((tz - ta + 8) & 3);  // t in ta+1 .. tz
            // the group's corners go with corner ta+1's sign, the others with the other sign
            double* g = (grp == in[(ta + 1) & 3]) ? g_in : g_out;
            for (int ax = 0; ax < 3; ++ax) g[ax] += double((q[t] >> ax) & 1);
            (g == g_in ? n_in : n_out) += 1;
          }
          double d[3];
          for (int ax = 0; ax < 3; ++ax) d[ax] = g_out[ax] / std::max(n_out, 1) - g_in[ax] / std::max(n_in, 1);
          const double T[3] = {d[1] * nf[2] - d[2] * nf[1], d[2] * nf[0] - d[0] * nf[2], d[0] * nf[1] - d[1] * nf[0]};
          const int ea = fe[ta], ez = fe[tz];
          double dir = 0;
          for (int ax = 0; ax < 3; ++ax) {
            const double pa = ax == edge_axis[ea] ? 0.5 : double((edge_lo[ea] >> ax) & 1);
            const double pz = ax == edge_axis[ez] ? 0.5 : double((edge_lo[ez] >> ax) & 1);
            dir += (pz - pa) * T[ax];
          }
          if (dir >= 0) next[ea] = ez;
          else next[ez] = ea;
        }
      }
    // vertices of the crossed edges (recorded by the cell owning the edge)
    uint64_t keys[12];
    float vpos[12][3];
    int faces_of[12];  // bit 2 axis + side for each of the two cube faces the edge lies on
    for (int e = 0; e < 12; ++e) {
      if (next[e] < 0) continue;
      const int lo = edge_lo[e], axis = edge_axis[e], hi = lo | (1 << axis);
      const int b = (axis + 1) % 3, c = (axis + 2) % 3;
      faces_of[e] = (1 << (2 * b + ((lo >> b) & 1))) | (1 << (2 * c + ((lo >> c) & 1)));
      keys[e] = key(i, j, k, lo, 1 << axis);
      const float t01 = f[lo] / (f[lo] - f[hi]);
      const int base[3] = {i, j, k};
      for (int ax = 0; ax < 3; ++ax)
        vpos[e][ax] = float((double(base[ax] + ((lo >> ax) & 1)) + (ax == axis ? double(t01) : 0.0)) / n_);
      const int oi = i + (lo & 1), oj = j + ((lo >> 1) & 1), ok = k + ((lo >> 2) & 1);
      if (lo == 0 || oi >= n_ || oj >= n_ || ok >= n_) {
        VertRec vr;
        vr.key = keys[e];
        std::copy(vpos[e], vpos[e] + 3, vr.p);
        out.verts.push_back(vr);
      }
    }
    // Cycles, triangulated without a chord between two vertices on one cube face (the cell
    // across that face could draw the same chord: an edge of four triangles): a fan from a
    // vertex that shares no face with the others it joins, else a vertex at the cycle's centre.
    bool used[12] = {};
    int ncycle = 0;
    for (int e0 = 0; e0 < 12; ++e0) {
      if (next[e0] < 0 || used[e0]) continue;
      int cyc[12], nc = 0;
      for (int e = e0; !used[e] && nc < 12; e = next[e]) {
        used[e] = true;
        cyc[nc++] = e;
        if (next[e] < 0) break;  // cannot happen: every crossed edge starts and ends a segment
      }
      const int cycle = ncycle++;
      if (nc < 3) continue;
      int apex = -1;
      for (int a = 0; a < nc && apex < 0; ++a) {
        bool ok = true;
        for (int t = 2; t + 1 < nc && ok; ++t) ok = !(faces_of[cyc[a]] & faces_of[cyc[(a + t) % nc]]);
        if (ok) apex = a;
      }
      if (apex >= 0) {
        for (int t = 1; t + 1 < nc; ++t)
          out.tris.push_back({{keys[cyc[apex]], keys[cyc[(apex + t) % nc]], keys[cyc[(apex + t + 1) % nc]]}});
        continue;
      }
      // the centre: keyed by the cell's low corner with a direction code no edge uses (0, 3, 5,
      // 6: a cell has at most four cycles)
      constexpr int kFree[4] = {0, 3, 5, 6};
      VertRec vr;
      const uint64_t m = uint64_t(n_) + 1;
      vr.key = ((uint64_t(i) + m * (uint64_t(j) + m * uint64_t(k))) << 3) | uint64_t(kFree[cycle & 3]);
      for (int ax = 0; ax < 3; ++ax) {
        double sum = 0;
        for (int t = 0; t < nc; ++t) sum += vpos[cyc[t]][ax];
        vr.p[ax] = float(sum / nc);
      }
      out.verts.push_back(vr);
      for (int t = 0; t < nc; ++t) out.tris.push_back({{keys[cyc[t]], keys[cyc[(t + 1) % nc]], vr.key}});
    }
  }

  const std::vector<Level>& levels_;
  int D_, n_;
  bool tetrahedra_;
};

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("screened_poisson: " + what);
}

}  // namespace

ScreenedPoissonResult screened_poisson(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const RowMatX3f>& N,
                                       const Eigen::Ref<const RowMatX3u8>& C, const ScreenedPoissonOptions& opt,
                                       const ProgressCallback& progress) {
  // ---- validation
  const Eigen::Index np = P.rows();
  require(np >= 1, "expected at least 1 point, got 0");
  require(N.rows() == np, "normals: expected (" + std::to_string(np) + ", 3) like the positions, got (" +
                              std::to_string(N.rows()) + ", 3)");
  require(C.rows() == 0 || C.rows() == np, "colors: expected (" + std::to_string(np) + ", 3) or (0, 3), got (" +
                                               std::to_string(C.rows()) + ", 3)");
  require(opt.spacing >= 0 && std::isfinite(opt.spacing), "spacing must be >= 0 and finite, got " + std::to_string(opt.spacing));
  require(opt.spacing > 0 || (opt.depth >= 1 && opt.depth <= 11), "depth must be in 1..11, got " + std::to_string(opt.depth));
  require(opt.scale >= 1 && std::isfinite(opt.scale), "scale must be >= 1, got " + std::to_string(opt.scale));
  require(opt.point_weight >= 0 && std::isfinite(opt.point_weight), "point_weight must be >= 0, got " + std::to_string(opt.point_weight));
  require(opt.band >= 1 && opt.band <= 8, "band must be in 1..8, got " + std::to_string(opt.band));
  require(opt.iterations >= 1 && opt.full_iterations >= 1, "iterations must be >= 1");
  require(opt.tolerance >= 0, "tolerance must be >= 0");
  require(opt.trim_quantile >= 0 && opt.trim_quantile < 1, "trim_quantile must be in [0, 1), got " + std::to_string(opt.trim_quantile));
  require(opt.trim_sample_quantile >= 0 && opt.trim_sample_quantile < 1,
          "trim_sample_quantile must be in [0, 1), got " + std::to_string(opt.trim_sample_quantile));
  require(opt.trim_density >= 0, "trim_density must be >= 0, got " + std::to_string(opt.trim_density));
  require(opt.trim_distance >= 0 && std::isfinite(opt.trim_distance),
          "trim_distance must be >= 0 and finite, got " + std::to_string(opt.trim_distance));
  report_progress(progress, 0.f);

  // ---- bounding cube
  Eigen::Array3d lo = Eigen::Array3d::Constant(INFINITY), hi = Eigen::Array3d::Constant(-INFINITY);
  long long bad_normals = 0;
  for (Eigen::Index i = 0; i < np; ++i) {
    const Eigen::Array3d p = P.row(i).transpose().cast<double>().array();
    if (!p.allFinite()) throw std::invalid_argument("screened_poisson: positions must be finite, row " + std::to_string(i) + " is not");
    lo = lo.min(p);
    hi = hi.max(p);
    const Eigen::Vector3f n = N.row(i).transpose();
    if (!n.allFinite() || n.squaredNorm() == 0.f) ++bad_normals;
  }
  require(bad_normals < np, "every normal is zero or not finite; expected oriented points");
  const double extent = std::max((hi - lo).maxCoeff(), 1e-12);
  const double side = extent * opt.scale;
  const Eigen::Array3d origin = 0.5 * (lo + hi) - 0.5 * side;
  int D = opt.depth;
  if (opt.spacing > 0) {
    D = std::max(1, int(std::ceil(std::log2(side / opt.spacing) - 1e-9)));
    require(D <= 11, "spacing " + std::to_string(opt.spacing) + " needs depth " + std::to_string(D) +
                         " over a cube of side " + std::to_string(side) + "; at most depth 11 is supported");
  }
  const int dmin = std::min(kMinDepth, D);
  const int d0 = std::max(dmin, std::min(opt.full_depth, D));

  ScreenedPoissonResult res;
  ScreenedPoissonReport& rep = res.report;
  rep.depth = D;
  rep.cell = side / double(1 << D);
  rep.unusable_normals = bad_normals;
  rep.samples = np - bad_normals;

  std::vector<Level> levels(size_t(D + 1));
  for (int d = dmin; d <= D; ++d) {
    Level& L = levels[size_t(d)];
    L.d = d;
    L.n = 1 << d;
    L.h = 1.0 / L.n;
    L.nb = (L.n + 1 + kB - 1) / kB;
    L.full = d <= d0;
  }

  // ---- finest-level samples: points sorted by the Morton key of their cell
  {
    Level& L = levels[size_t(D)];
    const double inv = double(L.n) / side;
    std::vector<detail::KeyIndex> ki(static_cast<size_t>(np));
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, np), [&](const tbb::blocked_range<Eigen::Index>& r) {
      for (Eigen::Index i = r.begin(); i != r.end(); ++i) {
        uint32_t c[3];
        for (int a = 0; a < 3; ++a) {
          const double v = (double(P(i, a)) - origin[a]) * inv;
          c[a] = uint32_t(std::clamp(int64_t(std::floor(v)), int64_t(0), int64_t(L.n - 1)));
        }
        const Eigen::Vector3f n = N.row(i).transpose();
        const bool ok = n.allFinite() && n.squaredNorm() > 0.f;
        // unusable points get a key past every cell and are dropped after the sort
        ki[size_t(i)] = {ok ? morton(c[0], c[1], c[2]) : (uint64_t(1) << (3 * D)), uint32_t(i)};
      }
    });
    detail::radix_sort(ki, 3 * D + 1);
    report_progress(progress, 0.05f);
    std::vector<size_t> starts = detail::run_starts(ki);
    size_t runs = starts.size() - 1;
    while (runs > 0 && ki[starts[runs - 1]].key >> (3 * D)) --runs;
    L.cells.resize(runs);
    const double w = L.h * L.h;
    tbb::parallel_for(tbb::blocked_range<size_t>(0, runs), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t q = r.begin(); q != r.end(); ++q) {
        CellSample& s = L.cells[q];
        s.key = ki[starts[q]].key;
        double sp[3] = {0, 0, 0}, sn[3] = {0, 0, 0};
        for (size_t t = starts[q]; t < starts[q + 1]; ++t) {
          const uint32_t i = ki[t].index;
          const Eigen::Vector3f n = N.row(i).transpose().normalized();
          for (int a = 0; a < 3; ++a) {
            sp[a] += (double(P(i, a)) - origin[a]) / side;
            sn[a] += n[a];
          }
        }
        const double cnt = double(starts[q + 1] - starts[q]);
        s.count = cnt;
        s.w = w;
        for (int a = 0; a < 3; ++a) {
          s.pos[a] = sp[a] / cnt;
          s.nrm[a] = sn[a] / cnt;
        }
        const uint32_t i0 = ki[starts[q]].index;
        for (int a = 0; a < 3; ++a)
          s.c[a] = std::clamp(int32_t(std::floor((double(P(i0, a)) - origin[a]) * inv)), 0, L.n - 1);
      }
    });
    rep.sample_cells = (long long)runs;
  }
  // ---- coarser levels: merge the cells of the finer one (Morton parent = key >> 3)
  for (int d = D - 1; d >= dmin; --d) {
    const Level& F = levels[size_t(d + 1)];
    Level& L = levels[size_t(d)];
    std::vector<size_t> starts;
    for (size_t q = 0; q < F.cells.size(); ++q)
      if (q == 0 || (F.cells[q].key >> 3) != (F.cells[q - 1].key >> 3)) starts.push_back(q);
    starts.push_back(F.cells.size());
    L.cells.resize(starts.size() - 1);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, L.cells.size()), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t q = r.begin(); q != r.end(); ++q) {
        CellSample& s = L.cells[q];
        s.key = F.cells[starts[q]].key >> 3;
        for (size_t t = starts[q]; t < starts[q + 1]; ++t) {
          const CellSample& f = F.cells[t];
          s.w += f.w;
          s.count += f.count;
          for (int a = 0; a < 3; ++a) s.pos[a] += f.w * f.pos[a];
        }
        for (int a = 0; a < 3; ++a) {
          s.pos[a] /= s.w;
          s.c[a] = F.cells[starts[q]].c[a] >> 1;
        }
      }
    });
  }
  report_progress(progress, 0.1f);

  // ---- active bricks, finest first (a coarse level covers what its finer level prolongs from)
  for (int d = D; d >= dmin; --d) {
    Level& L = levels[size_t(d)];
    const size_t nb3 = size_t(L.nb) * L.nb * L.nb;
    std::vector<uint8_t> mark(nb3, L.full ? 1 : 0);
    auto mark_box = [&](int const a[3], int const b[3]) {
      int bl[3], bh[3];
      for (int t = 0; t < 3; ++t) {
        bl[t] = std::max(a[t], 0) >> 3;
        bh[t] = std::min(b[t], L.n) >> 3;
      }
      for (int z = bl[2]; z <= bh[2]; ++z)
        for (int y = bl[1]; y <= bh[1]; ++y)
          for (int x = bl[0]; x <= bh[0]; ++x) mark[size_t(x) + size_t(L.nb) * (size_t(y) + size_t(L.nb) * z)] = 1;
    };
    if (!L.full) {
      const int r = opt.band + 1;
      for (const CellSample& s : L.cells) {
        const int a[3] = {s.c[0] - r, s.c[1] - r, s.c[2] - r}, b[3] = {s.c[0] + 1 + r, s.c[1] + 1 + r, s.c[2] + 1 + r};
        mark_box(a, b);
      }
      if (d < D) {
        const Level& F = levels[size_t(d + 1)];
        for (int32_t lin : F.bricks) {
          int o[3];
          F.brick_origin(lin, o);
          const int a[3] = {o[0] / 2, o[1] / 2, o[2] / 2}, b[3] = {o[0] / 2 + 4, o[1] / 2 + 4, o[2] / 2 + 4};
          mark_box(a, b);
        }
      }
    }
    L.table.assign(nb3, -1);
    for (size_t q = 0; q < nb3; ++q)
      if (mark[q]) {
        L.table[q] = int32_t(L.bricks.size());
        L.bricks.push_back(int32_t(q));
      }
    // flags: existing nodes; on band levels, nodes next to an inactive brick stay fixed
    L.flag.assign(L.slots(), 0);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, L.bricks.size()), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t bi = r.begin(); bi != r.end(); ++bi) {
        int o[3];
        L.brick_origin(L.bricks[bi], o);
        for (int lz = 0; lz < kB; ++lz)
          for (int ly = 0; ly < kB; ++ly)
            for (int lx = 0; lx < kB; ++lx) {
              const int i = o[0] + lx, j = o[1] + ly, k = o[2] + lz;
              if (i > L.n || j > L.n || k > L.n) continue;
              uint8_t f = kExists;
              if (!L.full && (lx == 0 || ly == 0 || lz == 0 || lx == kB - 1 || ly == kB - 1 || lz == kB - 1)) {
                for (int c = -1; c <= 1 && !(f & kFixed); ++c)
                  for (int b = -1; b <= 1 && !(f & kFixed); ++b)
                    for (int a = -1; a <= 1; ++a) {
                      const int ii = i + a, jj = j + b, kk = k + c;
                      if (ii < 0 || jj < 0 || kk < 0 || ii > L.n || jj > L.n || kk > L.n) continue;
                      if (L.brick_at(ii >> 3, jj >> 3, kk >> 3) < 0) { f |= kFixed; break; }
                    }
              }
              L.flag[bi * kBS + lx + kB * (ly + kB * lz)] = f;
            }
      }
    });
    // samples per brick (a cell belongs to its own brick and, on a brick's low rim, to the next)
    std::vector<uint32_t> count(L.bricks.size() + 1, 0);
    auto for_cell_bricks = [&](const CellSample& s, auto&& f) {
      for (int z = 0; z < 2; ++z) {
        if (z && (s.c[2] & 7) != 7) continue;
        for (int y = 0; y < 2; ++y) {
          if (y && (s.c[1] & 7) != 7) continue;
          for (int x = 0; x < 2; ++x) {
            if (x && (s.c[0] & 7) != 7) continue;
            const int32_t b = L.brick_at((s.c[0] >> 3) + x, (s.c[1] >> 3) + y, (s.c[2] >> 3) + z);
            if (b >= 0) f(b, x, y, z);
          }
        }
      }
    };
    for (const CellSample& s : L.cells) for_cell_bricks(s, [&](int32_t b, int, int, int) { ++count[size_t(b) + 1]; });
    for (size_t q = 1; q < count.size(); ++q) count[q] += count[q - 1];
    L.bs_start = count;
    L.bs.resize(count.back());
    for (const CellSample& s : L.cells)
      for_cell_bricks(s, [&](int32_t b, int x, int y, int z) {
        BrickSample& t = L.bs[count[size_t(b)]++];
        const int pc[3] = {(s.c[0] & 7) + 1 - 8 * x, (s.c[1] & 7) + 1 - 8 * y, (s.c[2] & 7) + 1 - 8 * z};
        t.cell = uint16_t(pad_index(pc[0], pc[1], pc[2]));
        t.w = float(s.w);
        t.count = float(s.count);
        for (int a = 0; a < 3; ++a) {
          t.l[a] = float(std::clamp(s.pos[a] * L.n - s.c[a], 0.0, 1.0));
          t.n[a] = float(s.nrm[a]);
        }
      });
    rep.level_nodes.resize(size_t(D + 1), 0);
    long long nodes = 0;
    for (uint8_t f : L.flag) nodes += (f & kExists) ? 1 : 0;
    rep.level_nodes[size_t(d)] = nodes;
  }
  report_progress(progress, 0.15f);

  // ---- right-hand side: V splatted on the finest nodes, b = integral grad B_i . V, restricted
  {
    Level& L = levels[size_t(D)];
    std::vector<float> v[3];
    for (auto& a : v) a.assign(L.slots(), 0.f);
    const int smooth_passes = 1;  // 0 passes: 2x the mean error on a torus, with or without noise
    std::vector<float> tmp;
    if (smooth_passes > 0) tmp.assign(L.slots(), 0.f);
    const float inv_vol = float(double(L.n) * L.n * L.n);
    splat_samples(L, [&](size_t s, const BrickSample& sm, float w) {
      for (int a = 0; a < 3; ++a) v[a][s] += sm.w * sm.n[a] * w * inv_vol;
    });
    // V smoothed by [1 2 1] / 4 along each axis: the splat becomes a quadratic B-spline kernel
    // (three cells wide, like Kazhdan & Hoppe's degree-2 splat), which keeps cell-scale noise
    // of the points out of chi.
    for (int pass = 0; pass < smooth_passes; ++pass)
      for (int a = 0; a < 3; ++a) {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, L.bricks.size()), [&](const tbb::blocked_range<size_t>& r) {
        std::vector<float> buf(kPS);
        for (size_t bi = r.begin(); bi != r.end(); ++bi) {
            gather(L, v[a], bi, buf.data());
            for (int lz = 0; lz < kB; ++lz)
              for (int ly = 0; ly < kB; ++ly)
                for (int lx = 0; lx < kB; ++lx) {
                  const int c = pad_index(lx + 1, ly + 1, lz + 1);
                  float acc = 0.f;
                  for (int t = 0; t < 27; ++t) {
                    const int dx = t % 3 - 1, dy = (t / 3) % 3 - 1, dz = t / 9 - 1;
                    acc += float((dx ? 1 : 2) * (dy ? 1 : 2) * (dz ? 1 : 2)) * buf[c + stencil_offset(t)];
                  }
                  tmp[bi * kBS + lx + kB * (ly + kB * lz)] = acc / 64.f;
                }
        }
      });
      v[a].swap(tmp);
    }
    std::vector<float>().swap(tmp);
    L.b.assign(L.slots(), 0.f);
    float Kc[27], Dc[3][27];
    const int mid[3] = {1, 1, 1};
    node_stencils(mid, std::max(L.n, 2), L.h, Kc, Dc);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, L.bricks.size()), [&](const tbb::blocked_range<size_t>& r) {
      std::vector<float> buf[3];
      for (auto& bb : buf) bb.resize(kPS);
      float K[27], Dn[3][27];
      for (size_t bi = r.begin(); bi != r.end(); ++bi) {
        for (int a = 0; a < 3; ++a) gather(L, v[a], bi, buf[a].data());
        int o[3];
        L.brick_origin(L.bricks[bi], o);
        for (int lz = 0; lz < kB; ++lz)
          for (int ly = 0; ly < kB; ++ly)
            for (int lx = 0; lx < kB; ++lx) {
              const int s = lx + kB * (ly + kB * lz);
              if (!(L.flag[bi * kBS + s] & kExists)) continue;
              const int idx[3] = {o[0] + lx, o[1] + ly, o[2] + lz};
              const float(*Dp)[27] = Dc;
              if (idx[0] == 0 || idx[1] == 0 || idx[2] == 0 || idx[0] == L.n || idx[1] == L.n || idx[2] == L.n) {
                node_stencils(idx, L.n, L.h, K, Dn);
                Dp = Dn;
              }
              const int c = pad_index(lx + 1, ly + 1, lz + 1);
              float acc = 0.f;
              for (int t = 0; t < 27; ++t) {
                const int e = c + stencil_offset(t);
                acc += Dp[0][t] * buf[0][e] + Dp[1][t] * buf[1][e] + Dp[2][t] * buf[2][e];
              }
              L.b[bi * kBS + s] = acc;
            }
      }
    });
  }
  for (int d = D - 1; d >= dmin; --d) {
    const Level& F = levels[size_t(d + 1)];
    Level& L = levels[size_t(d)];
    L.b.assign(L.slots(), 0.f);
    for_each_node(L, [&](size_t slot, int I, int J, int K) {
      double acc = 0;
      for (int c = -1; c <= 1; ++c)
        for (int b = -1; b <= 1; ++b)
          for (int a = -1; a <= 1; ++a) {
            const int64_t fs = F.slot(2 * I + a, 2 * J + b, 2 * K + c);
            if (fs < 0) continue;
            const double w = (a ? 0.5 : 1.0) * (b ? 0.5 : 1.0) * (c ? 0.5 : 1.0);
            acc += w * F.b[size_t(fs)];
          }
      L.b[slot] = float(acc);
    });
  }
  report_progress(progress, 0.2f);

  // ---- cascadic solve, coarse to fine
  rep.level_iterations.assign(size_t(D + 1), 0);
  rep.level_residuals.assign(size_t(D + 1), 0.0);
  for (int d = dmin; d <= D; ++d) {
    Level& L = levels[size_t(d)];
    const size_t ns = L.slots();
    L.u.assign(ns, 0.f);
    if (d > dmin) {  // prolong the coarser chi onto every node of this level
      const Level& Cl = levels[size_t(d - 1)];
      for_each_node(L, [&](size_t slot, int i, int j, int k) {
        float f[8];
        for (int t = 0; t < 8; ++t)
          f[t] = Cl.value(Cl.u, (i >> 1) + (t & 1), (j >> 1) + ((t >> 1) & 1), (k >> 1) + ((t >> 2) & 1));
        L.u[slot] = subdivide(f, i & 1, j & 1, k & 1);
      });
    }
    float Kc[27];
    const int mid[3] = {1, 1, 1};
    node_stencils(mid, std::max(L.n, 2), L.h, Kc, nullptr);
    Stencils S;
    std::copy(Kc, Kc + 27, S.K);
    // Screening weight alpha 2^d at depth d (Kazhdan & Hoppe 2013, as PoissonRecon does): the
    // Laplacian term of a surface grows as 1/h (chi jumps by 1 across about one cell), the
    // screening term of the same surface does not, so a constant alpha fades with depth: at
    // depth 10 it was 1000x weaker than Open3D's and the thin bones and shelf edges were
    // smoothed away (F 0.50 against Open3D's 0.60 on a chapel crop at depth 8; equal with 2^d).
    const double alpha = opt.point_weight * double(int64_t(1) << d);
    // CG on the correction x (0 on the fixed nodes), chi = prolonged coarse chi + x
    std::vector<float> r(ns), q(ns);
    apply(L, S, alpha, L.u, q);
    for_slots(L, [&](size_t a, size_t b) {
      for (size_t s = a; s < b; ++s) r[s] = L.flag[s] == kExists ? L.b[s] - q[s] : 0.f;
    });
    std::vector<float>().swap(L.b);
    L.x.assign(ns, 0.f);
    std::vector<float> p = r;
    double rr = dot(L, r, r);
    const double rr0 = rr;
    const int iters = L.full ? opt.full_iterations : opt.iterations;
    int it = 0;
    const float base = 0.2f + 0.5f * float(d - dmin) / float(D - dmin + 1);
    const float span = 0.5f / float(D - dmin + 1);
    for (; it < iters && rr > 0 && rr > opt.tolerance * opt.tolerance * rr0; ++it) {
      report_progress(progress, base + span * float(it) / float(iters));
      apply(L, S, alpha, p, q);
      const double pq = dot(L, p, q);
      if (!(pq > 0)) break;
      const float a = float(rr / pq);
      for_slots(L, [&](size_t lo, size_t hi) {
        for (size_t s = lo; s < hi; ++s) {
          L.x[s] += a * p[s];
          r[s] -= a * q[s];
        }
      });
      const double rr1 = dot(L, r, r);
      const float beta = float(rr1 / rr);
      rr = rr1;
      for_slots(L, [&](size_t lo, size_t hi) {
        for (size_t s = lo; s < hi; ++s) p[s] = r[s] + beta * p[s];
      });
    }
    rep.level_iterations[size_t(d)] = it;
    rep.level_residuals[size_t(d)] = rr0 > 0 ? std::sqrt(rr / rr0) : 0.0;
    for_slots(L, [&](size_t lo, size_t hi) {
      for (size_t s = lo; s < hi; ++s) L.u[s] += L.x[s];
    });
    if (d <= d0) std::vector<float>().swap(L.x);  // the extraction reads chi at d0, corrections above
    if (d > dmin && d - 1 != d0) std::vector<float>().swap(levels[size_t(d - 1)].u);
  }
  report_progress(progress, 0.7f);

  // ---- iso value: the weighted mean of chi over the samples
  {
    const Level& L = levels[size_t(D)];
    double sw = 0, sv = 0;
    for (const CellSample& s : L.cells) {
      float f[8], w[8];
      for (int t = 0; t < 8; ++t) f[t] = L.value(L.u, s.c[0] + (t & 1), s.c[1] + ((t >> 1) & 1), s.c[2] + ((t >> 2) & 1));
      const float l[3] = {float(s.pos[0] * L.n - s.c[0]), float(s.pos[1] * L.n - s.c[1]), float(s.pos[2] * L.n - s.c[2])};
      corner_weights(l, w);
      double chi = 0;
      for (int t = 0; t < 8; ++t) chi += double(w[t]) * f[t];
      sw += s.w;
      sv += s.w * chi;
    }
    rep.iso_value = sv / sw;
  }

  // ---- extraction: marching tetrahedra on the finest cells the octree descends to
  const Level& L0 = levels[size_t(d0)];
  const int n0 = L0.n;
  const size_t top = size_t(n0) * n0 * n0;
  std::vector<Output> outs(top);
  {
    Extractor ex(levels, D, opt.tetrahedra);
    const float iso = float(rep.iso_value);
    const size_t chunks = 32;
    for (size_t ch = 0; ch < chunks; ++ch) {
      report_progress(progress, 0.7f + 0.15f * float(ch) / float(chunks));
      const size_t a = top * ch / chunks, b = top * (ch + 1) / chunks;
      tbb::parallel_for(tbb::blocked_range<size_t>(a, b), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t c = r.begin(); c != r.end(); ++c) {
          const int i = int(c % n0), j = int((c / n0) % n0), k = int(c / (size_t(n0) * n0));
          float f[8];
          for (int t = 0; t < 8; ++t)
            f[t] = L0.value(L0.u, i + (t & 1), j + ((t >> 1) & 1), k + ((t >> 2) & 1)) - iso;
          ex.visit(d0, i, j, k, f, outs[c]);
        }
      });
    }
  }
  report_progress(progress, 0.85f);
  std::vector<size_t> voff(top + 1, 0), toff(top + 1, 0);
  for (size_t c = 0; c < top; ++c) {
    voff[c + 1] = voff[c] + outs[c].verts.size();
    toff[c + 1] = toff[c] + outs[c].tris.size();
  }
  std::vector<VertRec> verts(voff[top]);
  std::vector<TriRec> tris(toff[top]);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, top), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t c = r.begin(); c != r.end(); ++c) {
      std::copy(outs[c].verts.begin(), outs[c].verts.end(), verts.begin() + std::ptrdiff_t(voff[c]));
      std::copy(outs[c].tris.begin(), outs[c].tris.end(), tris.begin() + std::ptrdiff_t(toff[c]));
      std::vector<VertRec>().swap(outs[c].verts);
      std::vector<TriRec>().swap(outs[c].tris);
    }
  });
  std::vector<Output>().swap(outs);
  // Records of one edge carry identical positions (same node values), so any one will do.
  tbb::parallel_sort(verts.begin(), verts.end(), [](const VertRec& a, const VertRec& b) { return a.key < b.key; });
  verts.erase(std::unique(verts.begin(), verts.end(), [](const VertRec& a, const VertRec& b) { return a.key == b.key; }),
              verts.end());
  report_progress(progress, 0.9f);
  const Eigen::Index nv = Eigen::Index(verts.size()), nf = Eigen::Index(tris.size());
  RowMatX3f V(nv, 3);
  RowMatX3i F(nf, 3);
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, nv), [&](const tbb::blocked_range<Eigen::Index>& r) {
    for (Eigen::Index i = r.begin(); i != r.end(); ++i)
      for (int a = 0; a < 3; ++a) V(i, a) = float(origin[a] + side * double(verts[size_t(i)].p[a]));
  });
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, nf), [&](const tbb::blocked_range<Eigen::Index>& r) {
    for (Eigen::Index f = r.begin(); f != r.end(); ++f)
      for (int a = 0; a < 3; ++a) {
        const uint64_t k = tris[size_t(f)].k[a];
        const auto it = std::lower_bound(verts.begin(), verts.end(), k, [](const VertRec& v, uint64_t key) { return v.key < key; });
        F(f, a) = int32_t(it - verts.begin());
      }
  });
  std::vector<TriRec>().swap(tris);

  // ---- density: samples splatted trilinearly on the nodes of depth D-1, read at each vertex;
  // where no sample is that close, the splat of the next coarser level that has one, / 8 per
  // level (its nodes gather 8x the volume): the density decays smoothly away from the data.
  VecXf dens(nv);
  {
    const int dl = std::max(dmin, D - 1);
    std::vector<std::vector<float>> rho(size_t(dl + 1));
    for (int d = dmin; d <= dl; ++d) {
      const Level& L = levels[size_t(d)];
      std::vector<float>& rh = rho[size_t(d)];
      rh.assign(L.slots(), 0.f);
      splat_samples(L, [&](size_t s, const BrickSample& sm, float w) { rh[s] += sm.count * w; });
    }
    auto density_at = [&](const float p[3]) {  // p in unit-cube coordinates
      float s = 0.f, scale = 1.f;
      for (int d = dl; d >= dmin && s <= 0.f; --d, scale /= 8.f) {
        const Level& L = levels[size_t(d)];
        int c[3];
        float l[3], w[8];
        for (int a = 0; a < 3; ++a) {
          const double g = double(p[a]) * L.n;
          c[a] = std::clamp(int(std::floor(g)), 0, L.n - 1);
          l[a] = float(std::clamp(g - c[a], 0.0, 1.0));
        }
        corner_weights(l, w);
        float v = 0.f;
        for (int t = 0; t < 8; ++t)
          v += w[t] * L.value(rho[size_t(d)], c[0] + (t & 1), c[1] + ((t >> 1) & 1), c[2] + ((t >> 2) & 1));
        s = v * scale;
      }
      return s;
    };
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, nv), [&](const tbb::blocked_range<Eigen::Index>& r) {
      for (Eigen::Index i = r.begin(); i != r.end(); ++i) dens[i] = density_at(verts[size_t(i)].p);
    });
    // trim_sample_quantile: the density the data itself has, at the finest cells' mean sample
    // positions, each counting for its points; the threshold is its weighted quantile
    if (opt.trim_sample_quantile > 0) {
      const std::vector<CellSample>& cells = levels[size_t(D)].cells;
      std::vector<std::pair<float, double>> ds(cells.size());
      tbb::parallel_for(tbb::blocked_range<size_t>(0, cells.size()), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t q = r.begin(); q != r.end(); ++q) {
          const float p[3] = {float(cells[q].pos[0]), float(cells[q].pos[1]), float(cells[q].pos[2])};
          ds[q] = {density_at(p), cells[q].count};
        }
      });
      tbb::parallel_sort(ds.begin(), ds.end());
      double total = 0;
      for (const auto& e : ds) total += e.second;
      const double want = opt.trim_sample_quantile * total;
      double acc = 0;
      for (const auto& e : ds) {
        acc += e.second;
        if (acc >= want) {
          rep.sample_trim_threshold = double(e.first);
          break;
        }
      }
    }
  }
  std::vector<VertRec>().swap(verts);
  levels.clear();

  // ---- the nearest input point of every vertex: its colour, and its support for trim_distance
  std::vector<uint32_t> nearest;
  std::vector<float> nearest_d2;
  const bool want_colors = C.rows() > 0;
  if ((want_colors || opt.trim_distance > 0) && nv > 0) {
    RowMatX3f Pc = P;  // contiguous copy for the search engine
    auto search = detail::make_embree_search(Pc.data(), size_t(np));
    nearest.resize(size_t(nv));
    nearest_d2.resize(size_t(nv));
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, nv), [&](const tbb::blocked_range<Eigen::Index>& r) {
      for (Eigen::Index i = r.begin(); i != r.end(); ++i) {
        uint32_t idx = 0;
        float d2 = INFINITY;
        const float q[3] = {V(i, 0), V(i, 1), V(i, 2)};
        if (search->knn(q, 1, &idx, &d2) < 1) idx = 0, d2 = INFINITY;
        nearest[size_t(i)] = idx;
        nearest_d2[size_t(i)] = d2;
      }
    });
  }
  report_progress(progress, 0.93f);

  // ---- trimming by density (quantile, absolute) and by the distance to the nearest input point
  double thr = std::max(opt.trim_density, rep.sample_trim_threshold);
  if (opt.trim_quantile > 0 && nv > 0) {
    std::vector<float> sorted(dens.data(), dens.data() + nv);
    const size_t q = std::min(size_t(opt.trim_quantile * double(nv)), size_t(nv - 1));
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(q), sorted.end());
    thr = std::max(thr, double(sorted[q]));
  }
  rep.trim_threshold = thr;
  const double max_d2 = opt.trim_distance * opt.trim_distance;
  std::vector<int32_t> from;  // result vertex -> row of V
  if (thr > 0 || opt.trim_distance > 0) {
    std::vector<int32_t> remap(size_t(nv), -1);
    Eigen::Index kept = 0;
    for (Eigen::Index i = 0; i < nv; ++i) {
      const bool far = opt.trim_distance > 0 && double(nearest_d2[size_t(i)]) > max_d2;
      if (double(dens[i]) >= thr && !far) remap[size_t(i)] = int32_t(kept++);
      else rep.trimmed_by_distance += far;
    }
    Eigen::Index kf = 0;
    for (Eigen::Index f = 0; f < nf; ++f) {
      const int32_t a = remap[size_t(F(f, 0))], b = remap[size_t(F(f, 1))], c = remap[size_t(F(f, 2))];
      if (a < 0 || b < 0 || c < 0) continue;
      F(kf, 0) = a, F(kf, 1) = b, F(kf, 2) = c;
      ++kf;
    }
    // drop vertices no kept face uses
    std::vector<int32_t> used(size_t(kept), -1);
    for (Eigen::Index f = 0; f < kf; ++f)
      for (int a = 0; a < 3; ++a) used[size_t(F(f, a))] = 1;
    Eigen::Index nk = 0;
    RowMatX3f V2(kept, 3);
    VecXf d2(kept);
    for (Eigen::Index i = 0; i < nv; ++i) {
      const int32_t m = remap[size_t(i)];
      if (m < 0 || used[size_t(m)] < 0) continue;
      used[size_t(m)] = int32_t(nk);
      V2.row(nk) = V.row(i);
      d2[nk] = dens[i];
      from.push_back(int32_t(i));
      ++nk;
    }
    for (Eigen::Index f = 0; f < kf; ++f)
      for (int a = 0; a < 3; ++a) F(f, a) = used[size_t(F(f, a))];
    rep.trimmed_vertices = nv - nk;
    rep.trimmed_faces = nf - kf;
    res.vertices = V2.topRows(nk);
    res.density = d2.head(nk);
    res.faces = F.topRows(kf);
  } else {
    res.vertices = std::move(V);
    res.density = std::move(dens);
    res.faces = std::move(F);
  }
  report_progress(progress, 0.97f);

  // ---- colours: the nearest input point's
  if (want_colors) {
    const Eigen::Index nr = res.vertices.rows();
    res.colors.resize(nr, 3);
    for (Eigen::Index i = 0; i < nr; ++i)
      res.colors.row(i) = C.row(nearest[from.empty() ? size_t(i) : size_t(from[size_t(i)])]);
  } else {
    res.colors.resize(0, 3);
  }
  rep.vertices = res.vertices.rows();
  rep.faces = res.faces.rows();
  report_progress(progress, 1.f);
  return res;
}

}  // namespace rq
