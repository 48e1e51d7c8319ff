// Binding for mesh_simplify.h (Workflow II "Simplify for Web").
#include "common.h"
#include "reliquary/mesh_simplify.h"

namespace rq::py_bind {

void bind_mesh_simplify(py::module_& m) {
  m.def(
      "simplify_mesh",
      [](py::handle vertices, py::handle faces, int64_t target_faces, double max_error, bool lock_border,
         py::object progress) {
        const MeshArrays mesh = mesh_arrays(vertices, faces);
        SimplifyOptions o;
        o.target_faces = target_faces;
        o.max_error = max_error;
        o.lock_border = lock_border;
        SimplifyResult r = run_released(progress, [&](ProgressCallback cb) { return simplify_mesh(mesh.V(), mesh.F(), o, cb); });
        using R = SimplifyResult;
        return result_dict(std::move(r), RQ_FIELD(R, vertices), RQ_FIELD(R, faces), RQ_FIELD(R, vertex_map),
                           RQ_FIELD(R, error), RQ_FIELD(R, reached_target), RQ_FIELD(R, nonmanifold_faces_dropped));
      },
      py::arg("vertices"), py::arg("faces"), py::arg("target_faces") = 100000, py::arg("max_error") = 0.0,
      py::arg("lock_border") = false, py::arg("progress") = py::none(),
      "Quadric edge-collapse simplification (meshoptimizer) to at most target_faces triangles, keeping a "
      "subset of the vertices (vertex_map: their input rows, for colours). max_error (length unit, 0 = no "
      "limit) stops earlier. No edge of the result has three triangles. Returns dict(vertices, faces, "
      "vertex_map, error, reached_target, nonmanifold_faces_dropped).");
}

}  // namespace rq::py_bind
