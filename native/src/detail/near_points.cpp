#include "detail/near_points.h"

#include <nanoflann.hpp>
#include <tbb/parallel_for.h>

namespace rq::detail {

namespace {
struct CloudAdaptor {
  const float* data;
  size_t n;
  size_t kdtree_get_point_count() const { return n; }
  float kdtree_get_pt(size_t i, size_t d) const { return data[3 * i + d]; }
  template <class B>
  bool kdtree_get_bbox(B&) const { return false; }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>, CloudAdaptor, 3>;
}  // namespace

std::vector<uint8_t> has_point_within(const Eigen::Ref<const RowMatX3f>& cloud_in,
                                      const Eigen::Ref<const RowMatX3f>& queries, float radius,
                                      const ProgressCallback& progress) {
  std::vector<uint8_t> out(size_t(queries.rows()), 0);
  if (cloud_in.rows() == 0 || queries.rows() == 0) return out;
  RowMatX3f cloud = cloud_in;
  CloudAdaptor a{cloud.data(), size_t(cloud.rows())};
  Tree tree(3, a, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  const float r2 = radius * radius;
  const Eigen::Index n = queries.rows(), block = std::max<Eigen::Index>(1 << 16, n / 50);
  for (Eigen::Index b0 = 0; b0 < n; b0 += block) {
    const Eigen::Index b1 = std::min(n, b0 + block);
    tbb::parallel_for(b0, b1, [&](Eigen::Index i) {
      const float q[3] = {queries(i, 0), queries(i, 1), queries(i, 2)};
      size_t idx;
      float d2;
      nanoflann::KNNResultSet<float> rs(1);
      rs.init(&idx, &d2);
      tree.findNeighbors(rs, q, nanoflann::SearchParams(32, 0.f, true));
      out[size_t(i)] = rs.size() > 0 && d2 <= r2;
    });
    report_progress(progress, float(b1) / float(n));
  }
  return out;
}

}  // namespace rq::detail
