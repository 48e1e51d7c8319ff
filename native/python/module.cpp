// The reliquary._native module: one bind_<area>() per file, no logic here.
#include <pybind11/pybind11.h>

#include <cstring>
#include <stdexcept>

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
void bind_e57(py::module_& m);
void bind_meshopt_codec(py::module_& m);
}

namespace {
// Messages may quote bytes of a file or a file name that are not UTF-8: decoded with
// backslashreplace, so Python gets the whole message, never a bare UnicodeDecodeError.
void set_error(PyObject* type, const char* what) {
  PyObject* text = PyUnicode_DecodeUTF8(what, Py_ssize_t(std::strlen(what)), "backslashreplace");
  if (!text) {
    PyErr_Clear();
    PyErr_SetString(type, "error (message not decodable)");
    return;
  }
  PyErr_SetObject(type, text);
  Py_DECREF(text);
}
}  // namespace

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
    } catch (const py::builtin_exception&) {
      throw;  // py::value_error & co.: pybind11's own translation
    } catch (const py::error_already_set&) {
      throw;
    } catch (const std::invalid_argument& e) {
      set_error(PyExc_ValueError, e.what());
    } catch (const std::runtime_error& e) {
      set_error(PyExc_RuntimeError, e.what());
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
  rq::py_bind::bind_e57(m);
  rq::py_bind::bind_meshopt_codec(m);
}
