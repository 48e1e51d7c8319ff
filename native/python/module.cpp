// The reliquary._native module: one bind_<area>() per file, no logic here.
#include <pybind11/pybind11.h>

#include "reliquary/types.h"

namespace py = pybind11;

namespace rq::py_bind {
void bind_scan_io(py::module_& m);
void bind_point_index(py::module_& m);
void bind_normals(py::module_& m);
void bind_mesh_index(py::module_& m);
void bind_tls_simulator(py::module_& m);
void bind_evaluate(py::module_& m);
void bind_hole_filling(py::module_& m);
void bind_geometry(py::module_& m);
void bind_ball_pivoting(py::module_& m);
void bind_mesh_weld(py::module_& m);
void bind_mesh_simplify(py::module_& m);
void bind_mls_projection(py::module_& m);
void bind_screened_poisson(py::module_& m);
}

PYBIND11_MODULE(_native, m) {
  m.doc() = "Reliquary native library (C++): scan I/O and geometry algorithms.";
  // rq::Cancelled becomes the package's pure-Python reliquary.errors.Cancelled.
  static std::string errors_module;
  const std::string package = py::str(m.attr("__name__")).cast<std::string>();
  errors_module = package.substr(0, package.rfind('.')) + ".errors";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const rq::Cancelled& e) {
      py::object cls = py::module_::import(errors_module.c_str()).attr("Cancelled");
      PyErr_SetString(cls.ptr(), e.what());
    }
  });
  rq::py_bind::bind_scan_io(m);
  rq::py_bind::bind_point_index(m);
  rq::py_bind::bind_normals(m);
  rq::py_bind::bind_mesh_index(m);
  rq::py_bind::bind_tls_simulator(m);
  rq::py_bind::bind_evaluate(m);
  rq::py_bind::bind_hole_filling(m);
  rq::py_bind::bind_geometry(m);
  rq::py_bind::bind_ball_pivoting(m);
  rq::py_bind::bind_mesh_weld(m);
  rq::py_bind::bind_mesh_simplify(m);
  rq::py_bind::bind_mls_projection(m);
  rq::py_bind::bind_screened_poisson(m);
}
