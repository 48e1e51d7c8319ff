// Bindings for reliquary/evaluate.h: reconstruction metrics and mesh topology.
#include "common.h"
#include "reliquary/evaluate.h"

namespace rq::py_bind {

namespace {

py::dict topology_dict(MeshTopology t) {
  using T = MeshTopology;
  return result_dict(t, RQ_FIELD(T, vertices), RQ_FIELD(T, triangles), RQ_FIELD(T, degenerate_triangles),
                     RQ_FIELD(T, edges), RQ_FIELD(T, boundary_edges), RQ_FIELD(T, nonmanifold_edges),
                     RQ_FIELD(T, components), RQ_FIELD(T, area));
}
}  // namespace

void bind_evaluate(py::module_& m) {
  m.def(
      "mesh_topology",
      [](py::object V, py::object F) {
        const MeshArrays mesh = mesh_arrays(V, F);
        return topology_dict(mesh_topology(mesh.V(), mesh.F()));
      },
      py::arg("vertices"), py::arg("faces"),
      "dict(vertices, triangles, degenerate_triangles, edges, boundary_edges, nonmanifold_edges, components, area).");

  m.def(
      "sample_surface",
      [](py::object V, py::object F, int64_t count, uint64_t seed) {
        const MeshArrays mesh = mesh_arrays(V, F);
        SurfaceSamples s;
        {
          py::gil_scoped_release release;
          s = sample_surface(mesh.V(), mesh.F(), count, seed);
        }
        return result_dict(std::move(s), RQ_FIELD(SurfaceSamples, points), RQ_FIELD(SurfaceSamples, triangles));
      },
      py::arg("vertices"), py::arg("faces"), py::arg("count"), py::arg("seed") = 1,
      "Area-uniform seeded samples: dict(points, triangles).");

  m.def(
      "evaluate",
      [](py::object Vr, py::object Fr, py::object Vt, py::object Ft, double tau, int64_t samples, uint64_t seed,
         py::object scan, double visibility_radius, py::object progress) {
        const MeshArrays rec = mesh_arrays(Vr, Fr, "reconstruction "), ref = mesh_arrays(Vt, Ft, "reference ");
        py::array_t<float, py::array::c_style> sc =
            scan.is_none() ? py::array_t<float, py::array::c_style>(std::vector<py::ssize_t>{0, 3})
                           : as_matrix<float>(scan, "scan", -1, 3);
        EvaluateOptions o;
        o.tau = tau;
        o.samples = samples;
        o.seed = seed;
        o.visibility_radius = visibility_radius;
        Evaluation e = run_released(progress, [&](ProgressCallback cb) {
          return evaluate_reconstruction(rec.V(), rec.F(), ref.V(), ref.F(), rows3(sc), o, cb);
        });
        using E = Evaluation;
        return result_dict(e, RQ_FIELD(E, precision), RQ_FIELD(E, recall), RQ_FIELD(E, fscore), RQ_FIELD(E, chamfer),
                           RQ_FIELD(E, hausdorff), RQ_FIELD(E, accuracy), RQ_FIELD(E, completeness),
                           RQ_FIELD(E, recall_all), RQ_FIELD(E, unseen_fraction), RQ_FIELD(E, unseen_covered),
                           RQ_FIELD(E, visibility_known), RQ_FIELD(E, reconstruction_samples),
                           RQ_FIELD(E, reference_samples), RQ_FIELD(E, visible_samples),
                           RQ_FIELD_AS(E, reconstruction, topology_dict), RQ_FIELD_AS(E, reference, topology_dict));
      },
      py::arg("vertices"), py::arg("faces"), py::arg("reference_vertices"), py::arg("reference_faces"),
      py::arg("tau"), py::arg("samples") = 1000000, py::arg("seed") = 1, py::arg("scan") = py::none(),
      py::arg("visibility_radius") = 0.0, py::arg("progress") = py::none(),
      "Precision, recall, F-score at tau, Chamfer and Hausdorff distances, topology (see evaluate.h).");

  m.def(
      "visible_from_stations",
      [](py::object V, py::object F, py::object points, py::object stations, double tolerance, double min_range,
         double max_range, double elevation_min_deg) {
        const MeshArrays mesh = mesh_arrays(V, F);
        auto p = as_matrix<float>(points, "points", -1, 3);
        auto s = as_matrix<double>(stations, "stations", -1, 3);
        std::vector<Eigen::Vector3d> st;
        for (py::ssize_t i = 0; i < s.shape(0); ++i) st.emplace_back(s.at(i, 0), s.at(i, 1), s.at(i, 2));
        LineOfSightOptions o;
        o.tolerance = tolerance;
        o.min_range = min_range;
        o.max_range = max_range;
        o.elevation_min_deg = elevation_min_deg;
        std::vector<uint8_t> r;
        {
          py::gil_scoped_release release;
          r = visible_from_stations(mesh.V(), mesh.F(), rows3(p), st, o);
        }
        return bool_array(r);
      },
      py::arg("vertices"), py::arg("faces"), py::arg("points"), py::arg("stations"), py::arg("tolerance") = 0.005,
      py::arg("min_range") = 0.4, py::arg("max_range") = 120.0, py::arg("elevation_min_deg") = -45.0,
      "Per point: True when some station sees it along an unobstructed line of sight.");
}

}  // namespace rq::py_bind
