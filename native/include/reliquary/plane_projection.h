// Denoising by projection onto local planes (one step of moving least squares, Alexa et al.
// 2003, degree 1): each point moves along the normal of the PCA plane of its k nearest
// reference points onto that plane. TLS range noise of a few mm is mostly along the surface
// normal, so sampled points projected this way lie on the surface, not on its noise band,
// before ball pivoting meshes them. Points whose neighbourhood is not planar (edges, corners,
// mixed pixels) are left where they are, so creases are not rounded.
#pragma once
#include "reliquary/types.h"

namespace rq {

struct PlaneProjectionOptions {
  int k = 24;                 // reference neighbours per point (capped at #P)
  double max_planarity = 0.1; // move only where lambda_min / lambda_mid <= this (flat enough;
                              // a crease gives ~0.5-1; 0.1 measured best on the simulated shelves)
  double max_shift = 0;       // never move a point further than this; 0 = 3 x the local noise
                              // (sqrt(lambda_min)), which also leaves isolated outliers alone
};

struct PlaneProjectionResult {
  RowMatX3f positions;        // #Q by 3: the projected points
  int64_t moved = 0;          // points that were moved
  double mean_shift = 0;      // mean |shift| of the moved points (length unit of P)
};

// Projects Q onto the local planes of the reference cloud P (usually Q = a sample of P).
//   P  #P by 3 reference points (#P >= 3), Q  #Q by 3 points to move
// Throws std::invalid_argument for non-finite rows, #P < 3, k < 3, a negative or non-finite
// max_planarity / max_shift. Parallel (TBB); progress on the calling thread, false cancels.
PlaneProjectionResult project_to_local_planes(const Eigen::Ref<const RowMatX3f>& P,
                                              const Eigen::Ref<const RowMatX3f>& Q,
                                              const PlaneProjectionOptions& options = {},
                                              const ProgressCallback& progress = {});

}  // namespace rq
