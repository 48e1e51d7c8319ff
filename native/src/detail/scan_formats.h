// Per-format readers behind read_point_cloud (scan_io.cpp dispatches on the extension).
#pragma once
#include <string>

#include "detail/global_offset.h"
#include "reliquary/scan_io.h"

namespace rq::detail {

ReadResult read_pts(const char* data, size_t size, const std::string& name, const ReadOptions& o,
                    const ProgressCallback& progress);
ReadResult read_ptx(const char* data, size_t size, const std::string& name, const ReadOptions& o,
                    const ProgressCallback& progress);
ReadResult read_xyz(const char* data, size_t size, const std::string& name, const ReadOptions& o,
                    const ProgressCallback& progress);
ReadResult read_ply(const char* data, size_t size, const std::string& name, const ReadOptions& o,
                    const ProgressCallback& progress);
ReadResult read_e57(const char* data, size_t size, const std::string& name, const ReadOptions& o,
                    const ProgressCallback& progress);  // e57_io.cpp

// The offset: choose_offset(world_samples, options) in detail/global_offset.h (every reader).

// Lower-cased extension without the dot ("" when none).
std::string extension_of(const std::string& path);

}  // namespace rq::detail
