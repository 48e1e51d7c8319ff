// Bindings for reliquary/e57_io.h: what an E57 file holds (header + XML only).
#include "common.h"
#include "reliquary/e57_io.h"

namespace rq::py_bind {

namespace {

py::dict field_dict(E57Field f) {
  using F = E57Field;
  return result_dict(std::move(f), RQ_FIELD(F, name), RQ_FIELD(F, type), RQ_FIELD(F, bits), RQ_FIELD(F, minimum),
                     RQ_FIELD(F, maximum), RQ_FIELD(F, scale), RQ_FIELD(F, offset), RQ_FIELD(F, float_minimum),
                     RQ_FIELD(F, float_maximum), RQ_FIELD(F, has_limits), RQ_FIELD(F, read));
}

py::dict scan_dict(E57Scan s) {
  using S = E57Scan;
  return result_dict(std::move(s), RQ_FIELD(S, name), RQ_FIELD(S, guid), RQ_FIELD(S, description),
                     RQ_FIELD(S, records), RQ_FIELD(S, file_offset), RQ_FIELD(S, pose), RQ_FIELD(S, has_pose),
                     RQ_FIELD(S, coordinates), RQ_FIELD_AS(S, fields, list_of(field_dict)),
                     RQ_FIELD(S, has_intensity_limits), RQ_FIELD(S, intensity_minimum),
                     RQ_FIELD(S, intensity_maximum), RQ_FIELD(S, has_color_limits),
                     RQ_FIELD_AS(S, color_minimum, AsTuple{}), RQ_FIELD_AS(S, color_maximum, AsTuple{}));
}

py::dict image_dict(E57Image im) {
  using I = E57Image;
  return result_dict(std::move(im), RQ_FIELD(I, name), RQ_FIELD(I, guid), RQ_FIELD(I, kind), RQ_FIELD(I, format),
                     RQ_FIELD(I, width), RQ_FIELD(I, height), RQ_FIELD(I, bytes), RQ_FIELD(I, associated_scan_guid));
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
        using E = E57Info;
        return result_dict(std::move(info), RQ_FIELD(E, version_major), RQ_FIELD(E, version_minor),
                           RQ_FIELD(E, physical_length), RQ_FIELD(E, page_size), RQ_FIELD(E, xml_offset),
                           RQ_FIELD(E, xml_length), RQ_FIELD(E, guid), RQ_FIELD(E, library_version),
                           RQ_FIELD_AS(E, scans, list_of(scan_dict)), RQ_FIELD_AS(E, images, list_of(image_dict)));
      },
      py::arg("path"),
      "What an E57 file holds, from its header and XML only (no point data read): a dict with "
      "the E57Info fields; scans and images as lists of dicts (E57Scan / E57Image fields).");
}

}  // namespace rq::py_bind
