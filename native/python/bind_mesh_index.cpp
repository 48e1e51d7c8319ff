// Bindings for reliquary/mesh_index.h: closest points and ray casts over numpy arrays.
#include "common.h"
#include "reliquary/mesh_index.h"

namespace rq::py_bind {

void bind_mesh_index(py::module_& m) {
  py::class_<MeshIndex>(m, "MeshIndex",
                        "Spatial index over a triangle mesh (Embree): closest points and ray casts.")
      .def(py::init([](py::object vertices, py::object faces) {
             const MeshArrays mesh = mesh_arrays(vertices, faces);
             py::gil_scoped_release release;
             return std::make_unique<MeshIndex>(mesh.V(), mesh.F());
           }),
           py::arg("vertices"), py::arg("faces"))
      .def_property_readonly("num_vertices", &MeshIndex::num_vertices)
      .def_property_readonly("num_triangles", &MeshIndex::num_triangles)
      .def(
          "closest_points",
          [](const MeshIndex& self, py::object queries, float max_distance, py::object progress) {
            auto Q = as_matrix<float>(queries, "queries", -1, 3);
            ClosestPointOptions o;
            o.max_distance = max_distance;
            ClosestPoints r = run_released(progress, [&](ProgressCallback cb) { return self.closest_points(rows3(Q), o, cb); });
            using R = ClosestPoints;
            return result_dict(std::move(r), RQ_FIELD(R, points), RQ_FIELD(R, distances), RQ_FIELD(R, triangles),
                               RQ_FIELD(R, barycentrics));
          },
          py::arg("queries"), py::arg("max_distance") = std::numeric_limits<float>::infinity(),
          py::arg("progress") = py::none(),
          "Closest surface point per query: dict(points, distances (inf when none within "
          "max_distance), triangles (-1 when none), barycentrics).")
      .def(
          "ray_cast",
          [](const MeshIndex& self, py::object origins, py::object directions, float t_max,
             float t_min, py::object progress) {
            auto O = as_matrix<float>(origins, "origins", -1, 3);
            auto D = as_matrix<float>(directions, "directions", O.shape(0), 3);
            RayCastOptions o;
            o.t_min = t_min;
            o.t_max = t_max;
            RayHits r = run_released(progress, [&](ProgressCallback cb) { return self.ray_cast(rows3(O), rows3(D), o, cb); });
            return result_dict(std::move(r), RQ_FIELD(RayHits, distances), RQ_FIELD(RayHits, triangles),
                               RQ_FIELD(RayHits, barycentrics));
          },
          py::arg("origins"), py::arg("directions"),
          py::arg("t_max") = std::numeric_limits<float>::infinity(), py::arg("t_min") = 0.f,
          py::arg("progress") = py::none(),
          "First hit per ray: dict(distances (inf for a miss; in units of |direction|), "
          "triangles (-1 for a miss), barycentrics).");
}

}  // namespace rq::py_bind
