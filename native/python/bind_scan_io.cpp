// Bindings for reliquary/scan_io.h: readers and writers over numpy arrays.
#include "common.h"
#include "reliquary/scan_io.h"

namespace rq::py_bind {

namespace {

py::dict station_dict(Station s) {
  const bool known = s.has_position;  // no position in the file: None
  return result_dict(std::move(s), RQ_FIELD_AS(Station, position, if_given(known)), RQ_FIELD(Station, transform),
                     RQ_FIELD(Station, name), RQ_FIELD(Station, guid));
}

py::dict labels_dict(std::map<std::string, VecXi>&& labels) {
  py::dict d;
  for (auto& [name, values] : labels) d[py::str(name)] = to_numpy(std::move(values));
  return d;
}

// The cloud's fields; the attributes it lacks are None.
py::dict cloud_dict(PointCloud c) {
  using C = PointCloud;
  const bool colors = c.has_colors(), intensity = c.has_intensity(), normals = c.has_normals(),
             station = c.has_stations(), faces = c.faces.rows() > 0;
  return result_dict(std::move(c), RQ_FIELD(C, positions), RQ_FIELD(C, offset), RQ_FIELD_AS(C, colors, if_given(colors)),
                     RQ_FIELD_AS(C, intensity, if_given(intensity)), RQ_FIELD_AS(C, normals, if_given(normals)),
                     RQ_FIELD_AS(C, station, if_given(station)), RQ_FIELD_AS(C, stations, list_of(station_dict)),
                     RQ_FIELD_AS(C, labels, labels_dict), RQ_FIELD_AS(C, faces, if_given(faces)));
}

template <class Dst, class T>
void copy_rows(Dst& dst, py::handle h, const char* name, py::ssize_t rows, py::ssize_t cols) {
  if (h.is_none()) return;
  auto a = as_matrix<T>(h, name, rows, cols);
  if (cols == 1) {
    dst.resize(a.shape(0), 1);
  } else {
    dst.resize(a.shape(0), cols);
  }
  std::memcpy(dst.data(), a.data(), sizeof(T) * a.size());
}

PointCloud cloud_from_arrays(py::handle positions, py::handle offset, py::handle colors,
                             py::handle intensity, py::handle normals, py::handle station,
                             py::handle stations, py::handle labels, py::handle faces) {
  PointCloud c;
  copy_rows<RowMatX3f, float>(c.positions, positions, "positions", -1, 3);
  const py::ssize_t n = c.positions.rows();
  if (!c.positions.allFinite()) throw py::value_error("positions: contains NaN or inf");
  if (!offset.is_none()) c.offset = vector3(offset, "offset");
  copy_rows<RowMatX3u8, uint8_t>(c.colors, colors, "colors", n, 3);
  copy_rows<VecXf, float>(c.intensity, intensity, "intensity", n, 1);
  copy_rows<RowMatX3f, float>(c.normals, normals, "normals", n, 3);
  copy_rows<VecXi, int32_t>(c.station, station, "station", n, 1);
  if (!stations.is_none()) {
    for (py::handle s : stations) {
      Station st;
      py::object pos = py::reinterpret_borrow<py::object>(s);
      if (py::isinstance<py::dict>(s)) {
        py::dict sd = s.cast<py::dict>();
        pos = sd.contains("position") ? py::object(sd["position"]) : py::none();
        if (sd.contains("transform") && !sd["transform"].is_none()) {
          auto t = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(sd["transform"]);
          if (!t || t.size() != 16) throw py::value_error("stations: each transform must be 4 x 4 numbers");
          for (int r = 0; r < 4; ++r)
            for (int k = 0; k < 4; ++k) st.transform(r, k) = t.data()[4 * r + k];
        }
        if (sd.contains("name") && !sd["name"].is_none()) st.name = py::str(sd["name"]);
        if (sd.contains("guid") && !sd["guid"].is_none()) st.guid = py::str(sd["guid"]);
      }
      if (!pos.is_none()) {
        auto p = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(pos);
        if (!p || p.size() != 3) throw py::value_error("stations: each position must be 3 numbers");
        st.position = Eigen::Vector3d(p.at(0), p.at(1), p.at(2));
        st.has_position = true;
      }
      c.stations.push_back(st);
    }
  }
  if (c.has_stations() && c.stations.empty() && n > 0) c.stations.resize(c.station.maxCoeff() + 1);
  if (!labels.is_none())
    for (auto [k, v] : labels.cast<py::dict>()) {
      const std::string name = py::str(k);
      copy_rows<VecXi, int32_t>(c.labels[name], v, name.c_str(), n, 1);
    }
  copy_rows<RowMatX3i, int32_t>(c.faces, faces, "faces", -1, 3);
  try {
    validate(c);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  return c;
}

// A read's cloud and its report, the same for a file and for bytes in memory.
py::dict read_dict(ReadResult r) {
  py::dict d = cloud_dict(std::move(r.cloud));
  using R = ReadReport;
  d["report"] = result_dict(std::move(r.report), RQ_FIELD(R, format), RQ_FIELD(R, dropped_nonfinite),
                            RQ_FIELD(R, no_return), RQ_FIELD(R, scans));
  return d;
}

}  // namespace

void bind_scan_io(py::module_& m) {
  m.def(
      "read_point_cloud",
      [](const std::string& path, py::object offset, double auto_offset_above, py::object progress,
         py::object scans) {
        ReadOptions o;
        if (!scans.is_none())
          for (py::handle s : scans) o.scans.push_back(py::str(s));
        if (!offset.is_none()) o.offset = vector3(offset, "offset");
        o.auto_offset_above = auto_offset_above;
        ReadResult r = run_released(progress, [&](ProgressCallback cb) { return read_point_cloud(path, o, cb); });
        return read_dict(std::move(r));
      },
      py::arg("path"), py::arg("offset") = py::none(), py::arg("auto_offset_above") = 1000.0,
      py::arg("progress") = py::none(), py::arg("scans") = py::none(),
      "Reads .pts/.ptx/.xyz/.txt/.csv/.ply/.e57 (scans: E57 scans to read, by name or index) into a dict of numpy arrays (positions float32 local "
      "to 'offset', colors uint8, intensity, normals, station, stations, labels, faces, report).");

  m.def(
      "read_point_cloud_buffer",
      [](py::buffer data, const std::string& name, py::object offset, double auto_offset_above) {
        py::buffer_info b = data.request();  // held (and the buffer with it) while the GIL is released
        if (b.ndim != 1 || b.itemsize != 1)
          throw py::value_error("data: expected a 1-D buffer of bytes, got " + std::to_string(b.ndim) +
                                "-D items of " + std::to_string(b.itemsize) + " bytes");
        ReadOptions o;
        if (!offset.is_none()) o.offset = vector3(offset, "offset");
        o.auto_offset_above = auto_offset_above;
        ReadResult r = run_released(py::none(), [&](ProgressCallback) {
          return read_point_cloud_from_memory(static_cast<const char*>(b.ptr), size_t(b.size), name, o);
        });
        return read_dict(std::move(r));
      },
      py::arg("data"), py::arg("name"), py::arg("offset") = py::none(), py::arg("auto_offset_above") = 1000.0,
      "Reads a file's bytes held in memory (bytes, memoryview; the format from name's extension), as "
      "read_point_cloud: the chunks of an out-of-core read (reliquary.outofcore).");

  m.def(
      "write_point_cloud",
      [](const std::string& path, py::object positions, py::object offset, py::object colors,
         py::object intensity, py::object normals, py::object station, py::object stations,
         py::object labels, py::object faces, py::object double_precision, py::object progress,
         double e57_resolution) {
        PointCloud c = cloud_from_arrays(positions, offset, colors, intensity, normals, station,
                                         stations, labels, faces);
        WriteOptions o;
        if (!double_precision.is_none()) o.double_precision = double_precision.cast<bool>();
        o.e57_resolution = e57_resolution;
        run_released(progress, [&](ProgressCallback cb) {
          write_point_cloud(path, c, o, cb);
          return 0;
        });
      },
      py::arg("path"), py::arg("positions"), py::arg("offset") = py::none(),
      py::arg("colors") = py::none(), py::arg("intensity") = py::none(),
      py::arg("normals") = py::none(), py::arg("station") = py::none(),
      py::arg("stations") = py::none(), py::arg("labels") = py::none(),
      py::arg("faces") = py::none(), py::arg("double_precision") = py::none(),
      py::arg("progress") = py::none(), py::arg("e57_resolution") = 1e-4,
      "Writes a binary little-endian .ply, a Leica .pts or an .e57 (by extension; e57_resolution "
      "in metres).");
}

}  // namespace rq::py_bind
