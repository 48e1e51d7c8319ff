// The reliquary._native module: one bind_<area>() per file, no logic here.
#include <pybind11/pybind11.h>

#include <cstring>
#include <stdexcept>

#include "reliquary/types.h"

namespace py = pybind11;

namespace rq::py_bind {
// One bind_<area>(module) per bind_<area>.cpp.
using Bind = void(py::module_&);
Bind bind_scan_io, bind_point_index, bind_normals, bind_mesh_index, bind_tls_simulator, bind_evaluate,
    bind_hole_filling, bind_geometry, bind_ball_pivoting, bind_mesh_weld, bind_mesh_simplify, bind_mls_projection,
    bind_e57, bind_meshopt_codec, bind_registration, bind_screened_poisson, bind_seams, bind_mesh_degenerate;
}  // namespace rq::py_bind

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
  namespace b = rq::py_bind;
  for (b::Bind* bind : {b::bind_scan_io, b::bind_point_index, b::bind_normals, b::bind_mesh_index, b::bind_tls_simulator,
                        b::bind_evaluate, b::bind_hole_filling, b::bind_geometry, b::bind_ball_pivoting,
                        b::bind_mesh_weld, b::bind_mesh_simplify, b::bind_mls_projection, b::bind_e57,
                        b::bind_meshopt_codec, b::bind_registration, b::bind_screened_poisson, b::bind_seams,
                        b::bind_mesh_degenerate})
    bind(m);
}
