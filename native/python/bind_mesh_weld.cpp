// Binding for mesh_weld.h (Workflow II "Merge").
#include "common.h"
#include "reliquary/mesh_weld.h"

namespace rq::py_bind {

void bind_mesh_weld(py::module_& m) {
  m.def(
      "weld_pieces",
      [](py::handle vertices, py::handle faces, py::handle piece, double distance, py::object progress) {
        const MeshArrays mesh = mesh_arrays(vertices, faces);
        auto P = as_matrix<int32_t>(piece, "piece", mesh.vertices.shape(0), 1);
        WeldOptions o;
        o.distance = distance;
        WeldResult r = run_released(progress, [&](ProgressCallback cb) { return weld_pieces(mesh.V(), mesh.F(), column(P), o, cb); });
        using R = WeldResult;
        return result_dict(std::move(r), RQ_FIELD(R, vertices), RQ_FIELD(R, faces), RQ_FIELD(R, vertex_map),
                           RQ_FIELD(R, distance), RQ_FIELD(R, welded_vertices), RQ_FIELD(R, rejected_welds),
                           RQ_FIELD(R, removed_faces));
      },
      py::arg("vertices"), py::arg("faces"), py::arg("piece"), py::arg("distance") = 0.0,
      py::arg("progress") = py::none(),
      "Welds boundary vertices of different pieces closer than distance (0 = half the median boundary "
      "edge), closest first, never making an edge or vertex non-manifold. Returns dict(vertices, faces, "
      "vertex_map, distance, welded_vertices, rejected_welds, removed_faces).");
}

}  // namespace rq::py_bind
