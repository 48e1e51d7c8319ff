// PCA pose adjustment (paper 3.2, after [LYZ06]): a frame whose x axis is the direction of
// largest variance of the cloud, so that walls and the bounding box line up with the axes.
#pragma once
#include <Eigen/Core>

#include "reliquary/types.h"

namespace rq {

struct PcaFrameOptions {
  // Keep z (TLS scans are levelled by the scanner's compensator) and only rotate about it:
  // x is the largest-variance direction of the xy projection, z stays (0, 0, 1).
  bool upright = false;
};

// The frame. rotation's rows are the new x, y, z axes (orthonormal, det +1), so
//   aligned = rotation * (p - center)      (numpy: (p - center) @ rotation.T)
// and matrix is the same map as a 4 by 4 homogeneous transform.
//
// Sign convention (deterministic): x and y each point so that their largest-magnitude
// component (the first one on an exact tie) is positive; z = x × y (right-handed). In upright
// mode z is (0, 0, 1) and y = z × x.
struct PcaFrame {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();     // centroid
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  // Variance of the cloud along the new x, y, z axes (the covariance eigenvalues, descending).
  // In upright mode x and y are descending and z is the variance along (0, 0, 1), which may be
  // larger than either.
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();  // p -> aligned
};

// PCA frame of a cloud.
//   P  #P by 3 positions (#P >= 1, finite)
// Sums are accumulated in double in parallel (two passes: mean, then centred covariance).
// Throws std::invalid_argument for an empty cloud or non-finite positions; Cancelled.
// Degenerate clouds (one point, a line, a perfectly isotropic set) still get a valid
// right-handed frame; the axes within a repeated eigenvalue are then arbitrary but repeatable.
PcaFrame pca_frame(const Eigen::Ref<const RowMatX3f>& P, const PcaFrameOptions& options = {},
    const ProgressCallback& progress = {});

}  // namespace rq
