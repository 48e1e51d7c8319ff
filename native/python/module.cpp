// The reliquary._native module: one bind_<area>() per file, no logic here.
#include <pybind11/pybind11.h>

#include "reliquary/types.h"

namespace py = pybind11;

namespace rq::py_bind {
// One bind_<area>(module) per bind_<area>.cpp.
using Bind = void(py::module_&);
Bind bind_scan_io, bind_point_index, bind_normals, bind_mesh_index, bind_tls_simulator, bind_evaluate,
    bind_hole_filling, bind_geometry, bind_ball_pivoting, bind_mesh_weld, bind_mesh_simplify, bind_mls_projection;
}  // namespace rq::py_bind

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
  namespace b = rq::py_bind;
  for (b::Bind* bind : {b::bind_scan_io, b::bind_point_index, b::bind_normals, b::bind_mesh_index, b::bind_tls_simulator,
                        b::bind_evaluate, b::bind_hole_filling, b::bind_geometry, b::bind_ball_pivoting,
                        b::bind_mesh_weld, b::bind_mesh_simplify, b::bind_mls_projection})
    bind(m);
}
