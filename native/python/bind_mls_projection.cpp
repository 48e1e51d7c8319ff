// Binding for mls_projection.h (denoising before meshing).
#include "common.h"
#include "reliquary/mls_projection.h"

namespace rq::py_bind {

void bind_mls_projection(py::module_& m) {
  m.def(
      "mls_project",
      [](py::handle reference, py::handle points, int k, int degree, int robust_iterations, double kernel_scale,
         double max_radius, int min_neighbours, double max_shift, py::object progress) {
        auto P = as_matrix<float>(reference, "reference", -1, 3);
        auto Q = as_matrix<float>(points, "points", -1, 3);
        MlsProjectionOptions o;
        o.k = k;
        o.degree = degree;
        o.robust_iterations = robust_iterations;
        o.kernel_scale = kernel_scale;
        o.max_radius = max_radius;
        o.min_neighbours = min_neighbours;
        o.max_shift = max_shift;
        MlsProjectionResult r = run_released(progress, [&](ProgressCallback cb) { return mls_project(rows3(P), rows3(Q), o, cb); });
        using R = MlsProjectionResult;
        return result_dict(std::move(r), RQ_FIELD(R, positions), RQ_FIELD(R, moved), RQ_FIELD(R, plane_fallbacks),
                           RQ_FIELD(R, mean_shift));
      },
      py::arg("reference"), py::arg("points"), py::arg("k") = 24, py::arg("degree") = 2,
      py::arg("robust_iterations") = 2, py::arg("kernel_scale") = 0.7, py::arg("max_radius") = 0.0,
      py::arg("min_neighbours") = 10, py::arg("max_shift") = 0.0,
      py::arg("progress") = py::none(),
      "Moves each point onto the robust MLS surface of its k nearest reference points: a local quadric "
      "(degree 2) or plane (1) height field, reweighted robust_iterations times with Tukey's biweight so "
      "neighbours on another surface stop pulling. Only neighbours within max_radius (0 = any) count; with "
      "fewer than min_neighbours the point stays. A shift beyond max_shift (0 = the biweight cut-off, "
      "4.685 robust sigmas of the residuals) leaves the point. Returns dict(positions, moved, plane_fallbacks, mean_shift).");
}

}  // namespace rq::py_bind
