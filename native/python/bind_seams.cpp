// Binding for seam_bridge.h (the workflow's seams step after the merge).
#include <pybind11/stl.h>
#include "common.h"
#include "reliquary/seam_bridge.h"

namespace rq::py_bind {

void bind_seams(py::module_& m) {
  m.def(
      "bridge_seams",
      [](py::handle vertices, py::handle faces, double gap, double max_angle, int min_chain, int min_hops,
         double max_diagonal, bool orient, py::object progress) {
        const MeshArrays mesh = mesh_arrays(vertices, faces);
        const SeamOptions o{gap, max_angle, min_chain, min_hops, max_diagonal, orient};  // in the struct's order
        SeamResult r = run_released(progress, [&](ProgressCallback cb) { return bridge_seams(mesh.V(), mesh.F(), o, cb); });
        using R = SeamResult;
        return result_dict(std::move(r), RQ_FIELD(R, faces), RQ_FIELD(R, strip), RQ_FIELD(R, strips),
                           RQ_FIELD(R, new_faces), RQ_FIELD(R, flipped_faces), RQ_FIELD(R, bridged_edges),
                           RQ_FIELD(R, refused_crossing), RQ_FIELD(R, strip_area), RQ_FIELD(R, strip_gap));
      },
      py::arg("vertices"), py::arg("faces"), py::arg("gap") = SeamOptions{}.gap,
      py::arg("max_angle") = SeamOptions{}.max_angle, py::arg("min_chain") = SeamOptions{}.min_chain,
      py::arg("min_hops") = SeamOptions{}.min_hops, py::arg("max_diagonal") = SeamOptions{}.max_diagonal,
      py::arg("orient") = SeamOptions{}.orient, py::arg("progress") = py::none(),
      "Bridges facing boundary chains within gap by shortest-diagonal zipper strips (faces only, no new "
      "vertex), after orienting the faces consistently. Returns dict(faces (input first), strip, strips, "
      "new_faces, flipped_faces, bridged_edges, refused_crossing, strip_area, strip_gap).");
}

}  // namespace rq::py_bind
