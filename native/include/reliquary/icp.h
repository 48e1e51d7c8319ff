// Rigid registration by iterative closest points (Besl & McKay 1992; point-to-plane: Chen &
// Medioni 1992), with the correspondence rejection of Rusinkiewicz & Levoy 2001 (distance,
// trimming a worst fraction). Used to register bounding planes and patches to the missing
// regions (paper, section 3.4, Figures 9-11).
#pragma once
#include <limits>

#include <Eigen/Core>

#include "reliquary/types.h"

namespace rq {

class PointIndex;

enum class IcpMethod {
  point_to_point,  // closed-form (Kabsch/Umeyama) step on point pairs
  point_to_plane,  // linearised least squares on distances along the target normals
};

struct IcpOptions {
  IcpMethod method = IcpMethod::point_to_point;
  int max_iterations = 50;
  // Pairs farther apart than this are rejected (length unit of the inputs); inf = keep all.
  float max_correspondence_distance = std::numeric_limits<float>::infinity();
  // Point-to-plane only: pairs whose distance along the target normal exceeds this are rejected
  // too (length unit; inf = keep all). A pair within max_correspondence_distance whose residual
  // is several noise sigmas is a point with no counterpart (the other side of a shelf board, a
  // surface the target scanner did not see) and pulls the fit along the baseline between scanners.
  float max_plane_distance = std::numeric_limits<float>::infinity();
  // After distance rejection, drop this fraction of the worst pairs (trimmed ICP), in [0, 1).
  float trim_fraction = 0.f;
  // Converged when one step moves by less than both of these ...
  double rotation_tolerance = 1e-7;      // radians
  double translation_tolerance = 1e-7;   // length unit of the inputs
  // ... or the RMSE changes by less than this fraction of itself.
  double relative_rmse_tolerance = 1e-9;
  int normal_neighbours = 16;  // PCA neighbours for target-cloud normals (point-to-plane only)
  int min_correspondences = 3;  // fewer pairs is an error (std::invalid_argument)
  // Mesh target: reject pairs whose closest point lies on the mesh's boundary (Turk & Levoy
  // 1994). A source spanning a hole otherwise pairs with the hole's rim and is dragged sideways.
  bool reject_boundary = false;
};

// transform maps source coordinates into the target frame: x_t = R x_s + t.
struct IcpResult {
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
  double rmse = 0;         // of the kept pairs after the last step
  double fitness = 0;      // kept pairs / source points
  int correspondences = 0; // kept pairs in the last step
  int iterations = 0;
  bool converged = false;
};

// Registers a source to a target.
//   S        #S by 3 source points (a cloud, or a mesh's vertices)
//   T        #T by 3 target points (a cloud, or a mesh's vertices)
//   TF       #TF by 3 target faces; empty = T is a cloud (closest points through PointIndex,
//            normals by PCA for point-to-plane), else a mesh (closest points on its triangles
//            through MeshIndex, triangle normals for point-to-plane)
//   initial  4 by 4 initial source-to-target transform
// Throws std::invalid_argument on empty or non-finite input, or when fewer than
// min_correspondences pairs survive rejection (e.g. the source is far from the target).
// Progress per iteration; false cancels (rq::Cancelled).
IcpResult icp(const Eigen::Ref<const RowMatX3f>& S, const Eigen::Ref<const RowMatX3f>& T,
              const Eigen::Ref<const RowMatX3i>& TF, const IcpOptions& options = {},
              const Eigen::Matrix4d& initial = Eigen::Matrix4d::Identity(),
              const ProgressCallback& progress = {});

// The same onto a target cloud prepared once for many runs (multi-station registration):
//   index  a PointIndex built over T
//   TN     #T by 3 target unit normals for point-to-plane (zero rows: such pairs are skipped);
//          may have 0 rows for point-to-point
// Same errors, plus an index whose size differs from #T or normals whose row count differs.
IcpResult icp(const Eigen::Ref<const RowMatX3f>& S, const PointIndex& index,
              const Eigen::Ref<const RowMatX3f>& T, const Eigen::Ref<const RowMatX3f>& TN,
              const IcpOptions& options, const Eigen::Matrix4d& initial = Eigen::Matrix4d::Identity(),
              const ProgressCallback& progress = {});

// Applies a 4 by 4 rigid transform to #P by 3 points (in double, stored as float).
RowMatX3f transform_points(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Matrix4d& transform);

}  // namespace rq
