// Denoising by robust moving least squares (MLS) projection, before ball pivoting meshes the
// points. Each point moves onto a surface fitted to its k nearest reference points:
//   0. the neighbours: the k nearest, within max_radius,
//   1. a local frame from the weighted PCA of the neighbours (Gaussian weights in distance),
//   2. a height field z = f(u, v) over that frame, a quadric by default (degree 1 = plane); a
//      plane instead where the quadric is singular or would amplify the noise at the point
//      (neighbours along scan lines with gaps between them),
//   3. a few rounds of iteratively reweighted least squares (Tukey's biweight on the residuals),
//      so neighbours across a crease or on another surface (a board edge in front of a wall)
//      stop pulling, and the fit keeps to the point's own surface,
//   4. the point moves to f at its own (u, v).
// TLS range noise of a few mm lies mostly along the normal, so the projected points sit on the
// surface rather than in its noise band. Two surfaces closer than about 2 cm (a thin board
// scanned from both sides) still pull on each other: the weighting cannot tell them apart. The quadric keeps curved surfaces (crania, vaults) from
// being flattened, which a plane fit does by the sagitta of the neighbourhood.
// After Alexa et al., "Computing and rendering point set surfaces" (2003), and Öztireli et al.,
// "Feature preserving point set surfaces based on non-linear kernel regression" (2009).
#pragma once
#include "reliquary/types.h"

namespace rq {

struct MlsProjectionOptions {
  int k = 24;                  // reference neighbours per point (capped at #P)
  int degree = 2;              // 1: local plane, 2: local quadric (falls back to a plane where
                               // the neighbours are too few or too thin to fix a quadric)
  int robust_iterations = 2;   // reweighting rounds after the first fit; 0 = plain weighted MLS
  double kernel_scale = 0.7;   // Gaussian weight exp(-(d / (kernel_scale * d_k))^2), d_k = the
                               // distance of the farthest neighbour kept
  double max_radius = 0;       // neighbours further than this do not count; 0 = no limit. With
                               // fewer than min_neighbours left the point stays: a cloud too sparse
                               // for its detail is not flattened (k = 24 nearest would span a skull)
  int min_neighbours = 10;     // 3..k
  double max_shift = 0;        // never move a point further than this; 0 = the biweight cut-off
                               // (4.685 robust sigmas of the neighbours' residuals, at least
                               // d_k / 5): a point that far off the fit is an outlier of it, or on
                               // another surface, and stays
};

struct MlsProjectionResult {
  RowMatX3f positions;         // #Q by 3: the projected points
  int64_t moved = 0;           // points that were moved
  int64_t plane_fallbacks = 0; // points fitted by a plane although degree 2 was asked
  double mean_shift = 0;       // mean |shift| of the moved points (length unit of P)
};

// Projects Q onto the robust MLS surface of the reference cloud P (usually Q = a sample of P).
//   P  #P by 3 reference points (#P >= 3), Q  #Q by 3 points to move
// Throws std::invalid_argument for non-finite rows, #P < 3, k < 3, degree not 1 or 2,
// robust_iterations outside 0..20, a non-positive kernel_scale, min_neighbours < 3 or > k, a
// negative or non-finite max_radius or max_shift; each message says what arrived. A point counts
// as moved when its float32 position changed. Parallel (TBB), deterministic; progress on the calling thread, false cancels.
MlsProjectionResult mls_project(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const RowMatX3f>& Q,
                                const MlsProjectionOptions& options = {}, const ProgressCallback& progress = {});

}  // namespace rq
