// Bindings for registration.h (target-less multi-station registration) and its parts: fpfh.h,
// global_match.h, pose_graph.h.
#include "common.h"
#include "reliquary/fpfh.h"
#include "reliquary/registration.h"

namespace rq::py_bind {

namespace {

using Map3f = Eigen::Map<const RowMatX3f>;

py::dict scan_dict(RegisteredScan s) {
  using S = RegisteredScan;
  return result_dict(std::move(s), RQ_FIELD(S, matrix), RQ_FIELD(S, registered), RQ_FIELD(S, rms), RQ_FIELD(S, overlap),
                     RQ_FIELD(S, points));
}

py::dict link_dict(RegistrationLink l) {
  using L = RegistrationLink;
  return result_dict(std::move(l), RQ_FIELD(L, a), RQ_FIELD(L, b), RQ_FIELD(L, transform), RQ_FIELD(L, rms),
                     RQ_FIELD(L, overlap), RQ_FIELD(L, inliers), RQ_FIELD(L, used), RQ_FIELD(L, weight),
                     RQ_FIELD(L, status));
}

void set_options(RegistrationOptions& o, const py::dict& d) {
  for (auto item : d) {
    const std::string k = py::str(item.first);
    py::handle v = item.second;
    if (k == "fine_voxel") o.fine_voxel = v.cast<float>();
    else if (k == "feature_voxel") o.feature_voxel = v.cast<float>();
    else if (k == "normal_radius") o.normal_radius = v.cast<float>();
    else if (k == "feature_radius") o.feature_radius = v.cast<float>();
    else if (k == "keypoint_voxel") o.keypoint_voxel = v.cast<float>();
    else if (k == "max_keypoints") o.max_keypoints = v.cast<int>();
    else if (k == "match_tolerance") o.match_tolerance = v.cast<float>();
    else if (k == "hypotheses") o.hypotheses = v.cast<int>();
    else if (k == "fine_hypotheses") o.fine_hypotheses = v.cast<int>();
    else if (k == "max_free_space") o.max_free_space = v.cast<float>();
    else if (k == "free_space_cell_deg") o.free_space_cell_deg = v.cast<float>();
    else if (k == "free_space_weight") o.free_space_weight = v.cast<float>();
    else if (k == "check_points") o.check_points = v.cast<int>();
    else if (k == "fine_points") o.fine_points = v.cast<int>();
    else if (k == "early_fine_points") o.early_fine_points = v.cast<int>();
    else if (k == "early_coarse_points") o.early_coarse_points = v.cast<int>();
    else if (k == "hopeless_overlap") o.hopeless_overlap = v.cast<float>();
    else if (k == "fine_ratio") o.fine_ratio = v.cast<float>();
    else if (k == "overlap_distance") o.overlap_distance = v.cast<float>();
    else if (k == "plane_distance") o.plane_distance = v.cast<float>();
    else if (k == "min_overlap") o.min_overlap = v.cast<float>();
    else if (k == "ambiguity_ratio") o.ambiguity_ratio = v.cast<float>();
    else if (k == "min_constraint") o.min_constraint = v.cast<float>();
    else if (k == "line_process_distance") o.line_process_distance = v.cast<double>();
    else if (k == "switch_off_weight") o.switch_off_weight = v.cast<double>();
    else if (k == "reference") o.reference = v.cast<int>();
    else if (k == "seed") o.seed = v.cast<uint64_t>();
    else throw py::value_error("register_scans: unknown option '" + k + "'");
  }
}

}  // namespace

void bind_registration(py::module_& m) {
  m.def(
      "register_scans",
      [](py::sequence scans, py::handle viewpoints, py::handle initial, py::dict options, py::object progress) {
        std::vector<py::array_t<float, py::array::c_style>> arrays;
        for (size_t i = 0; i < scans.size(); ++i)
          arrays.push_back(as_matrix<float>(scans[i], ("scans[" + std::to_string(i) + "]").c_str(), -1, 3));
        std::vector<Map3f> maps;
        for (const auto& a : arrays) maps.emplace_back(a.data(), Eigen::Index(a.shape(0)), 3);
        std::vector<Eigen::Ref<const RowMatX3f>> refs;
        for (const Map3f& mp : maps) refs.emplace_back(mp);
        RowMatX3f vp(0, 3);
        if (!viewpoints.is_none()) {
          auto v = as_matrix<float>(viewpoints, "viewpoints", py::ssize_t(scans.size()), 3);
          vp = Map3f(v.data(), v.shape(0), 3);
        }
        std::vector<Eigen::Matrix4d> init;
        if (!initial.is_none()) {
          py::sequence seq = py::reinterpret_borrow<py::sequence>(initial);
          for (size_t i = 0; i < seq.size(); ++i) init.push_back(matrix4(seq[i], "initial[" + std::to_string(i) + "]"));
        }
        RegistrationOptions o;
        set_options(o, options);
        RegistrationResult r = run_released(progress, [&](const ProgressCallback& cb) {
          return register_scans(refs, vp, init, o, cb);
        });
        using R = RegistrationResult;
        return result_dict(std::move(r), RQ_FIELD_AS(R, scans, list_of(scan_dict)),
                           RQ_FIELD_AS(R, links, list_of(link_dict)), RQ_FIELD(R, reference));
      },
      py::arg("scans"), py::arg("viewpoints") = py::none(), py::arg("initial") = py::none(),
      py::arg("options") = py::dict(), py::arg("progress") = py::none(),
      "Target-less registration of scans (list of (N_i, 3) float32, each in its own coordinates).\n"
      "viewpoints: (S, 3) scanner positions in each scan's coordinates (NaN row: unknown) or None;\n"
      "initial: S (4, 4) starting poses (then pairs are only refined) or None; options: dict of\n"
      "RegistrationOptions fields (fine_voxel, feature_voxel, ..., reference, seed).\n"
      "Returns {'scans': [{matrix, registered, rms, overlap, points}], 'links': [{a, b, transform,\n"
      "rms, overlap, inliers, used, weight, status}], 'reference'}; matrix maps scan -> reference.");

  m.def(
      "compute_fpfh",
      [](py::handle positions, py::handle normals, float radius, int max_neighbours, py::object progress) {
        auto p = as_matrix<float>(positions, "positions", -1, 3);
        auto n = as_matrix<float>(normals, "normals", p.shape(0), 3);
        const Map3f P(p.data(), p.shape(0), 3), N(n.data(), n.shape(0), 3);
        FpfhOptions o;
        o.radius = radius;
        o.max_neighbours = max_neighbours;
        RowMatXf f = run_released(progress, [&](const ProgressCallback& cb) { return compute_fpfh(P, N, o, cb); });
        return to_numpy(std::move(f));
      },
      py::arg("positions"), py::arg("normals"), py::arg("radius") = 0.5f, py::arg("max_neighbours") = 100,
      py::arg("progress") = py::none(), "FPFH descriptors (N, 33) float32 (Rusu et al. 2009).");
}

}  // namespace rq::py_bind
