// Bindings for pose, planes, segmentation and sampling: pca_frame.h, plane_fit.h, segment.h,
// voxel_downsample.h, poisson_disk.h.
#include "common.h"
#include "reliquary/bounds.h"
#include "reliquary/pca_frame.h"
#include "reliquary/plane_fit.h"
#include "reliquary/poisson_disk.h"
#include "reliquary/segment.h"
#include "reliquary/voxel_downsample.h"

namespace rq::py_bind {

namespace {

template <class T, int Cols>
using MapRows = Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, Cols, Cols == 1 ? Eigen::ColMajor : Eigen::RowMajor>>;

template <class T, int Cols>
MapRows<T, Cols> map_rows(const py::array_t<T, py::array::c_style>& a) {
  return MapRows<T, Cols>(a.data(), a.shape(0), Cols);
}

std::vector<SegmentComponent> components_from(py::handle components) {
  std::vector<SegmentComponent> out;
  if (!py::isinstance<py::sequence>(components) || py::isinstance<py::str>(components))
    throw py::value_error("components: expected a list of components (each a list of plane dicts)");
  size_t k = 0;
  for (py::handle comp : components) {
    ++k;
    const std::string where = "components[" + std::to_string(k - 1) + "]";
    if (!py::isinstance<py::sequence>(comp) || py::isinstance<py::str>(comp) || py::isinstance<py::dict>(comp))
      throw py::value_error(where + ": expected a list of plane dicts");
    SegmentComponent c;
    size_t j = 0;
    for (py::handle plane : comp) {
      const std::string at = where + "[" + std::to_string(j++) + "]";
      if (!py::isinstance<py::dict>(plane)) throw py::value_error(at + ": expected a dict with point, normal, offset, keep");
      py::dict d = py::reinterpret_borrow<py::dict>(plane);
      for (auto item : d) {
        const std::string key = py::str(item.first);
        if (key != "point" && key != "normal" && key != "offset" && key != "keep")
          throw py::value_error(at + ": unknown key '" + key + "' (expected point, normal, offset, keep)");
      }
      if (!d.contains("point") || !d.contains("normal")) throw py::value_error(at + ": needs 'point' and 'normal'");
      CuttingPlane p;
      p.point = vector3(d["point"], at + ".point");
      p.normal = vector3(d["normal"], at + ".normal");
      if (d.contains("offset")) {
        try {
          p.offset = d["offset"].cast<double>();
        } catch (const py::cast_error&) {
          throw py::value_error(at + ".offset: expected a number (metres)");
        }
      }
      if (d.contains("keep")) {
        const std::string keep = py::str(d["keep"]);
        if (keep == "positive") p.side = 1;
        else if (keep == "negative") p.side = -1;
        else throw py::value_error(at + ".keep: expected 'positive' or 'negative', got '" + keep + "'");
      }
      c.planes.push_back(p);
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

void bind_geometry(py::module_& m) {
  m.def(
      "bounds",
      [](py::handle positions) {
        auto P = as_matrix<float>(positions, "positions", -1, 3);
        Bounds b;
        {
          py::gil_scoped_release release;
          b = rq::bounds(map_rows<float, 3>(P));
        }
        return result_dict(b, RQ_FIELD(Bounds, min), RQ_FIELD(Bounds, max), RQ_FIELD(Bounds, finite));
      },
      py::arg("positions"),
      "Axis-aligned bounds of the finite rows: dict(min (3,), max (3,) float32, finite: row count).");
  m.def(
      "pca_frame",
      [](py::object positions, bool upright, py::object progress) {
        auto a = as_matrix<float>(positions, "positions", -1, 3);
        PcaFrame f = run_released(progress, [&](ProgressCallback cb) {
          PcaFrameOptions o;
          o.upright = upright;
          return pca_frame(map_rows<float, 3>(a), o, cb);
        });
        return result_dict(f, RQ_FIELD(PcaFrame, center), RQ_FIELD(PcaFrame, rotation), RQ_FIELD(PcaFrame, eigenvalues),
                           RQ_FIELD(PcaFrame, matrix));
      },
      py::arg("positions"), py::arg("upright") = false, py::arg("progress") = py::none(),
      "PCA frame (paper 3.2): dict(center (3,), rotation (3,3) rows = new x, y, z axes so "
      "aligned = (p - center) @ rotation.T, eigenvalues (3,) variances along them, matrix (4,4)). "
      "upright=True keeps z and rotates about it only.");

  m.def(
      "fit_plane",
      [](py::object points, const std::string& method) {
        auto a = as_matrix<double>(points, "points", -1, 3);
        PlaneFitOptions o;
        o.method = plane_fit_method(method);
        PlaneFit f = fit_plane(map_rows<double, 3>(a), o);
        return result_dict(std::move(f), RQ_FIELD(PlaneFit, point), RQ_FIELD(PlaneFit, normal), RQ_FIELD(PlaneFit, rms),
                           RQ_FIELD(PlaneFit, residuals),
                           RQ_FIELD_AS(PlaneFit, method, [](PlaneFitMethod m) { return py::str(to_string(m)); }));
      },
      py::arg("points"), py::arg("method") = "orthogonal",
      "Plane through >= 3 landmarks: method 'orthogonal' (total least squares, any orientation, "
      "default) or 'z' (the paper's z = a0*x + a1*y + a2). dict(point, normal, rms, residuals "
      "(signed perpendicular distances), method).");

  m.def(
      "segment",
      [](py::object positions, py::object components, py::object progress) {
        auto a = as_matrix<float>(positions, "positions", -1, 3);
        std::vector<SegmentComponent> comps = components_from(components);
        Segmentation s = run_released(progress, [&](ProgressCallback cb) {
          SegmentOptions o;
          return segment(map_rows<float, 3>(a), comps, o, cb);
        });
        return result_dict(std::move(s), RQ_FIELD(Segmentation, labels), RQ_FIELD_AS(Segmentation, counts, AsArray{}));
      },
      py::arg("positions"), py::arg("components"), py::arg("progress") = py::none(),
      "Labels points by components, each a list of cutting planes dict(point, normal, "
      "offset=0.0, keep='positive'|'negative'); a point is kept by a plane when "
      "side*(dot(p - point, normal) - offset) >= 0. First matching component wins (labels "
      "1..K), 0 = remainder. dict(labels (N,) int32, counts (K+1,) int64).");

  m.def(
      "voxel_downsample",
      [](py::object positions, double voxel_size, py::object colors, py::object intensity,
         py::object normals) {
        auto p = as_matrix<float>(positions, "positions", -1, 3);
        const py::ssize_t n = p.shape(0);
        std::optional<py::array_t<uint8_t, py::array::c_style>> c;
        std::optional<py::array_t<float, py::array::c_style>> i, nn;
        if (!colors.is_none()) c = as_matrix<uint8_t>(colors, "colors", n, 3);
        if (!intensity.is_none()) i = as_matrix<float>(intensity, "intensity", n, 1);
        if (!normals.is_none()) nn = as_matrix<float>(normals, "normals", n, 3);
        VoxelDownsampleResult r = run_released(py::none(), [&](ProgressCallback) {
          VoxelDownsampleOptions o;
          o.voxel_size = voxel_size;
          const RowMatX3u8 no_c;
          const VecXf no_i;
          const RowMatX3f no_n;
          return voxel_downsample(
              map_rows<float, 3>(p),
              c ? Eigen::Ref<const RowMatX3u8>(map_rows<uint8_t, 3>(*c)) : Eigen::Ref<const RowMatX3u8>(no_c),
              i ? Eigen::Ref<const VecXf>(map_rows<float, 1>(*i)) : Eigen::Ref<const VecXf>(no_i),
              nn ? Eigen::Ref<const RowMatX3f>(map_rows<float, 3>(*nn)) : Eigen::Ref<const RowMatX3f>(no_n), o);
        });
        using R = VoxelDownsampleResult;
        return result_dict(std::move(r), RQ_FIELD(R, positions), RQ_FIELD_AS(R, colors, if_given(c.has_value())),
                           RQ_FIELD_AS(R, intensity, if_given(i.has_value())),
                           RQ_FIELD_AS(R, normals, if_given(nn.has_value())));
      },
      py::arg("positions"), py::arg("voxel_size"), py::arg("colors") = py::none(),
      py::arg("intensity") = py::none(), py::arg("normals") = py::none(),
      "Voxel-grid downsampling to the centroid of each occupied voxel (PCL VoxelGrid); colours, "
      "intensity, normals averaged (normals renormalised); ordered by voxel. Attributes not "
      "given come back as None.");

  m.def(
      "poisson_disk_sample",
      [](py::object positions, py::object radius, py::object target_count, uint64_t seed,
         py::object progress) {
        auto p = as_matrix<float>(positions, "positions", -1, 3);
        PoissonDiskOptions o;
        if (radius.is_none() == target_count.is_none())
          throw py::value_error("poisson_disk_sample: give exactly one of radius and target_count");
        if (!radius.is_none()) {
          o.radius = radius.cast<double>();
          if (!(o.radius > 0)) throw py::value_error("poisson_disk_sample: radius must be > 0, got " + std::string(py::str(radius)));
        } else {
          o.target_count = target_count.cast<int64_t>();
          if (o.target_count <= 0)
            throw py::value_error("poisson_disk_sample: target_count must be >= 1, got " + std::to_string(o.target_count));
        }
        o.seed = seed;
        PoissonDiskResult r = run_released(progress, [&](ProgressCallback cb) {
          return poisson_disk_sample(map_rows<float, 3>(p), o, cb);
        });
        return py::array_t<int64_t>(r.indices.size(), r.indices.data());
      },
      py::arg("positions"), py::arg("radius") = py::none(), py::arg("target_count") = py::none(),
      py::arg("seed") = 0, py::arg("progress") = py::none(),
      "Poisson-disk subsample: (K,) int64 ascending indices; no two samples closer than radius, "
      "every point within radius of a sample. Exactly one of radius / target_count (a radius "
      "search reaching the count within 1%).");
}

}  // namespace rq::py_bind
