// Binding for mesh_degenerate.h (zero-area triangles out of merged, closed and simplified meshes).
#include "common.h"
#include "reliquary/mesh_degenerate.h"

namespace rq::py_bind {

void bind_mesh_degenerate(py::module_& m) {
  m.def(
      "drop_degenerate",
      [](py::handle vertices, py::handle faces, int passes, py::object progress) {
        const MeshArrays mesh = mesh_arrays(vertices, faces);
        DegenerateOptions o;
        o.passes = passes;
        DegenerateResult r = run_released(progress, [&](ProgressCallback cb) { return drop_degenerate(mesh.V(), mesh.F(), o, cb); });
        using R = DegenerateResult;
        return result_dict(std::move(r), RQ_FIELD(R, faces), RQ_FIELD(R, flipped), RQ_FIELD(R, dropped),
                           RQ_FIELD(R, collapsed), RQ_FIELD(R, fixed));
      },
      py::arg("vertices"), py::arg("faces"), py::arg("passes") = DegenerateOptions{}.passes,
      py::arg("progress") = py::none(),
      "Removes zero-area triangles (flips, then collapses, then drops); vertices are kept. Returns "
      "dict(faces, flipped, dropped, collapsed, fixed).");
  m.def(
      "zero_area_mask",
      [](py::handle vertices, py::handle faces) {
        const MeshArrays mesh = mesh_arrays(vertices, faces);
        std::vector<uint8_t> mask;
        {
          py::gil_scoped_release release;
          mask = zero_area_mask(mesh.V(), mesh.F());
        }
        return bool_array(mask);
      },
      py::arg("vertices"), py::arg("faces"), "Per face: True when the triangle has no area (float64 cross product 0).");
}

}  // namespace rq::py_bind
