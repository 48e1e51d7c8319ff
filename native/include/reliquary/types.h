// Shared types of the Reliquary native library: matrices in numpy's layout, progress, errors.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace rq {

// N by 3 row-major matrices: numpy's layout, so Python arrays map without a copy.
using RowMatX3f = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;
using RowMatX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using RowMatX3i = Eigen::Matrix<int32_t, Eigen::Dynamic, 3, Eigen::RowMajor>;
using RowMatX3u8 = Eigen::Matrix<uint8_t, Eigen::Dynamic, 3, Eigen::RowMajor>;
using VecXf = Eigen::VectorXf;
using VecXi = Eigen::Matrix<int32_t, Eigen::Dynamic, 1>;

// Progress in [0, 1]; returning false cancels (CGAL's contract). Called on the calling thread only.
using ProgressCallback = std::function<bool(float)>;

// Thrown when a progress callback returned false. The operation left its inputs untouched.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("operation cancelled") {}
};

// Reports progress and throws Cancelled when the callback asks to stop.
inline void report_progress(const ProgressCallback& progress, float value) {
  if (progress && !progress(value < 0.f ? 0.f : (value > 1.f ? 1.f : value))) throw Cancelled();
}

}  // namespace rq
