#include "reliquary/voxel_downsample.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "detail/huge_pages.h"
#include "detail/point_grid.h"

namespace rq {

VoxelDownsampleResult voxel_downsample(const Eigen::Ref<const RowMatX3f>& P,
                                       const Eigen::Ref<const RowMatX3u8>& C,
                                       const Eigen::Ref<const VecXf>& I,
                                       const Eigen::Ref<const RowMatX3f>& N,
                                       const VoxelDownsampleOptions& options,
    const ProgressCallback& progress) {
  const Eigen::Index n = P.rows();
  const auto check = [&](const char* what, Eigen::Index rows) {
    if (rows != 0 && rows != n)
      throw std::invalid_argument(std::string("voxel_downsample: ") + what + ": expected " +
                                  std::to_string(n) + " rows (one per point), got " +
                                  std::to_string(rows));
  };
  check("colors", C.rows());
  check("intensity", I.size());
  check("normals", N.rows());
  report_progress(progress, 0.f);
  const detail::GridFrame g = detail::make_grid_frame(P, options.voxel_size, "voxel_size", "voxel_downsample");
  VoxelDownsampleResult r;
  if (n == 0) return r;
  const std::vector<detail::KeyIndex> sorted = detail::sorted_cell_keys(P, g);
  report_progress(progress, 0.6f);
  const std::vector<size_t> starts = detail::run_starts(sorted);
  const Eigen::Index voxels = Eigen::Index(starts.size() - 1);
  const bool has_c = C.rows() > 0, has_i = I.size() > 0, has_n = N.rows() > 0;
  r.positions.resize(voxels, 3);
  detail::advise_huge_pages(r.positions.data(), size_t(voxels) * 3 * sizeof(float));
  if (has_c) r.colors.resize(voxels, 3);
  if (has_i) r.intensity.resize(voxels);
  if (has_n) r.normals.resize(voxels, 3);
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, voxels, 1 << 12),
                    [&](const tbb::blocked_range<Eigen::Index>& range) {
    for (Eigen::Index v = range.begin(); v != range.end(); ++v) {
      const size_t b = starts[v], e = starts[v + 1];
      const double inv = 1.0 / double(e - b);
      Eigen::Vector3d p = Eigen::Vector3d::Zero(), c = Eigen::Vector3d::Zero(),
                      nn = Eigen::Vector3d::Zero();
      double in = 0;
      for (size_t k = b; k < e; ++k) {
        const uint32_t i = sorted[k].index;
        p += P.row(i).transpose().cast<double>();
        if (has_c) c += C.row(i).transpose().cast<double>();
        if (has_i) in += I[i];
        if (has_n) nn += N.row(i).transpose().cast<double>();
      }
      r.positions.row(v) = (p * inv).cast<float>().transpose();
      if (has_c)
        for (int a = 0; a < 3; ++a) r.colors(v, a) = uint8_t(std::lround(std::min(255.0, c[a] * inv)));
      if (has_i) r.intensity[v] = float(in * inv);
      if (has_n) {
        const double len = nn.norm();
        r.normals.row(v) = (len > 0 && std::isfinite(len) ? Eigen::Vector3d(nn / len) : Eigen::Vector3d::Zero())
                               .cast<float>().transpose();
      }
    }
  });
  report_progress(progress, 1.f);
  return r;
}

VoxelDownsampleResult voxel_downsample(const Eigen::Ref<const RowMatX3f>& P,
                                       const VoxelDownsampleOptions& options,
    const ProgressCallback& progress) {
  return voxel_downsample(P, RowMatX3u8(), VecXf(), RowMatX3f(), options, progress);
}

}  // namespace rq
