#include "detail/global_offset.h"

#include <algorithm>
#include <cmath>

namespace rq::detail {

Eigen::Vector3d choose_offset(const std::vector<Eigen::Vector3d>& samples, const ReadOptions& o) {
  if (o.offset) return *o.offset;
  std::vector<double> axis[3];
  for (const Eigen::Vector3d& p : samples)
    if (p.allFinite())
      for (int a = 0; a < 3; ++a) axis[a].push_back(p[a]);
  if (axis[0].empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d median;
  for (int a = 0; a < 3; ++a) {
    auto mid = axis[a].begin() + axis[a].size() / 2;
    std::nth_element(axis[a].begin(), mid, axis[a].end());
    median[a] = *mid;
  }
  if (median.cwiseAbs().maxCoeff() <= o.auto_offset_above) return Eigen::Vector3d::Zero();
  // Round to 100 m so reported offsets are readable and local coordinates stay small.
  return (median / 100.0).array().round().matrix() * 100.0;
}

}  // namespace rq::detail
