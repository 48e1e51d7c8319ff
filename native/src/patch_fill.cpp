// Patch registration: trimmed point-to-plane ICP onto the mesh, then CSRBF.
#include "reliquary/patch_fill.h"

#include <stdexcept>
#include <string>

#include "reliquary/mesh_index.h"

namespace rq {

PatchFillResult fit_patch(const Eigen::Ref<const RowMatX3f>& PV, const Eigen::Ref<const RowMatX3i>& PF,
                          const Eigen::Ref<const RowMatX3f>& MV, const Eigen::Ref<const RowMatX3i>& MF,
                          const PatchFillOptions& o, const ProgressCallback& progress) {
  if (PV.rows() == 0 || PF.rows() == 0) throw std::invalid_argument("fit_patch: the patch mesh is empty");
  if (MV.rows() == 0 || MF.rows() == 0) throw std::invalid_argument("fit_patch: the target mesh is empty");
  PatchFillResult res;
  res.vertices = PV;
  if (o.rigid) {
    IcpOptions io;
    io.method = IcpMethod::point_to_plane;
    io.max_correspondence_distance = o.max_correspondence_distance;
    io.trim_fraction = o.trim_fraction;
    io.max_iterations = o.icp_iterations;
    try {
      res.icp = icp(PV, MV, MF, io, Eigen::Matrix4d::Identity(),
                    [&](float f) { return !progress || progress(0.5f * f); });
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("fit_patch: the patch is too far from the mesh for the rigid step: ") + e.what());
    }
    res.transform = res.icp.transform;
    res.vertices = transform_points(PV, res.transform);
  }
  MeshIndex mesh(MV, MF);
  ClosestPointOptions co;
  co.max_distance = float(4 * o.csrbf.max_distance);
  res.gap_rigid = mesh.closest_points(res.vertices, co).distances;
  res.gap_after = res.gap_rigid;
  if (o.deform) {
    CsrbfDeformResult d = csrbf_deform(res.vertices, PF, MV, MF, o.csrbf,
                                       [&](float f) { return !progress || progress(0.5f + 0.5f * f); });
    res.vertices = d.vertices;
    res.constraints = d.constraints;
    res.gap_after = d.gap_after;
  }
  report_progress(progress, 1.f);
  return res;
}

}  // namespace rq
