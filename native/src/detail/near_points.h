// Fixed-radius "is any cloud point near" queries (nanoflann k-d tree; private to the library).
#pragma once
#include <cstdint>
#include <vector>

#include "reliquary/types.h"

namespace rq::detail {

// out[i] = 1 when some row of `cloud` lies within `radius` of queries.row(i). Parallel (TBB).
std::vector<uint8_t> has_point_within(const Eigen::Ref<const RowMatX3f>& cloud,
                                      const Eigen::Ref<const RowMatX3f>& queries, float radius,
                                      const ProgressCallback& progress = {});

}  // namespace rq::detail
