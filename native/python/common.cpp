#include "common.h"

#include <algorithm>

namespace rq::py_bind {

std::string describe(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  if (a.ndim() == 1) s += ",";
  return s + ") " + std::string(py::str(a.dtype()));
}

Eigen::Vector3d vector3(py::handle h, const std::string& name) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || a.size() != 3) throw py::value_error(name + ": expected 3 numbers");
  return Eigen::Vector3d(a.data()[0], a.data()[1], a.data()[2]);
}

Eigen::Matrix4d matrix4(py::handle h, const std::string& name) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw py::value_error(name + ": expected a (4, 4) matrix");
  Eigen::Matrix4d M;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) M(i, j) = a.at(i, j);
  return M;
}

py::array_t<bool> bool_array(const std::vector<uint8_t>& mask) {
  py::array_t<bool> a(py::ssize_t(mask.size()));
  std::copy(mask.begin(), mask.end(), a.mutable_data());
  return a;
}

ProgressCallback PythonProgress::callback() {
  if (callable_.is_none()) return {};
  return [this](float value) {
    py::gil_scoped_acquire acquire;
    try {
      py::object r = callable_(value);
      return r.is_none() || r.cast<bool>();
    } catch (py::error_already_set& e) {
      error_.emplace(std::move(e));
      return false;
    }
  };
}

void PythonProgress::rethrow_if_failed() {
  if (error_) {
    py::error_already_set e = std::move(*error_);
    error_.reset();
    throw e;
  }
}

}  // namespace rq::py_bind
