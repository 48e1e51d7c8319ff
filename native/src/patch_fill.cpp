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
  if (!PV.allFinite()) throw std::invalid_argument("fit_patch: the patch vertices are not all finite");
  for (Eigen::Index f = 0; f < PF.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (PF(f, k) < 0 || PF(f, k) >= PV.rows())
        throw std::invalid_argument("fit_patch: patch face " + std::to_string(f) + " has an index out of range");
  PatchFillResult res;
  res.vertices = PV;
  if (o.rigid) {
    IcpOptions io;
    io.method = IcpMethod::point_to_plane;
    io.max_correspondence_distance = o.max_correspondence_distance;
    io.trim_fraction = o.trim_fraction;
    io.max_iterations = o.icp_iterations;
    io.reject_boundary = o.reject_rim;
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
    CsrbfDeformOptions dopt = o.csrbf;
    dopt.reject_boundary = o.reject_rim;
    if (!(dopt.support > 0)) {
      double sum = 0;
      for (Eigen::Index f = 0; f < PF.rows(); ++f)
        for (int k = 0; k < 3; ++k) sum += (PV.row(PF(f, k)) - PV.row(PF(f, (k + 1) % 3))).norm();
      dopt.support = 3 * sum / (3.0 * PF.rows());
      if (!(dopt.support > 0)) throw std::invalid_argument("fit_patch: the patch's triangles have no extent (all edges of length 0)");
    }
    CsrbfDeformResult d = csrbf_deform(res.vertices, PF, MV, MF, dopt,
                                       [&](float f) { return !progress || progress(0.5f + 0.5f * f); });
    res.vertices = d.vertices;
    res.constraints = d.constraints;
    res.gap_after = d.gap_after;
  }
  report_progress(progress, 1.f);
  return res;
}

}  // namespace rq
