// Bindings for reliquary/tls_simulator.h: the chapel scene, the TLS simulator, the writers.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "common.h"
#include "reliquary/tls_simulator.h"

namespace rq::py_bind {

namespace {

// ChapelParameters <-> dict, field by field (unknown keys are errors, so typos do not pass).
template <class F>
void for_each_parameter(ChapelParameters& p, F&& f) {
  f("length", p.length); f("width", p.width); f("wall_height", p.wall_height); f("vault_rise", p.vault_rise);
  f("grid", p.grid); f("shelf_depth", p.shelf_depth); f("shelf_thickness", p.shelf_thickness); f("shelf_bay", p.shelf_bay);
  f("shelf_levels", p.shelf_levels); f("crania_on_floor", p.crania_on_floor);
  f("cranium_length", p.cranium_length); f("cranium_jitter", p.cranium_jitter);
  f("cranium_spacing", p.cranium_spacing); f("back_row_probability", p.back_row_probability);
  f("second_tier_probability", p.second_tier_probability); f("box_core_inset", p.box_core_inset);
  f("cranium_subdivisions", p.cranium_subdivisions); f("box_size", p.box_size);
  f("box_centre_x", p.box_centre_x); f("bones_per_box", p.bones_per_box); f("crania_per_box", p.crania_per_box);
  f("bone_length_min", p.bone_length_min); f("bone_length_max", p.bone_length_max);
  f("bone_radius_min", p.bone_radius_min); f("bone_radius_max", p.bone_radius_max);
  f("door_x", p.door_x); f("door_width", p.door_width); f("door_height", p.door_height);
  f("wall_thickness", p.wall_thickness); f("steps", p.steps); f("step_rise", p.step_rise);
  f("step_tread", p.step_tread);
}

py::dict parameters_to_dict(ChapelParameters p) {
  py::dict d;
  for_each_parameter(p, [&](const char* k, auto& v) { d[k] = v; });
  return d;
}

ChapelParameters parameters_from_dict(py::object obj) {
  ChapelParameters p;
  if (obj.is_none()) return p;
  py::dict d = obj.cast<py::dict>();
  size_t used = 0;
  for_each_parameter(p, [&](const char* k, auto& v) {
    if (!d.contains(k)) return;
    ++used;
    try {
      v = d[k].cast<std::decay_t<decltype(v)>>();
    } catch (const py::cast_error&) {
      throw py::value_error(std::string("scene parameter '") + k + "': wrong type (" +
                            std::string(py::str(py::type::of(d[k]).attr("__name__"))) + ")");
    }
  });
  if (used != d.size()) {
    ChapelParameters defaults;
    py::dict known = parameters_to_dict(defaults);
    for (auto [k, v] : d)
      if (!known.contains(k)) throw py::value_error("unknown scene parameter '" + std::string(py::str(k)) + "'");
  }
  return p;
}

std::vector<Eigen::Vector3d> stations_from(py::object obj) {
  std::vector<Eigen::Vector3d> out;
  if (obj.is_none()) return out;
  auto a = as_matrix<double>(obj, "stations", -1, 3);
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out.emplace_back(a.at(i, 0), a.at(i, 1), a.at(i, 2));
  return out;
}

ScannerOptions scanner_from(int64_t points, double step, uint64_t seed, py::dict scanner) {
  ScannerOptions o;
  o.total_points = points;
  o.angular_step_deg = step;
  o.seed = seed;
  for (auto [k, v] : scanner) {
    const std::string key = py::str(k);
    double x = v.cast<double>();
    if (key == "min_range") o.min_range = x;
    else if (key == "max_range") o.max_range = x;
    else if (key == "range_noise") o.range_noise = x;
    else if (key == "range_noise_per_m") o.range_noise_per_m = x;
    else if (key == "elevation_min_deg") o.elevation_min_deg = x;
    else if (key == "elevation_max_deg") o.elevation_max_deg = x;
    else throw py::value_error("unknown scanner parameter '" + key + "'");
  }
  return o;
}

py::dict station_dict(const ScanStation& s) {
  py::dict d;
  d["position"] = std::vector<double>{s.position.x(), s.position.y(), s.position.z()};
  d["yaw"] = s.yaw;
  Eigen::Matrix<double, 4, 4, Eigen::RowMajor> pose = s.pose;
  d["pose"] = py::array_t<double>({4, 4}, pose.data());
  d["columns"] = s.columns;
  d["rows"] = s.rows;
  d["points"] = s.points;
  return d;
}

}  // namespace

void bind_tls_simulator(py::module_& m) {
  m.def("chapel_part_names", [] {
    std::vector<std::string> names;
    for (int i = 0; i < kChapelPartCount; ++i) names.push_back(chapel_part_name(i));
    return names;
  }, "Part names by id (0 roof, 1 entrance, 2 ground, 3..7 wall-shelf-1..5, 8 box-1, 9 box-2).");
  m.def("chapel_material_names", [] {
    std::vector<std::string> names;
    for (int i = 0; i < kMaterialCount; ++i) names.push_back(material_name(i));
    return names;
  });
  m.def("default_chapel_parameters", [] { return parameters_to_dict(ChapelParameters{}); },
        "The built-in chapel parameters (metres) as a dict; override keys in simulate_chapel().");

  m.def(
      "generate_chapel",
      [](py::object parameters, uint64_t seed) {
        ChapelParameters p = parameters_from_dict(parameters);
        ChapelScene s;
        {
          py::gil_scoped_release release;
          s = generate_chapel(p, seed);
        }
        py::dict d;
        d["vertices"] = to_numpy(std::move(s.mesh.vertices));
        d["faces"] = to_numpy(std::move(s.mesh.faces));
        d["colors"] = to_numpy(std::move(s.mesh.colors));
        d["vertex_part"] = to_numpy(std::move(s.mesh.vertex_part));
        d["face_part"] = to_numpy(std::move(s.mesh.face_part));
        d["face_material"] = to_numpy(std::move(s.mesh.face_material));
        RowMatX3d st(s.default_stations.size(), 3);
        for (size_t i = 0; i < s.default_stations.size(); ++i) st.row(i) = s.default_stations[i].transpose();
        d["stations"] = to_numpy(std::move(st));
        return d;
      },
      py::arg("parameters") = py::none(), py::arg("seed") = 1,
      "The chapel mesh: dict(vertices, faces, colors, vertex_part, face_part, face_material, stations).");

  m.def(
      "chapel_stations",
      [](py::object parameters, int count, uint64_t seed) {
        auto v = chapel_stations(parameters_from_dict(parameters), count, seed);
        RowMatX3d st(v.size(), 3);
        for (size_t i = 0; i < v.size(); ++i) st.row(i) = v[i].transpose();
        return to_numpy(std::move(st));
      },
      py::arg("parameters") = py::none(), py::arg("count") = 17, py::arg("seed") = 1);

  m.def(
      "simulate_chapel",
      [](const std::string& out_dir, py::object parameters, int64_t points, py::object stations, uint64_t seed,
         double angular_step_deg, py::dict scanner, bool scan_pts, bool station_files, int decimals,
         py::object progress) {
        ChapelParameters p = parameters_from_dict(parameters);
        auto st = stations_from(stations);
        ScannerOptions o = scanner_from(points, angular_step_deg, seed, scanner);
        SimulationOutputs out;
        out.scan_pts = scan_pts;
        out.station_files = station_files;
        out.decimals = decimals;
        SimulationSummary s = run_released(progress, [&](ProgressCallback cb) {
          o.progress = cb;
          return simulate_chapel_to_directory(out_dir, p, seed, st, o, out);
        });
        py::dict d;
        py::list sl;
        for (const auto& x : s.stations) sl.append(station_dict(x));
        d["stations"] = sl;
        d["angular_step_deg"] = s.angular_step_deg;
        d["points"] = s.points;
        d["vertices"] = s.vertices;
        d["triangles"] = s.triangles;
        py::list parts;
        for (int i = 0; i < kChapelPartCount; ++i) {
          py::dict pd;
          pd["id"] = i;
          pd["name"] = chapel_part_name(i);
          pd["points"] = s.points_per_part[i];
          pd["triangles"] = s.triangles_per_part[i];
          pd["area"] = s.area_per_part[i];
          parts.append(pd);
        }
        d["parts"] = parts;
        d["seconds"] = py::dict(py::arg("generate") = s.generate_seconds, py::arg("scan") = s.scan_seconds,
                                py::arg("write") = s.write_seconds);
        d["parameters"] = parameters_to_dict(p);
        return d;
      },
      py::arg("out_dir"), py::arg("parameters") = py::none(), py::arg("points") = 1000000,
      py::arg("stations") = py::none(), py::arg("seed") = 1, py::arg("angular_step_deg") = 0.0,
      py::arg("scanner") = py::dict(), py::arg("scan_pts") = true, py::arg("station_files") = true,
      py::arg("decimals") = 4, py::arg("progress") = py::none(),
      "Generates the chapel, scans it and writes truth.ply, scan.ply, scan.pts and stations/ under "
      "out_dir; returns a summary dict (stations, parts, counts, timings, parameters).");
}

}  // namespace rq::py_bind
