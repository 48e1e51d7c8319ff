// Bindings for reliquary/normals.h.
#include "common.h"
#include "reliquary/normals.h"

namespace rq::py_bind {

void bind_normals(py::module_& m) {
  m.def(
      "estimate_normals",
      [](py::handle positions, int k, float radius, py::handle station, py::handle station_positions,
         py::handle toward, const std::string& orientation, py::object progress, int graph_k) {
        auto p = as_matrix<float>(positions, "positions", -1, 3);
        NormalOptions o;
        o.k = k;
        o.radius = radius;
        o.orientation = parse_choice<NormalOrientation>(orientation, "orientation",
                                                        {{"auto", NormalOrientation::automatic},
                                                         {"stations", NormalOrientation::stations},
                                                         {"toward", NormalOrientation::toward},
                                                         {"mst", NormalOrientation::mst},
                                                         {"none", NormalOrientation::none}});
        o.graph_k = graph_k;
        if (!toward.is_none()) {
          auto t = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(toward);
          if (!t || t.size() != 3) throw py::value_error("toward: expected 3 numbers");
          o.toward = Eigen::Vector3f(t.data()[0], t.data()[1], t.data()[2]);
        }
        if (station.is_none() != station_positions.is_none())
          throw py::value_error("station and station_positions: give both or neither");
        if (!station.is_none()) {
          auto s = as_matrix<int32_t>(station, "station", p.shape(0), 1);
          auto sp = as_matrix<float>(station_positions, "station_positions", -1, 3);
          RowMatX3f n = run_released(progress, [&](const ProgressCallback& cb) { return estimate_normals(rows3(p), column(s), rows3(sp), o, cb); });
          return to_numpy(std::move(n));
        }
        RowMatX3f n = run_released(progress, [&](const ProgressCallback& cb) { return estimate_normals(rows3(p), o, cb); });
        return to_numpy(std::move(n));
      },
      py::arg("positions"), py::arg("k") = 16, py::arg("radius") = 0.0f, py::arg("station") = py::none(),
      py::arg("station_positions") = py::none(), py::arg("toward") = py::none(), py::arg("orientation") = "auto",
      py::arg("progress") = py::none(), py::arg("graph_k") = 0,
      "PCA normals (N, 3) float32 over k neighbours (or those within radius, at most k; k=0 no cap).\n"
      "orientation: 'auto' (stations if given, else toward if given, else mst), 'stations' (station (N,) int32\n"
      "indices into station_positions (S, 3), same frame as positions), 'toward' (a (3,) point), 'mst'\n"
      "(consistent propagation over the kNN graph, each component seeded at max z with +z), 'none'.\n"
      "A zero row marks a point with a degenerate neighbourhood.");
}

}  // namespace rq::py_bind
