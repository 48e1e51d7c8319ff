// Fast Point Feature Histograms (Rusu, Blodow & Beetz 2009, "Fast Point Feature Histograms (FPFH)
// for 3D registration"): a 33-bin rotation-invariant descriptor of the surface around each point,
// used to find correspondences between scanner stations with no initial pose (registration.h).
#pragma once
#include "reliquary/point_index.h"
#include "reliquary/types.h"

namespace rq {

constexpr int kFpfhBins = 33;  // 3 angular features x 11 bins

struct FpfhOptions {
  float radius = 0.5f;      // support radius (length unit of P; typically 5 x the point spacing)
  int max_neighbours = 100; // at most this many nearest neighbours within the radius are used
};

// FPFH descriptors of P.
//   P        #P by 3 positions
//   N        #P by 3 unit normals (a zero row: the point gets an all-zero descriptor)
//   returns  #P by 33 float32; each group of 11 bins of the weighted part sums to 100 (as in PCL
//            and Open3D), the point's own SPFH added; all zero where no neighbour had a normal
// Runs in parallel (TBB); progress on the calling thread, false cancels (rq::Cancelled).
// Throws std::invalid_argument for row counts that differ, radius <= 0, max_neighbours < 1.
RowMatXf compute_fpfh(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const RowMatX3f>& N,
                      const FpfhOptions& options = {}, const ProgressCallback& progress = {});

// The same over a prebuilt index of P (the index must have been built over P).
RowMatXf compute_fpfh(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const RowMatX3f>& N,
                      const PointIndex& index, const FpfhOptions& options = {},
                      const ProgressCallback& progress = {});

}  // namespace rq
