// ASTM E2807 (E57) files: what a file holds (header and XML only), and writing a cloud as E57.
//
// E57 is what Leica Cyclone, FARO Scene, Trimble RealWorks and ReCap export: several scans
// (`data3D`), each with a pose (unit quaternion + translation) and a compressed vector of
// bit-packed records, in 1024-byte pages that each end with a CRC-32C. Reading points goes
// through read_point_cloud (scan_io.h) like every other format: each scan's pose is applied so
// all scans land in one frame, the pose's translation is the scan's station position (as for
// .ptx, so normals orient to the scanners) and `PointCloud::station` keeps the scans apart.
// The paper's 17 Leica P20 stations (section 3.1) would arrive this way from Cyclone.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reliquary/point_cloud.h"
#include "reliquary/scan_io.h"

namespace rq {

// One field of a scan's record prototype, in bytestream order.
struct E57Field {
  std::string name;   // "cartesianX", "intensity", "nor:normalX", "las:pointSourceId", ...
  std::string type;   // "Float", "Integer" or "ScaledInteger"
  int bits = 0;       // bits per record in the bytestream (32 or 64 for Float; 0 = constant)
  int64_t minimum = 0, maximum = 0;  // Integer / ScaledInteger raw limits
  double scale = 1.0, offset = 0.0;  // ScaledInteger: value = raw * scale + offset
  double float_minimum = 0, float_maximum = 0;  // Float: declared limits (when has_limits)
  bool has_limits = false;  // Float only: minimum/maximum attributes present
  bool read = false;        // true when read into the cloud; false: listed only (extensions, ...)
};

// One data3D scan.
struct E57Scan {
  std::string name, guid, description;
  int64_t records = 0;                                    // declared recordCount
  uint64_t file_offset = 0;                               // physical offset of its binary section
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();     // scan frame -> file frame
  bool has_pose = false;
  std::string coordinates;  // "cartesian", "spherical" or "" (no coordinate fields)
  std::vector<E57Field> fields;
  bool has_intensity_limits = false;
  double intensity_minimum = 0, intensity_maximum = 0;
  bool has_color_limits = false;
  double color_minimum[3] = {0, 0, 0}, color_maximum[3] = {0, 0, 0};  // red, green, blue
};

// One images2D entry (listed, never decoded).
struct E57Image {
  std::string name, guid;
  std::string kind;    // "pinhole", "spherical", "cylindrical", "visualReference" or ""
  std::string format;  // "jpeg", "png" or "" (no image blob)
  int64_t width = 0, height = 0;
  int64_t bytes = 0;   // blob length
  std::string associated_scan_guid;
};

struct E57Info {
  uint32_t version_major = 0, version_minor = 0;
  uint64_t physical_length = 0, page_size = 0, xml_offset = 0, xml_length = 0;
  std::string guid, library_version;
  std::vector<E57Scan> scans;
  std::vector<E57Image> images;
};

// What an E57 file holds, from its 48-byte header and its XML section only (the pages holding
// the XML are CRC-checked; no point data is touched, so this is instant on a 10 GB file).
// Errors (std::invalid_argument) name the file and the byte offset or page.
E57Info e57_info(const std::string& path);
E57Info e57_info_from_memory(const char* data, size_t size, const std::string& name);

struct E57WriteOptions {
  double resolution = 1e-4;  // metres: ScaledInteger quantum of the coordinates (0.1 mm)
};

// Writes one data3D per scan (per station when the cloud has stations, else one), each with
// its station's pose when known (.ptx transform, or a translation to the station position),
// otherwise a translation to the cloud's offset, so large survey coordinates stay exact: the
// coordinates are ScaledIntegers relative to the pose, quantised at `resolution`.
//   intensity  Integer when every value is a whole number, else Float; intensityLimits are
//              [0, 1] when the values lie in it, else their range (read back normalised by them)
//   colours    8-bit Integers with colorLimits 0..255 (exact)
//   normals    nor:normalX/Y/Z (the surface-normal extension), rotated into the scan frame
//   labels     "row"/"column" as rowIndex/columnIndex
// The file is written to a temporary file in the same folder and renamed into place when
// complete. Progress in [0, 1]; false cancels (rq::Cancelled, nothing left behind).
void write_e57(const std::string& path, const PointCloud& cloud, const E57WriteOptions& options = {},
               const ProgressCallback& progress = {});

// CRC-32C (Castagnoli), as E57 stores it at the end of every page (big-endian there).
uint32_t crc32c(const void* data, size_t size, uint32_t crc = 0);

}  // namespace rq
