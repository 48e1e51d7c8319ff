// Filling curved missing regions with a user-made patch (paper, section 3.4, Figures 10, 11):
// the patch is registered rigidly to the mesh around the hole by trimmed ICP, then fitted to it
// by CSRBF (csrbf.h) so no gap remains along the hole's rim.
#pragma once
#include "reliquary/csrbf.h"
#include "reliquary/icp.h"
#include "reliquary/types.h"

namespace rq {

struct PatchFillOptions {
  // Rigid step. The patch spans the hole, where closest points are wrong: reject by distance
  // and trim the worst pairs.
  float max_correspondence_distance = 0.1f;  // length unit of the inputs
  float trim_fraction = 0.3f;
  int icp_iterations = 50;
  bool rigid = true;     // run the ICP step
  bool deform = true;    // run the CSRBF step
  // Both steps reject pairs ending on the mesh's boundary (the hole's rim): the patch's part
  // over the hole has no true partner, and its closest point on the rim drags it sideways.
  bool reject_rim = true;
  // support R, rejection threshold, regularisation. support <= 0 = auto: 3 * the patch's mean
  // edge length (the patch's rim is zipped to the mesh, its part over the hole stays rigid; a
  // support of many edges interpolates the mesh's noise across the patch).
  CsrbfDeformOptions csrbf{0.0};
};

//   vertices       #V by 3 the fitted patch (faces unchanged)
//   transform      the rigid motion applied first
//   icp            its result;  constraints  CSRBF centres
//   gap_rigid      #V distance of each patch vertex to the mesh after the rigid step
//   gap_after      the same after CSRBF (inf = none within 4 * csrbf.max_distance)
struct PatchFillResult {
  RowMatX3f vertices;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
  IcpResult icp;
  int constraints = 0;
  VecXf gap_rigid, gap_after;
};

// PV, PF  the patch;  MV, MF  the mesh with the hole (non-empty).
// Throws std::invalid_argument on empty input or when the patch is too far from any surface
// (too few pairs within max_correspondence_distance / csrbf.max_distance).
PatchFillResult fit_patch(const Eigen::Ref<const RowMatX3f>& PV, const Eigen::Ref<const RowMatX3i>& PF,
                          const Eigen::Ref<const RowMatX3f>& MV, const Eigen::Ref<const RowMatX3i>& MF,
                          const PatchFillOptions& options = {}, const ProgressCallback& progress = {});

}  // namespace rq
