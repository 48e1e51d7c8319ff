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
        return py::dict("vertices"_a = to_numpy(std::move(r.vertices)), "faces"_a = to_numpy(std::move(r.faces)),
                        "vertex_map"_a = to_numpy(std::move(r.vertex_map)), "distance"_a = r.distance,
                        "welded_vertices"_a = r.welded_vertices, "rejected_welds"_a = r.rejected_welds,
                        "removed_faces"_a = r.removed_faces);
      },
      py::arg("vertices"), py::arg("faces"), py::arg("piece"), py::arg("distance") = 0.0,
      py::arg("progress") = py::none(),
      "Welds boundary vertices of different pieces closer than distance (0 = half the median boundary "
      "edge), closest first, never making an edge or vertex non-manifold. Returns dict(vertices, faces, "
      "vertex_map, distance, welded_vertices, rejected_welds, removed_faces).");
}

}  // namespace rq::py_bind
