// Binding for meshopt_codec.h (the web walkthrough's EXT_meshopt_compression buffers).
#include "common.h"
#include "reliquary/meshopt_codec.h"

namespace rq::py_bind {

namespace {
py::bytes to_bytes(const std::vector<uint8_t>& v) { return py::bytes(reinterpret_cast<const char*>(v.data()), v.size()); }
}  // namespace

void bind_meshopt_codec(py::module_& m) {
  m.def(
      "meshopt_order",
      [](py::handle faces, int64_t vertex_count, py::object progress) {
        auto F = as_matrix<int32_t>(faces, "faces", -1, 3);
        Eigen::Map<const RowMatX3i> Fm(F.data(), F.shape(0), 3);
        MeshoptOrderResult r = run_released(progress, [&](ProgressCallback cb) { return meshopt_order(Fm, vertex_count, cb); });
        return result_dict(std::move(r), RQ_FIELD(MeshoptOrderResult, faces), RQ_FIELD(MeshoptOrderResult, vertex_order));
      },
      py::arg("faces"), py::arg("vertex_count"), py::arg("progress") = py::none(),
      "Triangles reordered for the vertex cache, vertices in first-use order (meshoptimizer). Returns "
      "dict(faces (F, 3) int32 into the new order, vertex_order (U,) int32: the input vertex of each output vertex).");
  m.def(
      "meshopt_encode_vertices",
      [](py::handle rows, py::object progress) {
        py::array a = py::array::ensure(rows);
        if (!a || a.ndim() != 2)
          throw py::value_error("rows: expected a (N, S) uint8 array, got " + (a ? describe(a) : std::string("no array")));
        auto R = as_matrix<uint8_t>(a, "rows", -1, a.shape(1));
        Eigen::Map<const RowMatXu8> Rm(R.data(), R.shape(0), R.shape(1));
        std::vector<uint8_t> out = run_released(progress, [&](ProgressCallback cb) { return meshopt_encode_vertices(Rm, cb); });
        return to_bytes(out);
      },
      py::arg("rows"), py::arg("progress") = py::none(),
      "One interleaved vertex stream ((N, S) uint8, S a multiple of 4 <= 256) as meshoptimizer's vertex codec "
      "(EXT_meshopt_compression ATTRIBUTES). Returns bytes.");
  m.def(
      "meshopt_encode_triangles",
      [](py::handle faces, int64_t vertex_count, py::object progress) {
        auto F = as_matrix<int32_t>(faces, "faces", -1, 3);
        Eigen::Map<const RowMatX3i> Fm(F.data(), F.shape(0), 3);
        std::vector<uint8_t> out =
            run_released(progress, [&](ProgressCallback cb) { return meshopt_encode_triangles(Fm, vertex_count, cb); });
        return to_bytes(out);
      },
      py::arg("faces"), py::arg("vertex_count"), py::arg("progress") = py::none(),
      "Triangles as meshoptimizer's index codec (EXT_meshopt_compression TRIANGLES). Returns bytes.");
}

}  // namespace rq::py_bind
