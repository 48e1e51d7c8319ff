// Bindings for reliquary/point_index.h and reliquary/spacing.h.
#include <cstring>

#include "common.h"
#include "reliquary/point_index.h"
#include "reliquary/spacing.h"

namespace rq::py_bind {

namespace {

PointIndexBackend parse_backend(const std::string& s) {
  return parse_choice<PointIndexBackend>(s, "backend", {{"auto", PointIndexBackend::automatic},
                                                        {"nanoflann", PointIndexBackend::nanoflann},
                                                        {"embree", PointIndexBackend::embree}});
}

const char* backend_name(PointIndexBackend b) {
  return b == PointIndexBackend::embree ? "embree" : "nanoflann";
}

template <class V>
py::array vector_to_numpy(const std::vector<V>& v) {
  py::array_t<V> a(py::ssize_t(v.size()));
  if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), sizeof(V) * v.size());
  return a;
}

}  // namespace

void bind_point_index(py::module_& m) {
  py::class_<PointIndex>(m, "PointIndex",
                         "Spatial index over (N, 3) float32 positions (copied): kNN, radius search, nearest point.\n"
                         "Distances are Euclidean. A query that is an indexed point finds itself first (distance 0).")
      .def(py::init([](py::handle positions, const std::string& backend) {
             auto p = as_matrix<float>(positions, "positions", -1, 3);
             PointIndexOptions o;
             o.backend = parse_backend(backend);
             py::gil_scoped_release release;
             return std::make_unique<PointIndex>(rows3(p), o);
           }),
           py::arg("positions"), py::arg("backend") = "auto")
      .def_property_readonly("size", [](const PointIndex& self) { return self.size(); })
      .def_property_readonly("backend", [](const PointIndex& self) { return backend_name(self.backend()); })
      .def("__len__", [](const PointIndex& self) { return self.size(); })
      .def(
          "knn",
          [](const PointIndex& self, py::handle queries, int k, py::object progress) {
            auto q = as_matrix<float>(queries, "queries", -1, 3);
            KnnResult r = run_released(progress, [&](const ProgressCallback& cb) { return self.knn(rows3(q), k, cb); });
            return py::make_tuple(to_numpy(std::move(r.indices)), to_numpy(std::move(r.distances)));
          },
          py::arg("queries"), py::arg("k"), py::arg("progress") = py::none(),
          "k nearest neighbours of (M, 3) queries -> (indices (M, k) int32, distances (M, k) float32), ascending.")
      .def(
          "radius_search",
          [](const PointIndex& self, py::handle query, float r) {
            auto q = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(query);
            if (!q || q.size() != 3) throw py::value_error("query: expected (3,) numbers");
            Neighbours nb;
            {
              py::gil_scoped_release release;
              nb = self.radius_search(Eigen::Vector3f(q.data()[0], q.data()[1], q.data()[2]), r);
            }
            return py::make_tuple(vector_to_numpy(nb.indices), vector_to_numpy(nb.distances));
          },
          py::arg("query"), py::arg("r"),
          "All points within distance r (inclusive) of a (3,) query -> (indices int32, distances float32), ascending.")
      .def(
          "nearest",
          [](const PointIndex& self, py::handle queries, py::object progress) {
            auto q = as_matrix<float>(queries, "queries", -1, 3);
            NearestResult r = run_released(progress, [&](const ProgressCallback& cb) { return self.nearest(rows3(q), cb); });
            return py::make_tuple(to_numpy(std::move(r.indices)), to_numpy(std::move(r.distances)));
          },
          py::arg("queries"), py::arg("progress") = py::none(),
          "Nearest point of each (M, 3) query -> (indices (M,) int32, distances (M,) float32).");

  m.def(
      "mean_spacing",
      [](py::handle positions, int k, long long max_queries, bool ignore_duplicates, py::object progress) {
        auto p = as_matrix<float>(positions, "positions", -1, 3);
        SpacingOptions o;
        o.k = k;
        o.max_queries = max_queries;
        o.ignore_duplicates = ignore_duplicates;
        return run_released(progress, [&](const ProgressCallback& cb) { return mean_spacing(rows3(p), o, cb); });
      },
      py::arg("positions"), py::arg("k") = 1, py::arg("max_queries") = 0, py::arg("ignore_duplicates") = false,
      py::arg("progress") = py::none(),
      "Mean over points of the mean distance to the k nearest other points (the spacing r); "
      "max_queries > 0: over that many evenly strided points; ignore_duplicates: exact duplicates are not neighbours.");

  m.def(
      "statistical_outlier_mask",
      [](py::handle positions, int k, float std_ratio, py::object progress) {
        auto p = as_matrix<float>(positions, "positions", -1, 3);
        OutlierOptions o;
        o.k = k;
        o.std_ratio = std_ratio;
        std::vector<uint8_t> keep = run_released(progress, [&](const ProgressCallback& cb) {
          return statistical_outlier_mask(rows3(p), o, cb);
        });
        return bool_array(keep);
      },
      py::arg("positions"), py::arg("k") = 16, py::arg("std_ratio") = 2.0, py::arg("progress") = py::none(),
      "(N,) bool, True = keep: mean distance to k nearest others <= mean + std_ratio * std over all points.");
}

}  // namespace rq::py_bind
