// Per-format readers behind read_point_cloud (scan_io.cpp dispatches on the extension).
#pragma once
#include <string>

#include "reliquary/scan_io.h"

namespace rq::detail {

ReadResult read_pts(const char* data, size_t size, const std::string& name, const ReadOptions& o);
ReadResult read_ptx(const char* data, size_t size, const std::string& name, const ReadOptions& o);
ReadResult read_xyz(const char* data, size_t size, const std::string& name, const ReadOptions& o);
ReadResult read_ply(const char* data, size_t size, const std::string& name, const ReadOptions& o);
ReadResult read_e57(const char* data, size_t size, const std::string& name, const ReadOptions& o);  // e57_io.cpp

// The offset to subtract, given the first point read: the caller's, or a round one when
// coordinates are too large for float32.
Eigen::Vector3d choose_offset(const Eigen::Vector3d& first_point, const ReadOptions& o);

// Lower-cased extension without the dot ("" when none).
std::string extension_of(const std::string& path);

}  // namespace rq::detail
