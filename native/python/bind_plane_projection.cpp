// Binding for plane_projection.h (denoising before meshing).
#include "common.h"
#include "reliquary/plane_projection.h"

namespace rq::py_bind {

void bind_plane_projection(py::module_& m) {
  m.def(
      "project_to_local_planes",
      [](py::handle reference, py::handle points, int k, double max_planarity, double max_shift,
         py::object progress) {
        auto P = as_matrix<float>(reference, "reference", -1, 3);
        auto Q = as_matrix<float>(points, "points", -1, 3);
        Eigen::Map<const RowMatX3f> Pm(P.data(), P.shape(0), 3), Qm(Q.data(), Q.shape(0), 3);
        PlaneProjectionOptions o;
        o.k = k;
        o.max_planarity = max_planarity;
        o.max_shift = max_shift;
        PlaneProjectionResult r =
            run_released(progress, [&](ProgressCallback cb) { return project_to_local_planes(Pm, Qm, o, cb); });
        py::dict d;
        d["positions"] = to_numpy(std::move(r.positions));
        d["moved"] = r.moved;
        d["mean_shift"] = r.mean_shift;
        return d;
      },
      py::arg("reference"), py::arg("points"), py::arg("k") = 24, py::arg("max_planarity") = 0.1,
      py::arg("max_shift") = 0.0, py::arg("progress") = py::none(),
      "Moves each point onto the PCA plane of its k nearest reference points (one MLS step) where that "
      "neighbourhood is flat (lambda_min / lambda_mid <= max_planarity) and the shift is at most max_shift "
      "(0 = 3 x local noise). Returns dict(positions, moved, mean_shift).");
}

}  // namespace rq::py_bind
