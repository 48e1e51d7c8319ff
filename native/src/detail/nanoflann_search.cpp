// nanoflann k-d tree behind rq::PointIndex.
#include <nanoflann.hpp>

#include <cmath>

#include "detail/point_search.h"

namespace rq::detail {

namespace {

struct Cloud {
  const float* p;
  std::size_t n;
  std::size_t kdtree_get_point_count() const { return n; }
  float kdtree_get_pt(std::size_t i, std::size_t d) const { return p[3 * i + d]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud, float, uint32_t>,
                                                 Cloud, 3, uint32_t>;

class NanoflannSearch final : public PointSearch {
 public:
  NanoflannSearch(const float* points, std::size_t n)
      : cloud_{points, n}, tree_(3, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    if (n) tree_.buildIndex();
  }

  int knn(const float* q, int k, uint32_t* indices, float* d2) const override {
    if (cloud_.n == 0) return 0;
    nanoflann::KNNResultSet<float, uint32_t, uint32_t> rs(static_cast<uint32_t>(k));
    rs.init(indices, d2);
    tree_.findNeighbors(rs, q, nanoflann::SearchParams());
    return static_cast<int>(rs.size());
  }

  void radius(const float* q, float r2, std::vector<std::pair<uint32_t, float>>& out) const override {
    out.clear();
    if (cloud_.n == 0) return;
    // nanoflann keeps d2 < radius; widen by one ulp so that d2 == r2 is kept, then filter.
    nanoflann::RadiusResultSet<float, uint32_t> rs(std::nextafter(r2, INFINITY), out);
    tree_.findNeighbors(rs, q, nanoflann::SearchParams(32, 0.f, false));
    std::size_t w = 0;
    for (const auto& e : out)
      if (e.second <= r2) out[w++] = e;
    out.resize(w);
  }

 private:
  Cloud cloud_;
  Tree tree_;
};

}  // namespace

std::unique_ptr<PointSearch> make_nanoflann_search(const float* points, std::size_t n) {
  return std::make_unique<NanoflannSearch>(points, n);
}

}  // namespace rq::detail
