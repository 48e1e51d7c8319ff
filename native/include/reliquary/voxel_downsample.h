// Uniform sampling by a voxel grid (paper 3.3, as PCL's VoxelGrid [AMT*12]): every occupied
// voxel becomes one point at the centroid of the points inside it.
#pragma once
#include <Eigen/Core>

#include "reliquary/types.h"

namespace rq {

struct VoxelDownsampleOptions {
  double voxel_size = 0.01;  // metres, > 0; voxels are anchored at the local origin (0, 0, 0)
};

// One row per occupied voxel, ordered by voxel (z-major, then y, then x: deterministic and
// independent of thread count). Attributes are empty when not given.
//   positions  centroid of the voxel's points (accumulated in double)
//   colors     mean colour, rounded
//   intensity  mean intensity
//   normals    mean normal renormalised; (0, 0, 0) when the normals cancel out
struct VoxelDownsampleResult {
  RowMatX3f positions;
  RowMatX3u8 colors;
  VecXf intensity;
  RowMatX3f normals;
};

// Voxel-grid downsampling.
//   P  #P by 3 positions
//   C  #P by 3 colours or 0 rows;  I  #P intensities or empty;  N  #P by 3 normals or 0 rows
// Points are sorted by voxel key with a parallel LSD radix sort, then each run is averaged.
// Throws std::invalid_argument for voxel_size <= 0 / non-finite, a voxel size so small that
// the grid's cell count overflows 64 bits, non-finite positions, attribute row counts that
// differ from #P; Cancelled. An empty cloud gives an empty result.
VoxelDownsampleResult voxel_downsample(const Eigen::Ref<const RowMatX3f>& P,
                                       const Eigen::Ref<const RowMatX3u8>& C,
                                       const Eigen::Ref<const VecXf>& I,
                                       const Eigen::Ref<const RowMatX3f>& N,
                                       const VoxelDownsampleOptions& options,
    const ProgressCallback& progress = {});

// Positions only.
VoxelDownsampleResult voxel_downsample(const Eigen::Ref<const RowMatX3f>& P,
                                       const VoxelDownsampleOptions& options,
    const ProgressCallback& progress = {});

}  // namespace rq
