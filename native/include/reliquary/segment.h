// Coarse segmentation by multiple cutting planes (paper 3.2, Figs. 6, 7).
//
// A component is the intersection of half-spaces of several cutting planes. A plane (point q,
// unit normal n, offset d along n, keep side s = +1 or -1) keeps p when
//   s · (dot(p - q, n) - d) >= 0
// The offset moves the plane along its normal, as the paper does to reach the crania at the
// bottom of a shelf (Fig. 7a). Components are made disjoint by order: the first component whose
// planes all keep a point takes it.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "reliquary/types.h"

namespace rq {

struct CuttingPlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // same frame as the positions
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); // normalised on entry; must be non-zero
  double offset = 0;                                 // metres along the (unit) normal
  int side = +1;                                     // +1 keeps the normal side, -1 the other
};

struct SegmentComponent {
  std::vector<CuttingPlane> planes;  // at least one
};

struct SegmentOptions {
};

// Labels and sizes.
//   labels  #P int32: k in 1..K for the first component k (1-based, in input order) that keeps
//           the point, 0 for the remainder
//   counts  K + 1 point counts; counts[0] is the remainder
struct Segmentation {
  VecXi labels;
  std::vector<int64_t> counts;
};

// Segments P by components.
//   P  #P by 3 positions (local coordinates: give plane points in the same frame)
// Evaluated in double per point, in parallel; a non-finite position is kept by no plane, so it
// lands in the remainder (label 0). Throws std::invalid_argument for a component
// without planes, a zero/non-finite normal, a non-finite point/offset or side not +/-1; Cancelled.
Segmentation segment(const Eigen::Ref<const RowMatX3f>& P,
                     const std::vector<SegmentComponent>& components,
                     const SegmentOptions& options = {},
    const ProgressCallback& progress = {});

// Index lists from labels: result[k] holds the points labelled k (k = 0..num_components),
// ascending.
std::vector<std::vector<int64_t>> component_indices(const VecXi& labels, int num_components);

}  // namespace rq
