#include "reliquary/segment.h"

#include "detail/huge_pages.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rq {

namespace {
constexpr Eigen::Index kBlock = Eigen::Index(1) << 22;  // points between progress reports

// Plane folded into "dot(p, n) >= c" with n = side·normal, c = side·(dot(q, normal) + offset):
// side·(dot(p - q, normal) - offset) >= 0, and negation is exact, so the test is the same.
struct HalfSpace {
  double nx, ny, nz, c;
};
// Bit j of mask[i] = point i kept by plane j. Cloned for AVX2 (4 doubles a lane, no FMA, so
// results are bit-identical to the default path).
__attribute__((target_clones("avx2", "default")))
void plane_masks(const float* row, Eigen::Index stride, int m, const HalfSpace* hs, int planes,
                 uint64_t* mask) {
  constexpr int kTile = 256;
  double x[kTile], y[kTile], z[kTile];
  for (int i = 0; i < m; ++i) {  // deinterleave to double so the plane loops vectorise
    x[i] = row[i * stride];
    y[i] = row[i * stride + 1];
    z[i] = row[i * stride + 2];
    mask[i] = 0;
  }
  for (int j = 0; j < planes; ++j) {
    const double nx = hs[j].nx, ny = hs[j].ny, nz = hs[j].nz, c = hs[j].c;
    for (int i = 0; i < m; ++i) mask[i] |= uint64_t(nx * x[i] + ny * y[i] + nz * z[i] >= c) << j;
  }
}

}  // namespace

Segmentation segment(const Eigen::Ref<const RowMatX3f>& P,
                     const std::vector<SegmentComponent>& components, const SegmentOptions& options,
    const ProgressCallback& progress) {
  if (components.size() > size_t(std::numeric_limits<int32_t>::max() - 1))
    throw std::invalid_argument("segment: too many components");
  std::vector<HalfSpace> planes;
  std::vector<size_t> first;  // component k uses planes[first[k], first[k+1])
  for (size_t k = 0; k < components.size(); ++k) {
    const std::string where = "segment: component " + std::to_string(k + 1);
    if (components[k].planes.empty()) throw std::invalid_argument(where + " has no planes");
    first.push_back(planes.size());
    for (size_t j = 0; j < components[k].planes.size(); ++j) {
      const CuttingPlane& pl = components[k].planes[j];
      const std::string at = where + ", plane " + std::to_string(j + 1);
      if (!pl.point.allFinite()) throw std::invalid_argument(at + ": point is not finite");
      if (!std::isfinite(pl.offset)) throw std::invalid_argument(at + ": offset is not finite");
      const double len = pl.normal.norm();
      if (!(len > 0) || !std::isfinite(len))
        throw std::invalid_argument(at + ": normal must be a non-zero finite vector");
      if (pl.side != 1 && pl.side != -1)
        throw std::invalid_argument(at + ": side must be +1 or -1, got " + std::to_string(pl.side));
      const Eigen::Vector3d n = pl.normal / len;
      const double s = pl.side;
      planes.push_back({s * n.x(), s * n.y(), s * n.z(), s * (n.dot(pl.point) + pl.offset)});
    }
  }
  first.push_back(planes.size());

  const Eigen::Index np = P.rows();
  const int K = int(components.size());
  Segmentation out;
  out.labels.resize(np);
  detail::advise_huge_pages(out.labels.data(), size_t(np) * sizeof(int32_t));
  tbb::combinable<std::vector<int64_t>> counts([&] { return std::vector<int64_t>(K + 1, 0); });
  const int J = int(planes.size());
  // Component masks over plane bits (up to 64 planes: one bit each, evaluated branch-free).
  std::vector<uint64_t> cmask(K, 0);
  for (int k = 0; k < K; ++k)
    for (size_t j = first[k]; j < first[k + 1]; ++j) cmask[k] |= uint64_t(1) << j;
  const auto label_range = [&](Eigen::Index b, Eigen::Index e, std::vector<int64_t>& c) {
    if (J > 64) {  // general path: first matching component, early exit
      for (Eigen::Index i = b; i != e; ++i) {
        const double x = P(i, 0), y = P(i, 1), z = P(i, 2);
        int label = 0;
        for (int k = 0; k < K && !label; ++k) {
          bool in = true;
          for (size_t j = first[k]; j < first[k + 1] && in; ++j)
            in = planes[j].nx * x + planes[j].ny * y + planes[j].nz * z >= planes[j].c;
          if (in) label = k + 1;
        }
        out.labels[i] = label;
        ++c[label];
      }
      return;
    }
    // Tiles of points: plane bits for the tile, then the first component whose bits are all set.
    constexpr int kTile = 256;  // as in plane_masks
    uint64_t mask[kTile];
    for (Eigen::Index t0 = b; t0 < e; t0 += kTile) {
      const int m = int(std::min<Eigen::Index>(kTile, e - t0));
      const float* row = P.data() + t0 * P.outerStride();
      plane_masks(row, P.outerStride(), m, planes.data(), J, mask);
      int32_t* lab = out.labels.data() + t0;
      for (int i = 0; i < m; ++i) {
        int32_t label = 0;
        for (int k = K - 1; k >= 0; --k) label = (mask[i] & cmask[k]) == cmask[k] ? k + 1 : label;
        lab[i] = label;
        ++c[label];
      }
    }
  };
  report_progress(progress, 0.f);
  for (Eigen::Index b0 = 0; b0 < np; b0 += kBlock) {
    const Eigen::Index b1 = std::min(np, b0 + kBlock);
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(b0, b1, 1 << 14),
                      [&](const tbb::blocked_range<Eigen::Index>& r) {
                        label_range(r.begin(), r.end(), counts.local());
                      });
    report_progress(progress, float(b1) / float(np));
  }
  out.counts.assign(K + 1, 0);
  counts.combine_each([&](const std::vector<int64_t>& c) {
    for (int k = 0; k <= K; ++k) out.counts[k] += c[k];
  });
  return out;
}

std::vector<std::vector<int64_t>> component_indices(const VecXi& labels, int num_components) {
  if (num_components < 0) throw std::invalid_argument("component_indices: num_components must be >= 0");
  std::vector<std::vector<int64_t>> out(num_components + 1);
  for (Eigen::Index i = 0; i < labels.size(); ++i) {
    const int l = labels[i];
    if (l < 0 || l > num_components)
      throw std::invalid_argument("component_indices: label " + std::to_string(l) + " at point " +
                                  std::to_string(i) + " is outside 0.." + std::to_string(num_components));
    out[l].push_back(i);
  }
  return out;
}

}  // namespace rq
