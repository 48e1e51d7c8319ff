// The global offset of a cloud read from a file: ONE chooser for every reader (.pts, .ptx, .xyz,
// .ply, .e57), so a NaN/inf or far-outlier row, or a scanner at 0 0 0 with a georeferenced
// transform, never decides the offset on its own.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "reliquary/scan_io.h"

namespace rq::detail {

// The offset to subtract from world coordinates: the caller's (options.offset) when given;
// otherwise chosen from `world_samples`, points of the file in world coordinates (AFTER any
// scanner transform), e.g. up to a few thousand rows spread over the file. Non-finite samples
// are ignored; the per-axis median of the rest decides: zero when its magnitude is at most
// options.auto_offset_above, else the median rounded to 100 m. No finite sample: zero.
// Robust to any minority of far outliers (a 1e20 first row cannot move the offset).
Eigen::Vector3d choose_offset(const std::vector<Eigen::Vector3d>& world_samples, const ReadOptions& options);

// How many samples readers gather for choose_offset (spread evenly over the data).
constexpr int kOffsetSamples = 1024;

}  // namespace rq::detail
