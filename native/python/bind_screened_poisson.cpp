// Bindings for reliquary/screened_poisson.h.
#include "common.h"
#include "reliquary/screened_poisson.h"

namespace rq::py_bind {

namespace {

py::dict report_dict(ScreenedPoissonReport r) {
  using R = ScreenedPoissonReport;
  return result_dict(std::move(r), RQ_FIELD(R, depth), RQ_FIELD(R, cell), RQ_FIELD(R, iso_value), RQ_FIELD(R, samples),
                     RQ_FIELD(R, unusable_normals), RQ_FIELD(R, sample_cells), RQ_FIELD(R, level_nodes),
                     RQ_FIELD(R, level_iterations), RQ_FIELD(R, level_residuals), RQ_FIELD(R, vertices),
                     RQ_FIELD(R, faces), RQ_FIELD(R, trimmed_vertices), RQ_FIELD(R, trimmed_faces),
                     RQ_FIELD(R, trim_threshold), RQ_FIELD(R, trimmed_by_distance),
                     RQ_FIELD(R, sample_trim_threshold));
}

}  // namespace

void bind_screened_poisson(py::module_& m) {
  m.def(
      "screened_poisson",
      [](py::object positions, py::object normals, py::object colors, int depth, double spacing, double scale,
         double point_weight, int full_depth, int band, int iterations, int full_iterations, double tolerance,
         double trim_quantile, double trim_sample_quantile, double trim_density, double trim_distance, bool tetrahedra, py::object progress) {
        auto p = as_matrix<float>(positions, "positions", -1, 3);
        auto n = as_matrix<float>(normals, "normals", p.shape(0), 3);
        py::array_t<uint8_t, py::array::c_style> c;
        if (!colors.is_none()) c = as_matrix<uint8_t>(colors, "colors", p.shape(0), 3);
        ScreenedPoissonOptions o;
        o.depth = depth;
        o.spacing = spacing;
        o.scale = scale;
        o.point_weight = point_weight;
        o.full_depth = full_depth;
        o.band = band;
        o.iterations = iterations;
        o.full_iterations = full_iterations;
        o.tolerance = tolerance;
        o.trim_quantile = trim_quantile;
        o.trim_sample_quantile = trim_sample_quantile;
        o.trim_density = trim_density;
        o.trim_distance = trim_distance;
        o.tetrahedra = tetrahedra;
        Eigen::Map<const RowMatX3f> P(p.data(), p.shape(0), 3), N(n.data(), n.shape(0), 3);
        Eigen::Map<const RowMatX3u8> C(colors.is_none() ? nullptr : c.data(), colors.is_none() ? 0 : c.shape(0), 3);
        ScreenedPoissonResult r = run_released(progress, [&](ProgressCallback cb) {
          return screened_poisson(P, N, C, o, cb);
        });
        const bool with_colors = !colors.is_none();
        using R = ScreenedPoissonResult;
        return result_dict(std::move(r), RQ_FIELD(R, vertices), RQ_FIELD(R, faces), RQ_FIELD(R, density),
                           RQ_FIELD_AS(R, colors, [&](RowMatX3u8&& c) { return with_colors ? to_python(std::move(c)) : py::none(); }),
                           RQ_FIELD_AS(R, report, report_dict));
      },
      py::arg("positions"), py::arg("normals"), py::arg("colors") = py::none(), py::arg("depth") = 8,
      py::arg("spacing") = 0.0, py::arg("scale") = 1.1, py::arg("point_weight") = 4.0, py::arg("full_depth") = 5,
      py::arg("band") = 1, py::arg("iterations") = 16, py::arg("full_iterations") = 100,
      py::arg("tolerance") = 1e-5, py::arg("trim_quantile") = 0.0,
      py::arg("trim_sample_quantile") = 0.0, py::arg("trim_density") = 0.0,
      py::arg("trim_distance") = 0.0, py::arg("tetrahedra") = false, py::arg("progress") = py::none(),
      "Screened Poisson reconstruction (Kazhdan & Hoppe 2013) of oriented points. depth: octree "
      "depth (finest cell = scale x bbox side / 2^depth), or spacing > 0: the finest cell size in "
      "metres. trim_quantile: drop vertices below this quantile of density; trim_sample_quantile: "
      "below this quantile of the density at the input points; trim_distance: drop "
      "vertices farther than this from every input point; tetrahedra: extract by six tetrahedra per "
      "cell instead of marching cubes. Returns dict(vertices "
      "(V, 3) float32, faces (F, 3) int32, density (V,) float32, colors (V, 3) uint8 or None, "
      "report dict). The mesh is watertight and edge-manifold.");
}

}  // namespace rq::py_bind
