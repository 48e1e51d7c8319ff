// Bindings for reliquary/e57_io.h: what an E57 file holds (header + XML only).
#include <pybind11/stl.h>

#include "common.h"
#include "reliquary/e57_io.h"

namespace rq::py_bind {

namespace {

py::dict field_to_dict(const E57Field& f) {
  py::dict d;
  d["name"] = f.name;
  d["type"] = f.type;
  d["bits"] = f.bits;
  d["minimum"] = f.minimum;
  d["maximum"] = f.maximum;
  d["scale"] = f.scale;
  d["offset"] = f.offset;
  d["float_minimum"] = f.float_minimum;
  d["float_maximum"] = f.float_maximum;
  d["has_limits"] = f.has_limits;
  d["read"] = f.read;
  return d;
}

py::dict scan_to_dict(const E57Scan& s) {
  py::dict d;
  d["name"] = s.name;
  d["guid"] = s.guid;
  d["description"] = s.description;
  d["records"] = s.records;
  d["file_offset"] = s.file_offset;
  Eigen::Matrix<double, 4, 4, Eigen::RowMajor> pose = s.pose;
  d["pose"] = py::array_t<double>({4, 4}, pose.data());
  d["has_pose"] = s.has_pose;
  d["coordinates"] = s.coordinates;
  py::list fields;
  for (const auto& f : s.fields) fields.append(field_to_dict(f));
  d["fields"] = fields;
  d["has_intensity_limits"] = s.has_intensity_limits;
  d["intensity_minimum"] = s.intensity_minimum;
  d["intensity_maximum"] = s.intensity_maximum;
  d["has_color_limits"] = s.has_color_limits;
  d["color_minimum"] = py::make_tuple(s.color_minimum[0], s.color_minimum[1], s.color_minimum[2]);
  d["color_maximum"] = py::make_tuple(s.color_maximum[0], s.color_maximum[1], s.color_maximum[2]);
  return d;
}

}  // namespace

void bind_e57(py::module_& m) {
  m.def(
      "e57_info",
      [](const std::string& path) {
        E57Info info;
        {
          py::gil_scoped_release release;
          info = e57_info(path);
        }
        py::dict d;
        d["version_major"] = info.version_major;
        d["version_minor"] = info.version_minor;
        d["physical_length"] = info.physical_length;
        d["page_size"] = info.page_size;
        d["xml_offset"] = info.xml_offset;
        d["xml_length"] = info.xml_length;
        d["guid"] = info.guid;
        d["library_version"] = info.library_version;
        py::list scans;
        for (const auto& s : info.scans) scans.append(scan_to_dict(s));
        d["scans"] = scans;
        py::list images;
        for (const auto& im : info.images) {
          py::dict i;
          i["name"] = im.name;
          i["guid"] = im.guid;
          i["kind"] = im.kind;
          i["format"] = im.format;
          i["width"] = im.width;
          i["height"] = im.height;
          i["bytes"] = im.bytes;
          i["associated_scan_guid"] = im.associated_scan_guid;
          images.append(i);
        }
        d["images"] = images;
        return d;
      },
      py::arg("path"),
      "What an E57 file holds, from its header and XML only (no point data read): a dict with "
      "the E57Info fields; scans and images as lists of dicts (E57Scan / E57Image fields).");
}

}  // namespace rq::py_bind
