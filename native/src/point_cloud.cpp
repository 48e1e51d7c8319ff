#include "reliquary/point_cloud.h"

namespace rq {

namespace {
void check_rows(const char* what, Eigen::Index rows, Eigen::Index n) {
  if (rows != 0 && rows != n)
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(n) +
                                " rows (one per point), got " + std::to_string(rows));
}
}  // namespace

void validate(const PointCloud& c) {
  const Eigen::Index n = c.size();
  check_rows("colors", c.colors.rows(), n);
  check_rows("intensity", c.intensity.size(), n);
  check_rows("normals", c.normals.rows(), n);
  check_rows("station", c.station.size(), n);
  for (const auto& [name, values] : c.labels) check_rows(name.c_str(), values.size(), n);
  for (Eigen::Index i = 0; i < c.station.size(); ++i)
    if (c.station[i] < 0 || c.station[i] >= static_cast<int>(c.stations.size()))
      throw std::invalid_argument("station: point " + std::to_string(i) + " names station " +
                                  std::to_string(c.station[i]) + " but there are " +
                                  std::to_string(c.stations.size()) + " stations");
  for (Eigen::Index f = 0; f < c.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (c.faces(f, k) < 0 || c.faces(f, k) >= n)
        throw std::invalid_argument("faces: face " + std::to_string(f) + " names vertex " +
                                    std::to_string(c.faces(f, k)) + " but there are " +
                                    std::to_string(n) + " vertices");
}

}  // namespace rq
