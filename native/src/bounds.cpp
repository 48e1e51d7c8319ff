#include "reliquary/bounds.h"

#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace rq {

Bounds bounds(const Eigen::Ref<const RowMatX3f>& P) {
  struct Acc {
    float lo[3], hi[3];
    Eigen::Index finite = 0;
  };
  const float inf = std::numeric_limits<float>::infinity();
  Acc empty{{inf, inf, inf}, {-inf, -inf, -inf}, 0};
  const float* data = P.data();
  Acc all = tbb::parallel_reduce(
      tbb::blocked_range<Eigen::Index>(0, P.rows(), 1 << 16), empty,
      [&](const tbb::blocked_range<Eigen::Index>& r, Acc a) {
        for (Eigen::Index i = r.begin(); i < r.end(); ++i) {
          const float* p = data + 3 * i;
          if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))) continue;
          for (int k = 0; k < 3; ++k) {
            a.lo[k] = p[k] < a.lo[k] ? p[k] : a.lo[k];
            a.hi[k] = p[k] > a.hi[k] ? p[k] : a.hi[k];
          }
          ++a.finite;
        }
        return a;
      },
      [](Acc a, const Acc& b) {
        for (int k = 0; k < 3; ++k) {
          a.lo[k] = std::min(a.lo[k], b.lo[k]);
          a.hi[k] = std::max(a.hi[k], b.hi[k]);
        }
        a.finite += b.finite;
        return a;
      });
  Bounds out;
  out.finite = all.finite;
  if (all.finite) {
    out.min = Eigen::Vector3f(all.lo[0], all.lo[1], all.lo[2]);
    out.max = Eigen::Vector3f(all.hi[0], all.hi[1], all.hi[2]);
  }
  return out;
}

}  // namespace rq
