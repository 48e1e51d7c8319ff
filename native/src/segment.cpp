#include "reliquary/segment.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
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
}  // namespace

Segmentation segment(const Eigen::Ref<const RowMatX3f>& P,
                     const std::vector<SegmentComponent>& components, const SegmentOptions& options) {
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
  tbb::combinable<std::vector<int64_t>> counts([&] { return std::vector<int64_t>(K + 1, 0); });
  const HalfSpace* hs = planes.data();
  const size_t* fk = first.data();
  report_progress(options.progress, 0.f);
  for (Eigen::Index b0 = 0; b0 < np; b0 += kBlock) {
    const Eigen::Index b1 = std::min(np, b0 + kBlock);
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(b0, b1, 1 << 14),
                      [&](const tbb::blocked_range<Eigen::Index>& r) {
                        std::vector<int64_t>& c = counts.local();
                        for (Eigen::Index i = r.begin(); i != r.end(); ++i) {
                          const double x = P(i, 0), y = P(i, 1), z = P(i, 2);
                          int label = 0;
                          for (int k = 0; k < K && !label; ++k) {
                            bool in = true;
                            for (size_t j = fk[k]; j < fk[k + 1] && in; ++j)
                              in = hs[j].nx * x + hs[j].ny * y + hs[j].nz * z >= hs[j].c;
                            if (in) label = k + 1;
                          }
                          out.labels[i] = label;
                          ++c[label];
                        }
                      });
    report_progress(options.progress, float(b1) / float(np));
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
