// The point-cloud data model: structure of arrays, float32 positions local to a double offset.
#pragma once
#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "reliquary/types.h"

namespace rq {

// One scanner set-up. Positions are in the same frame as the cloud's world coordinates.
struct Station {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();        // world (offset already added)
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();   // scanner frame -> world (from .ptx)
  bool has_position = false;  // false for scans whose file gives no scanner position (.pts)
  std::string name;  // the scan's name when the file gives one (E57 data3D name), else ""
  std::string guid;  // the scan's GUID when the file gives one (E57), else ""
};

// A point cloud (optionally with faces, when a PLY mesh was read).
//   positions   #P by 3 float32, world = positions + offset
//   colors      #P by 3 uint8, or empty
//   intensity   #P, or empty
//   normals     #P by 3, or empty
//   station     #P station index into `stations`, or empty
//   labels      named #P int32 per-point labels (e.g. "part" from the simulator)
//   faces       #F by 3 vertex indices, or empty
struct PointCloud {
  RowMatX3f positions;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  RowMatX3u8 colors;
  VecXf intensity;
  RowMatX3f normals;
  VecXi station;
  std::vector<Station> stations;
  std::map<std::string, VecXi> labels;
  RowMatX3i faces;

  Eigen::Index size() const { return positions.rows(); }
  bool has_colors() const { return colors.rows() > 0; }
  bool has_intensity() const { return intensity.size() > 0; }
  bool has_normals() const { return normals.rows() > 0; }
  bool has_stations() const { return station.size() > 0; }
};

// Throws std::invalid_argument when an attribute's row count differs from the positions'.
void validate(const PointCloud& cloud);

}  // namespace rq
