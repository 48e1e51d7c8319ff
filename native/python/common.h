// Helpers shared by the bind_<area>() files: numpy <-> Eigen without copies, progress callbacks.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "reliquary/types.h"

namespace rq::py_bind {

namespace py = pybind11;
// Results are built as py::dict("field"_a = value, ...): the keys are the C++ field names.
using namespace pybind11::literals;

// Moves an Eigen matrix to the heap and returns a numpy array that owns it (no copy).
template <class M>
py::array to_numpy(M&& matrix) {
  using Plain = std::decay_t<M>;
  using Scalar = typename Plain::Scalar;
  auto* owned = new Plain(std::forward<M>(matrix));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<Plain*>(p); });
  if constexpr (Plain::ColsAtCompileTime == 1) {
    return py::array_t<Scalar>({owned->size()}, {sizeof(Scalar)}, owned->data(), free_when_done);
  } else {
    static_assert(Plain::IsRowMajor, "only row-major matrices map to numpy without a copy");
    return py::array_t<Scalar>({owned->rows(), owned->cols()},
                               {sizeof(Scalar) * owned->cols(), sizeof(Scalar)}, owned->data(),
                               free_when_done);
  }
}

std::string describe(const py::array& a);  // "(N, 4) float64"

// Eigen views of arrays from as_matrix (no copy; valid while the array lives), so the bindings
// hand numpy data to the rq functions' `const Eigen::Ref<const ...>&` inputs.
inline Eigen::Map<const RowMatX3f> rows3(const py::array_t<float, py::array::c_style>& a) {
  return {a.data(), Eigen::Index(a.shape(0)), 3};
}
inline Eigen::Map<const RowMatX3i> rows3(const py::array_t<int32_t, py::array::c_style>& a) {
  return {a.data(), Eigen::Index(a.shape(0)), 3};
}
inline Eigen::Map<const VecXi> column(const py::array_t<int32_t, py::array::c_style>& a) {
  return {a.data(), Eigen::Index(a.shape(0))};
}

// (N,) bool array of a 0/1 mask (the rq functions return masks as std::vector<uint8_t>).
py::array_t<bool> bool_array(const std::vector<uint8_t>& mask);

// A C-contiguous (rows, cols) array of T, converting dtype when needed; `rows` -1 = any.
// Errors say what arrived: "positions: expected (N, 3) float32, got (1000, 4) float64".
template <class T>
py::array_t<T, py::array::c_style> as_matrix(py::handle h, const char* name, py::ssize_t rows, py::ssize_t cols) {
  py::array a = py::array::ensure(h);
  if (!a) throw py::value_error(std::string(name) + ": expected a numpy array, got " + std::string(py::str(py::type::of(h).attr("__name__"))));
  const std::string want = std::string(py::str(py::dtype::of<T>()));
  const std::string shape = cols == 1 ? "(N,)" : "(N, " + std::to_string(cols) + ")";
  const bool ok = cols == 1 ? (a.ndim() == 1 || (a.ndim() == 2 && a.shape(1) == 1))
                            : (a.ndim() == 2 && a.shape(1) == cols);
  if (!ok || (rows >= 0 && a.shape(0) != rows))
    throw py::value_error(std::string(name) + ": expected " +
                          (rows >= 0 ? (cols == 1 ? "(" + std::to_string(rows) + ",)" : "(" + std::to_string(rows) + ", " + std::to_string(cols) + ")") : shape) +
                          " " + want + ", got " + describe(a));
  return py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(a);
}

// A triangle mesh from Python, checked as (N, 3) float32 vertices and (M, 3) int32 faces; errors
// name them `what` + "vertices" / "faces" (what = "reference " gives "reference vertices: ...").
struct MeshArrays {
  py::array_t<float, py::array::c_style> vertices;
  py::array_t<int32_t, py::array::c_style> faces;
  Eigen::Map<const RowMatX3f> V() const { return rows3(vertices); }
  Eigen::Map<const RowMatX3i> F() const { return rows3(faces); }
};
inline MeshArrays mesh_arrays(py::handle vertices, py::handle faces, const std::string& what = "") {
  return {as_matrix<float>(vertices, (what + "vertices").c_str(), -1, 3),
          as_matrix<int32_t>(faces, (what + "faces").c_str(), -1, 3)};
}

// Parses a string option: `choices` in the order the error lists them, e.g.
// "backend: expected 'auto', 'nanoflann' or 'embree', got 'x'".
template <class E>
E parse_choice(const std::string& s, const char* name, std::initializer_list<std::pair<const char*, E>> choices) {
  std::string expected;
  size_t k = 0;
  for (const auto& [word, value] : choices) {
    if (s == word) return value;
    expected += k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ";
    expected += "'" + std::string(word) + "'";
    ++k;
  }
  throw py::value_error(std::string(name) + ": expected " + expected + ", got '" + s + "'");
}

// Wraps a Python callable as a ProgressCallback that may be called with the GIL released.
// A Python exception raised by the callable cancels the work and is re-raised afterwards.
class PythonProgress {
 public:
  explicit PythonProgress(py::object callable) : callable_(std::move(callable)) {}
  ProgressCallback callback();
  void rethrow_if_failed();  // call with the GIL held

 private:
  py::object callable_;
  std::optional<py::error_already_set> error_;
};

// Runs f with the GIL released and progress wired; rethrows a callback's exception.
template <class F>
auto run_released(py::object progress, F&& f) {
  PythonProgress p(progress);
  ProgressCallback cb = p.callback();
  try {
    py::gil_scoped_release release;
    return f(cb);
  } catch (const Cancelled&) {
    p.rethrow_if_failed();
    throw;
  }
}

}  // namespace rq::py_bind
