// Binding for mesh_weld.h (Workflow II "Merge").
#include "common.h"
#include "reliquary/mesh_weld.h"

namespace rq::py_bind {

void bind_mesh_weld(py::module_& m) {
  m.def(
      "weld_pieces",
      [](py::handle vertices, py::handle faces, py::handle piece, double distance, py::object progress) {
        auto V = as_matrix<float>(vertices, "vertices", -1, 3);
        auto F = as_matrix<int32_t>(faces, "faces", -1, 3);
        auto P = as_matrix<int32_t>(piece, "piece", V.shape(0), 1);
        Eigen::Map<const RowMatX3f> Vm(V.data(), V.shape(0), 3);
        Eigen::Map<const RowMatX3i> Fm(F.data(), F.shape(0), 3);
        Eigen::Map<const VecXi> Pm(P.data(), P.shape(0));
        WeldOptions o;
        o.distance = distance;
        WeldResult r = run_released(progress, [&](ProgressCallback cb) { return weld_pieces(Vm, Fm, Pm, o, cb); });
        py::dict d;
        d["vertices"] = to_numpy(std::move(r.vertices));
        d["faces"] = to_numpy(std::move(r.faces));
        d["vertex_map"] = to_numpy(std::move(r.vertex_map));
        d["distance"] = r.distance;
        d["welded_vertices"] = r.welded_vertices;
        d["rejected_welds"] = r.rejected_welds;
        d["removed_faces"] = r.removed_faces;
        return d;
      },
      py::arg("vertices"), py::arg("faces"), py::arg("piece"), py::arg("distance") = 0.0,
      py::arg("progress") = py::none(),
      "Welds boundary vertices of different pieces closer than distance (0 = half the median boundary "
      "edge), closest first, never making an edge or vertex non-manifold. Returns dict(vertices, faces, "
      "vertex_map, distance, welded_vertices, rejected_welds, removed_faces).");
}

}  // namespace rq::py_bind
