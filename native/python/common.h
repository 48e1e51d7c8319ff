// Helpers shared by the bind_<area>() files: numpy <-> Eigen without copies, result dicts,
// progress callbacks.
#pragma once
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "reliquary/types.h"

namespace rq::py_bind {

namespace py = pybind11;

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

// ---- results: every binding returns its result struct as a dict through result_dict ----------
//   return result_dict(std::move(r), RQ_FIELD(CloseHolesResult, vertices), RQ_FIELD(..., closed));
// The key is the C++ field's own name (the macro spells it once), so Python sees the struct's
// names and never re-keys. RQ_FIELD_AS(S, name, convert) converts a field that has no default
// mapping (nested structs, enums, optional values).

template <class T>
inline constexpr bool moves_to_numpy = false;  // dynamic-size Eigen matrices and vectors
template <class Scalar, int R, int C, int Options, int MR, int MC>
inline constexpr bool moves_to_numpy<Eigen::Matrix<Scalar, R, C, Options, MR, MC>> =
    R == Eigen::Dynamic && (C == 1 || (Options & Eigen::RowMajor));

template <class T>
inline constexpr bool column_major_fixed = false;  // Matrix4d, Matrix3d: C-ordered copies for numpy
template <class Scalar, int R, int C, int Options, int MR, int MC>
inline constexpr bool column_major_fixed<Eigen::Matrix<Scalar, R, C, Options, MR, MC>> =
    R != Eigen::Dynamic && C != Eigen::Dynamic && C > 1 && R > 1 && !(Options & Eigen::RowMajor);

// The Python value of one result field: dynamic Eigen matrices move into numpy (no copy); all
// else through pybind11's casters (numbers, strings, std::vector/std::array -> list, fixed-size
// Eigen -> C-ordered numpy array).
template <class T>
py::object to_python(T&& value) {
  using V = std::decay_t<T>;
  if constexpr (moves_to_numpy<V>) {
    return to_numpy(std::forward<T>(value));
  } else if constexpr (column_major_fixed<V>) {
    return py::cast(Eigen::Matrix<typename V::Scalar, V::RowsAtCompileTime, V::ColsAtCompileTime, Eigen::RowMajor>(value));
  } else {
    return py::cast(std::forward<T>(value));
  }
}
struct AsPython {
  template <class T>
  py::object operator()(T&& value) const { return to_python(std::forward<T>(value)); }
};

template <class S, class T, class Convert>
struct Field {
  const char* name;
  T S::*member;
  Convert convert;
};
template <class S, class T, class Convert = AsPython>
Field<S, T, Convert> make_field(const char* name, T S::*member, Convert convert = {}) {
  return {name, member, std::move(convert)};
}
#define RQ_FIELD(S, name) ::rq::py_bind::make_field(#name, &S::name)
#define RQ_FIELD_AS(S, name, convert) ::rq::py_bind::make_field(#name, &S::name, convert)

// The fields of r (moved out) as a dict, in the order given.
template <class S, class... F>
py::dict result_dict(S r, const F&... fields) {
  py::dict d;
  ((d[fields.name] = py::object(fields.convert(std::move(r.*(fields.member))))), ...);
  return d;
}

// Converters for RQ_FIELD_AS: a std::vector of structs as a list (each through `to_dict`), a
// std::vector or C array of numbers as a 1-D numpy array or a tuple.
template <class ToDict>
auto list_of(ToDict to_dict) {
  return [to_dict](auto&& items) {
    py::list out;
    for (auto& item : items) out.append(to_dict(std::move(item)));
    return out;
  };
}
// An attribute the caller may leave out: its array when it was given, else None.
inline auto if_given(bool given) {
  return [given](auto&& value) { return given ? to_python(std::move(value)) : py::object(py::none()); };
}
struct AsArray {
  template <class T>
  py::object operator()(const std::vector<T>& v) const { return py::array_t<T>(py::ssize_t(v.size()), v.data()); }
};
struct AsTuple {
  template <class T, size_t N>
  py::object operator()(const T (&v)[N]) const {
    py::tuple t(N);
    for (size_t i = 0; i < N; ++i) t[i] = v[i];
    return t;
  }
};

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

// Three numbers (a sequence or an array) as a Vector3d: "name: expected 3 numbers".
Eigen::Vector3d vector3(py::handle h, const std::string& name);
// A (4, 4) matrix: "name: expected a (4, 4) matrix".
Eigen::Matrix4d matrix4(py::handle h, const std::string& name);

// (N,) bool array of a 0/1 mask (the rq functions return masks as std::vector<uint8_t>).
py::array_t<bool> bool_array(const std::vector<uint8_t>& mask);

// A C-contiguous (rows, cols) array of T, converting dtype when needed; `rows` -1 = any.
// Errors say what arrived: "positions: expected (N, 3) float32, got (1000, 4) float64".
template <class T>
py::array_t<T, py::array::c_style> as_matrix(py::handle h, const char* name, py::ssize_t rows, py::ssize_t cols) {
  py::array a = py::array::ensure(h);
  if (!a) throw py::value_error(std::string(name) + ": expected a numpy array, got " + std::string(py::str(py::type::of(h).attr("__name__"))));
  const bool ok = cols == 1 ? (a.ndim() == 1 || (a.ndim() == 2 && a.shape(1) == 1))
                            : (a.ndim() == 2 && a.shape(1) == cols);
  if (!ok || (rows >= 0 && a.shape(0) != rows)) {  // the message only when it is needed: str(dtype) is Python code
    const std::string want = std::string(py::str(py::dtype::of<T>()));
    const std::string shape = cols == 1 ? "(N,)" : "(N, " + std::to_string(cols) + ")";
    throw py::value_error(std::string(name) + ": expected " +
                          (rows >= 0 ? (cols == 1 ? "(" + std::to_string(rows) + ",)" : "(" + std::to_string(rows) + ", " + std::to_string(cols) + ")") : shape) +
                          " " + want + ", got " + describe(a));
  }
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
