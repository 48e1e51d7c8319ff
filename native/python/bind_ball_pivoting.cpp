// Bindings for reliquary/ball_pivoting.h.
#include "common.h"
#include "reliquary/ball_pivoting.h"

namespace rq::py_bind {

namespace {

py::dict report_dict(BallPivotingReport r) {
  using R = BallPivotingReport;
  return result_dict(std::move(r), RQ_FIELD(R, mean_spacing), RQ_FIELD(R, radii), RQ_FIELD(R, faces_per_pass),
                     RQ_FIELD(R, passes), RQ_FIELD(R, blocks), RQ_FIELD(R, faces), RQ_FIELD(R, boundary_edges),
                     RQ_FIELD(R, nonmanifold_faces_removed), RQ_FIELD(R, dropped_components),
                     RQ_FIELD(R, dropped_component_faces), RQ_FIELD(R, unusable_normals),
                     RQ_FIELD(R, unused_points), RQ_FIELD(R, message));
}

}  // namespace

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
        return result_dict(std::move(r), RQ_FIELD(BallPivotingResult, faces),
                           RQ_FIELD_AS(BallPivotingResult, report, report_dict));
      },
      py::arg("positions"), py::arg("normals"), py::arg("radii") = py::none(), py::arg("radii_abs") = py::none(),
      py::arg("min_component") = 0, py::arg("progress") = py::none(),
      "Ball pivoting (Bernardini et al. 1999) on oriented points. radii: multiples of the mean "
      "spacing r (default 2, 4); radii_abs: lengths (take precedence). Returns dict(faces (F, 3) "
      "int32, report dict). Faces agree with the normals; the mesh is manifold.");
}

}  // namespace rq::py_bind
