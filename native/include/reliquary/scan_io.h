// Reading and writing scans: Leica .pts/.ptx, .xyz/.txt/.csv and .ply; writing .ply and .pts.
//
// Text formats are memory-mapped and parsed in parallel chunks split at line ends (fast_float
// for numbers). Survey coordinates are kept exact by storing float32 positions relative to a
// double offset, chosen automatically when coordinates are large, and added back on export.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "reliquary/point_cloud.h"

namespace rq {

struct ReadOptions {
  // Global offset to subtract; when unset it is chosen automatically (see auto_offset_above) from
  // the per-axis median of up to 1024 finite rows spread over the file, after any scanner
  // transform: a NaN, inf or far-outlier row cannot decide it.
  std::optional<Eigen::Vector3d> offset;
  // Coordinates whose magnitude exceeds this (metres) get an automatic offset: float32 keeps
  // about 0.1 mm at 1 km, so beyond that precision would be lost.
  double auto_offset_above = 1000.0;
  // Set by read_point_cloud for memory-mapped files (the descriptor of the mapped file): parsed
  // pages are handed back to the kernel as the parse moves on, so peak memory stays near the
  // size of the arrays returned. Leave at -1 when passing your own memory.
  int mapped_file_descriptor = -1;
  // E57 only: the scans to read, each by name or by 0-based index ("3"); empty = every scan.
  std::vector<std::string> scans;
};

struct ReadReport {
  std::string format;           // "pts", "ptx", "xyz", "ply-ascii", "ply-binary-le", ...
  size_t dropped_nonfinite = 0;  // rows with NaN/inf coordinates, dropped and counted
  size_t no_return = 0;          // .ptx cells "0 0 0" (no laser return), skipped
  size_t scans = 0;              // scans (count-line blocks in .pts, headers in .ptx)
};

struct ReadResult {
  PointCloud cloud;
  ReadReport report;
};

// Reads any supported file; the format comes from the extension (.pts .ptx .xyz .txt .csv .ply
// .e57; see e57_io.h for what an E57 read keeps).
// Errors name the file, the line (or byte offset) and the problem: std::invalid_argument for bad
// content, std::runtime_error for an unreadable file, Cancelled when progress returns false.
ReadResult read_point_cloud(const std::string& path, const ReadOptions& options = {},
                            const ProgressCallback& progress = {});

// Same, from bytes in memory; `name` is used in messages and for the format (by extension).
ReadResult read_point_cloud_from_memory(const char* data, size_t size, const std::string& name,
                                        const ReadOptions& options = {}, const ProgressCallback& progress = {});

struct WriteOptions {
  // Write positions as double (world = local + offset). Default: double when the offset is
  // non-zero, so survey coordinates round-trip; float otherwise.
  std::optional<bool> double_precision;
  // E57 only: the ScaledInteger quantum of the coordinates, metres (0.1 mm).
  double e57_resolution = 1e-4;
};

// Writers are atomic: a temporary file in the destination's folder, renamed onto `path` only
// when complete (a failed or cancelled write leaves the old file; writing onto the file just
// read is safe). std::runtime_error names the file when it cannot be written.

// Binary little-endian PLY with every attribute the cloud has, and faces when present.
void write_ply(const std::string& path, const PointCloud& cloud, const WriteOptions& options = {},
               const ProgressCallback& progress = {});

// Leica .pts: a count line, then "x y z intensity r g b" (columns the cloud has); one count-line
// block per station when the cloud has several (in station order), intensity as stored (954,
// 0.4172: the shortest text that reads back the same float).
void write_pts(const std::string& path, const PointCloud& cloud, const WriteOptions& options = {},
               const ProgressCallback& progress = {});

// Writes by extension (.ply, .pts or .e57: write_e57 in e57_io.h).
void write_point_cloud(const std::string& path, const PointCloud& cloud,
                       const WriteOptions& options = {}, const ProgressCallback& progress = {});

}  // namespace rq
