#include "detail/e57_xml.h"

#include <pugixml.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

namespace rq::detail {

namespace {

struct XmlError {
  const std::string& file;
  std::invalid_argument operator()(const pugi::xml_node& n, const std::string& what) const {
    const ptrdiff_t at = n.offset_debug();
    return std::invalid_argument(file + ": XML section" +
                                 (at >= 0 ? ", byte " + std::to_string(at) : std::string()) + ": " + what);
  }
};

std::string path_of(const pugi::xml_node& n) {
  std::string p;
  for (pugi::xml_node x = n; x && x.type() == pugi::node_element; x = x.parent())
    p = std::string(x.name()) + (p.empty() ? "" : "/" + p);
  return p;
}

// An element's text without leading white space ("" when it has none).
const char* number_text(const pugi::xml_node& n) {
  const char* t = n.text().get();
  while (*t == ' ' || *t == '\n' || *t == '\t' || *t == '\r') ++t;
  return t;
}

// The E57 value of an element: Integer/Float text (empty = 0), String (CDATA) text.
int64_t integer_of(const pugi::xml_node& n, int64_t fallback, const XmlError& err) {
  if (!n) return fallback;
  const char* t = number_text(n);
  if (!*t) return 0;
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(t, &end, 10);
  if (end == t || errno == ERANGE) throw err(n, path_of(n) + ": '" + std::string(t).substr(0, 40) + "' is not an integer");
  return v;
}

double float_of(const pugi::xml_node& n, double fallback, const XmlError& err) {
  if (!n) return fallback;
  const char* t = number_text(n);
  if (!*t) return 0.0;
  char* end = nullptr;
  double v = std::strtod(t, &end);
  if (end == t || !std::isfinite(v)) throw err(n, path_of(n) + ": '" + std::string(t).substr(0, 40) + "' is not a finite number");
  return v;
}

int64_t integer_attr(const pugi::xml_node& n, const char* attr, int64_t fallback, const XmlError& err) {
  pugi::xml_attribute a = n.attribute(attr);
  if (!a) return fallback;
  const char* t = a.value();
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(t, &end, 10);
  if (end == t || errno == ERANGE)
    throw err(n, path_of(n) + ": attribute " + attr + "='" + std::string(t).substr(0, 40) + "' is not an integer");
  return v;
}

double float_attr(const pugi::xml_node& n, const char* attr, double fallback, const XmlError& err) {
  pugi::xml_attribute a = n.attribute(attr);
  if (!a) return fallback;
  const char* t = a.value();
  char* end = nullptr;
  double v = std::strtod(t, &end);
  if (end == t || !std::isfinite(v))
    throw err(n, path_of(n) + ": attribute " + attr + "='" + std::string(t).substr(0, 40) + "' is not a finite number");
  return v;
}

std::string string_of(const pugi::xml_node& n) { return n ? std::string(n.text().get()) : std::string(); }

int bits_for_range(int64_t minimum, int64_t maximum) {
  const uint64_t range = uint64_t(maximum) - uint64_t(minimum);
  if (range == 0) return 0;
  return 64 - __builtin_clzll(range);
}

E57Field field_of(const pugi::xml_node& n, const std::string& scan, const XmlError& err) {
  E57Field f;
  f.name = n.name();
  f.type = n.attribute("type").value();
  if (f.type == "Float") {
    const std::string precision = n.attribute("precision").value();
    if (precision.empty() || precision == "double") f.bits = 64;
    else if (precision == "single") f.bits = 32;
    else throw err(n, "scan '" + scan + "': field " + f.name + ": precision '" + precision + "' (expected single or double)");
    f.has_limits = n.attribute("minimum") && n.attribute("maximum");
    f.float_minimum = float_attr(n, "minimum", 0.0, err);
    f.float_maximum = float_attr(n, "maximum", 0.0, err);
  } else if (f.type == "Integer" || f.type == "ScaledInteger") {
    f.minimum = integer_attr(n, "minimum", std::numeric_limits<int64_t>::min(), err);
    f.maximum = integer_attr(n, "maximum", std::numeric_limits<int64_t>::max(), err);
    if (f.maximum < f.minimum)
      throw err(n, "scan '" + scan + "': field " + f.name + ": maximum " + std::to_string(f.maximum) +
                       " < minimum " + std::to_string(f.minimum));
    f.bits = bits_for_range(f.minimum, f.maximum);
    if (f.type == "ScaledInteger") {
      f.scale = float_attr(n, "scale", 1.0, err);
      f.offset = float_attr(n, "offset", 0.0, err);
      if (f.scale == 0.0) throw err(n, "scan '" + scan + "': field " + f.name + ": scale is 0");
    }
  } else {
    throw err(n, "scan '" + scan + "': prototype field " + f.name + " has type '" + f.type +
                     "' (a reader of points expects Float, Integer or ScaledInteger)");
  }
  return f;
}

Eigen::Matrix4d pose_of(const pugi::xml_node& pose, const XmlError& err) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (pugi::xml_node r = pose.child("rotation")) {
    Eigen::Quaterniond q(float_of(r.child("w"), 0.0, err), float_of(r.child("x"), 0.0, err),
                         float_of(r.child("y"), 0.0, err), float_of(r.child("z"), 0.0, err));
    const double norm = q.norm();
    if (!(norm > 1e-12)) throw err(r, "pose rotation is a zero quaternion");
    q.coeffs() /= norm;
    m.topLeftCorner<3, 3>() = q.toRotationMatrix();
  }
  if (pugi::xml_node t = pose.child("translation"))
    m.topRightCorner<3, 1>() = Eigen::Vector3d(float_of(t.child("x"), 0.0, err),
                                               float_of(t.child("y"), 0.0, err),
                                               float_of(t.child("z"), 0.0, err));
  return m;
}

const char* kind_names[][2] = {{"pinholeRepresentation", "pinhole"},
                               {"sphericalRepresentation", "spherical"},
                               {"cylindricalRepresentation", "cylindrical"},
                               {"visualReferenceRepresentation", "visualReference"}};

}  // namespace

void parse_e57_xml(const char* xml, size_t size, const std::string& name, E57Info& info) {
  XmlError err{name};
  pugi::xml_document doc;
  pugi::xml_parse_result ok = doc.load_buffer(xml, size, pugi::parse_default, pugi::encoding_utf8);
  if (!ok)
    throw std::invalid_argument(name + ": XML section, byte " + std::to_string(ok.offset) + ": " +
                                ok.description());
  pugi::xml_node root = doc.child("e57Root");
  if (!root) throw std::invalid_argument(name + ": XML section has no e57Root element");
  info.guid = string_of(root.child("guid"));
  info.library_version = string_of(root.child("e57LibraryVersion"));

  for (pugi::xml_node child : root.child("data3D").children("vectorChild")) {
    E57Scan s;
    s.guid = string_of(child.child("guid"));
    s.name = string_of(child.child("name"));
    s.description = string_of(child.child("description"));
    const std::string label = s.name.empty() ? "#" + std::to_string(info.scans.size()) : s.name;
    if (pugi::xml_node pose = child.child("pose")) {
      s.pose = pose_of(pose, err);
      s.has_pose = true;
    }
    pugi::xml_node points = child.child("points");
    if (!points) throw err(child, "scan '" + label + "' has no points element");
    if (std::string(points.attribute("type").value()) != "CompressedVector")
      throw err(points, "scan '" + label + "': points is not a CompressedVector");
    s.file_offset = uint64_t(integer_attr(points, "fileOffset", -1, err));
    s.records = integer_attr(points, "recordCount", -1, err);
    if (s.records < 0) throw err(points, "scan '" + label + "': recordCount missing or negative");
    if (!points.attribute("fileOffset") || integer_attr(points, "fileOffset", -1, err) < 0)
      throw err(points, "scan '" + label + "': fileOffset missing or negative");
    pugi::xml_node proto = points.child("prototype");
    if (!proto) throw err(points, "scan '" + label + "': no prototype");
    for (pugi::xml_node f : proto.children())
      if (f.type() == pugi::node_element) s.fields.push_back(field_of(f, label, err));
    auto has = [&](const char* n) {
      for (const auto& f : s.fields)
        if (f.name == n) return true;
      return false;
    };
    if (has("cartesianX") && has("cartesianY") && has("cartesianZ")) s.coordinates = "cartesian";
    else if (has("sphericalRange") && has("sphericalAzimuth") && has("sphericalElevation")) s.coordinates = "spherical";
    if (pugi::xml_node l = child.child("intensityLimits")) {
      s.has_intensity_limits = true;
      s.intensity_minimum = float_of(l.child("intensityMinimum"), 0.0, err);
      s.intensity_maximum = float_of(l.child("intensityMaximum"), 0.0, err);
    }
    if (pugi::xml_node l = child.child("colorLimits")) {
      s.has_color_limits = true;
      const char* lo[] = {"colorRedMinimum", "colorGreenMinimum", "colorBlueMinimum"};
      const char* hi[] = {"colorRedMaximum", "colorGreenMaximum", "colorBlueMaximum"};
      for (int c = 0; c < 3; ++c) {
        s.color_minimum[c] = float_of(l.child(lo[c]), 0.0, err);
        s.color_maximum[c] = float_of(l.child(hi[c]), 255.0, err);
      }
    }
    info.scans.push_back(std::move(s));
  }

  for (pugi::xml_node child : root.child("images2D").children("vectorChild")) {
    E57Image im;
    im.guid = string_of(child.child("guid"));
    im.name = string_of(child.child("name"));
    im.associated_scan_guid = string_of(child.child("associatedData3DGuid"));
    for (auto& k : kind_names) {
      pugi::xml_node rep = child.child(k[0]);
      if (!rep) continue;
      im.kind = k[1];
      im.width = integer_of(rep.child("imageWidth"), 0, err);
      im.height = integer_of(rep.child("imageHeight"), 0, err);
      for (const char* blob : {"jpegImage", "pngImage"})
        if (pugi::xml_node b = rep.child(blob)) {
          im.format = std::string(blob) == "jpegImage" ? "jpeg" : "png";
          im.bytes = integer_attr(b, "length", 0, err);
        }
      break;
    }
    info.images.push_back(std::move(im));
  }
}

}  // namespace rq::detail
