// Bindings for reliquary/tls_simulator.h: the chapel scene, the TLS simulator, the writers.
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

// CryptParameters' fields, for to_dict / from_dict.
template <class F>
void for_each_parameter(CryptParameters& p, F&& f) {
  f("bays", p.bays); f("bay_length", p.bay_length); f("width", p.width); f("wall_height", p.wall_height);
  f("vault_rise", p.vault_rise); f("pier_width", p.pier_width); f("pier_depth", p.pier_depth);
  f("arch_depth", p.arch_depth); f("grid", p.grid); f("stack_size", p.stack_size);
  f("bones_per_stack", p.bones_per_stack); f("crania_per_stack", p.crania_per_stack);
}

// Parameters <-> dict, field by field (unknown keys are errors, so typos do not pass); `what`
// names them in messages ("scene", "crypt").
template <class P>
py::dict to_dict(P p) {
  py::dict d;
  for_each_parameter(p, [&](const char* k, auto& v) { d[k] = v; });
  return d;
}

template <class P>
P from_dict(py::object obj, const char* what) {
  P p;
  if (obj.is_none()) return p;
  py::dict d = obj.cast<py::dict>();
  py::dict known = to_dict(p);
  for (auto [k, v] : d)
    if (!known.contains(k)) throw py::value_error(std::string("unknown ") + what + " parameter '" + std::string(py::str(k)) + "'");
  for_each_parameter(p, [&](const char* k, auto& v) {
    if (!d.contains(k)) return;
    try {
      v = d[k].cast<std::decay_t<decltype(v)>>();
    } catch (const py::cast_error&) {
      throw py::value_error(std::string(what) + " parameter '" + k + "': wrong type (" +
                            std::string(py::str(py::type::of(d[k]).attr("__name__"))) + ")");
    }
  });
  return p;
}

py::dict parameters_to_dict(ChapelParameters p) { return to_dict(p); }
ChapelParameters parameters_from_dict(py::object obj) { return from_dict<ChapelParameters>(obj, "scene"); }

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

// Station positions as plain lists (scene.json writes them as they come).
py::object position_list(const Eigen::Vector3d& p) { return py::cast(std::vector<double>{p.x(), p.y(), p.z()}); }

py::dict station_dict(ScanStation s) {
  using S = ScanStation;
  return result_dict(std::move(s), RQ_FIELD_AS(S, position, position_list), RQ_FIELD(S, yaw), RQ_FIELD(S, pose),
                     RQ_FIELD(S, columns), RQ_FIELD(S, rows), RQ_FIELD(S, points));
}

// A simulation summary (the chapel's or the crypt's: the same field names) as a dict.
template <class S>
py::dict summary_dict(S s) {
  return result_dict(std::move(s), RQ_FIELD_AS(S, stations, list_of(station_dict)), RQ_FIELD(S, angular_step_deg),
                     RQ_FIELD(S, points), RQ_FIELD(S, points_per_part), RQ_FIELD(S, triangles_per_part),
                     RQ_FIELD(S, area_per_part), RQ_FIELD(S, vertices), RQ_FIELD(S, triangles),
                     RQ_FIELD(S, generate_seconds), RQ_FIELD(S, scan_seconds), RQ_FIELD(S, write_seconds));
}

RowMatX3d station_rows(const std::vector<Eigen::Vector3d>& v) {
  RowMatX3d st(v.size(), 3);
  for (size_t i = 0; i < v.size(); ++i) st.row(i) = v[i].transpose();
  return st;
}

py::dict crypt_to_dict(CryptParameters p) { return to_dict(p); }
CryptParameters crypt_from_dict(py::object obj) { return from_dict<CryptParameters>(obj, "crypt"); }

py::dict labelled_mesh_dict(ChapelScene s) {
  using M = LabelledMesh;
  py::dict d = result_dict(std::move(s.mesh), RQ_FIELD(M, vertices), RQ_FIELD(M, faces), RQ_FIELD(M, colors),
                           RQ_FIELD(M, vertex_part), RQ_FIELD(M, face_part), RQ_FIELD(M, face_material));
  d["default_stations"] = to_numpy(station_rows(s.default_stations));  // ChapelScene: mesh + stations
  return d;
}

// The scene generate() builds (the GIL released meanwhile) as a dict.
template <class Generate>
py::dict scene_dict(Generate&& generate) {
  ChapelScene s;
  {
    py::gil_scoped_release release;
    s = generate();
  }
  return labelled_mesh_dict(std::move(s));
}

// m.NAME(parameters=None, seed=1): the scene generate(from_dict(parameters), seed) builds, as a dict.
template <class FromDict, class Generate>
void def_scene(py::module_& m, const char* name, FromDict from_dict, Generate generate, const char* doc) {
  m.def(
      name,
      [from_dict, generate](py::object parameters, uint64_t seed) {
        const auto p = from_dict(parameters);
        return scene_dict([&] { return generate(p, seed); });
      },
      py::arg("parameters") = py::none(), py::arg("seed") = 1, doc);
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

  def_scene(m, "generate_chapel", parameters_from_dict, generate_chapel, "The chapel mesh: dict(vertices, faces, colors, vertex_part, face_part, "
            "face_material, default_stations).");

  m.def(
      "chapel_stations",
      [](py::object parameters, int count, uint64_t seed) {
        return to_numpy(station_rows(chapel_stations(parameters_from_dict(parameters), count, seed)));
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
          return simulate_chapel_to_directory(out_dir, p, seed, st, o, out, cb);
        });
        py::dict d = summary_dict(std::move(s));
        d["parameters"] = parameters_to_dict(p);  // the scene parameters used (defaults filled in)
        return d;
      },
      py::arg("out_dir"), py::arg("parameters") = py::none(), py::arg("points") = 1000000,
      py::arg("stations") = py::none(), py::arg("seed") = 1, py::arg("angular_step_deg") = 0.0,
      py::arg("scanner") = py::dict(), py::arg("scan_pts") = true, py::arg("station_files") = true,
      py::arg("decimals") = 4, py::arg("progress") = py::none(),
      "Generates the chapel, scans it and writes truth.ply, scan.ply, scan.pts and stations/ under "
      "out_dir; returns the SimulationSummary fields as a dict (stations, per-part counts indexed by "
      "part id, timings) and the scene parameters used.");
  m.def("default_crypt_parameters", [] { return crypt_to_dict(CryptParameters{}); },
        "The built-in crypt parameters (metres) as a dict; override keys in generate_crypt / simulate_crypt.");
  m.def(
      "crypt_part_names",
      [](py::object parameters) {
        CryptParameters p = crypt_from_dict(parameters);
        std::vector<std::string> names;
        for (int i = 0; i < crypt_part_count(p); ++i) names.push_back(crypt_part_name(i, p));
        return names;
      },
      py::arg("parameters") = py::none(),
      "Crypt part names by id (0 vault, 1 ground, 2 piers, then bay-B-north, bay-B-south, bay-B-stack per bay).");
  def_scene(m, "generate_crypt", crypt_from_dict, generate_crypt, "The crypt mesh: dict(vertices, faces, colors, vertex_part, face_part, "
            "face_material, default_stations).");
  m.def(
      "simulate_crypt",
      [](const std::string& out_dir, py::object parameters, int64_t points, py::object stations, uint64_t seed,
         double angular_step_deg, py::dict scanner, py::object progress) {
        CryptParameters p = crypt_from_dict(parameters);
        auto st = stations_from(stations);
        ScannerOptions o = scanner_from(points, angular_step_deg, seed, scanner);
        CryptSimulationSummary s = run_released(progress, [&](ProgressCallback cb) {
          return simulate_crypt_to_directory(out_dir, p, seed, st, o, cb);
        });
        py::dict d = summary_dict(std::move(s));
        d["parameters"] = crypt_to_dict(p);
        return d;
      },
      py::arg("out_dir"), py::arg("parameters") = py::none(), py::arg("points") = 1000000,
      py::arg("stations") = py::none(), py::arg("seed") = 1, py::arg("angular_step_deg") = 0.0,
      py::arg("scanner") = py::dict(), py::arg("progress") = py::none(),
      "Generates the crypt, scans it station by station streaming to out_dir/scan.ply (never the whole "
      "scan in memory) and writes out_dir/truth.ply; returns the CryptSimulationSummary fields as a dict "
      "(per-part lists indexed by crypt part id) and the crypt parameters used.");
}

}  // namespace rq::py_bind
