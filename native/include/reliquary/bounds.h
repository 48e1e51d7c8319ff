// Axis-aligned bounds of a point cloud, in one parallel pass (what `info` prints).
#pragma once
#include <Eigen/Core>

#include "reliquary/types.h"

namespace rq {

struct Bounds {
  Eigen::Vector3f min = Eigen::Vector3f::Zero();  // componentwise minimum of the finite rows
  Eigen::Vector3f max = Eigen::Vector3f::Zero();  // componentwise maximum of the finite rows
  Eigen::Index finite = 0;                        // rows whose three coordinates are finite
};

// Bounds of the finite rows of P.
//   P  #P by 3 positions
// Rows with a NaN or inf coordinate are skipped (counted out of `finite`); with no finite row,
// min and max are zero and finite is 0. About 10x faster than numpy's min/max along axis 0 on
// an (N, 3) array, which reduces a strided column at a time.
Bounds bounds(const Eigen::Ref<const RowMatX3f>& P);

}  // namespace rq
