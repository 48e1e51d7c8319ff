// Bindings for reliquary/ball_pivoting.h.
#include <pybind11/stl.h>

#include "common.h"
#include "reliquary/ball_pivoting.h"

namespace rq::py_bind {

void bind_ball_pivoting(py::module_& m) {
  m.def(
      "ball_pivoting",
      [](py::object positions, py::object normals, py::object radii, py::object radii_abs, int min_component,
         py::object progress) {
        auto p = as_matrix<float>(positions, "positions", -1, 3);
        auto n = as_matrix<float>(normals, "normals", p.shape(0), 3);
        BallPivotingOptions o;
        if (!radii.is_none()) o.radii = radii.cast<std::vector<double>>();
        if (!radii_abs.is_none()) o.radii_abs = radii_abs.cast<std::vector<double>>();
        o.min_component_faces = min_component;
        Eigen::Map<const RowMatX3f> P(p.data(), p.shape(0), 3), N(n.data(), n.shape(0), 3);
        BallPivotingResult r = run_released(progress, [&](ProgressCallback cb) {
          return ball_pivoting(P, N, o, cb);
        });
        const BallPivotingReport& rep = r.report;
        py::dict d, rd;
        rd["mean_spacing"] = rep.mean_spacing;
        rd["radii"] = rep.radii;
        rd["faces_per_pass"] = rep.faces_per_pass;
        rd["passes"] = rep.passes;
        rd["blocks"] = rep.blocks;
        rd["faces"] = rep.faces;
        rd["boundary_edges"] = rep.boundary_edges;
        rd["nonmanifold_faces_removed"] = rep.nonmanifold_faces_removed;
        rd["dropped_components"] = rep.dropped_components;
        rd["dropped_component_faces"] = rep.dropped_component_faces;
        rd["unusable_normals"] = rep.unusable_normals;
        rd["unused_points"] = rep.unused_points;
        rd["message"] = rep.message;
        d["faces"] = to_numpy(std::move(r.faces));
        d["report"] = rd;
        return d;
      },
      py::arg("positions"), py::arg("normals"), py::arg("radii") = py::none(), py::arg("radii_abs") = py::none(),
      py::arg("min_component") = 0, py::arg("progress") = py::none(),
      "Ball pivoting (Bernardini et al. 1999) on oriented points. radii: multiples of the mean "
      "spacing r (default 2, 4); radii_abs: lengths (take precedence). Returns dict(faces (F, 3) "
      "int32, report dict). Faces agree with the normals; the mesh is manifold.");
}

}  // namespace rq::py_bind
