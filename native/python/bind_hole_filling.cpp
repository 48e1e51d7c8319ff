// Bindings for icp.h, csrbf.h, mesh_holes.h, planar_fill.h, patch_fill.h (paper section 3.4).
#include "common.h"
#include "reliquary/csrbf.h"
#include "reliquary/icp.h"
#include "reliquary/mesh_holes.h"
#include "reliquary/patch_fill.h"
#include "reliquary/planar_fill.h"

namespace rq::py_bind {

namespace {

using Map3f = Eigen::Map<const RowMatX3f>;
using Map3i = Eigen::Map<const RowMatX3i>;
using Map3u8 = Eigen::Map<const RowMatX3u8>;

struct Mat3f {
  py::array_t<float, py::array::c_style> a;
  Map3f map() const { return {a.data(), Eigen::Index(a.shape(0)), 3}; }
};
struct Mat3i {
  py::array_t<int32_t, py::array::c_style> a;
  Map3i map() const { return {a.data(), Eigen::Index(a.shape(0)), 3}; }
};
Mat3f f3(py::handle h, const char* name) { return {as_matrix<float>(h, name, -1, 3)}; }
Mat3i i3(py::handle h, const char* name) {
  if (h.is_none()) return {py::array_t<int32_t, py::array::c_style>(std::vector<py::ssize_t>{0, 3})};
  return {as_matrix<int32_t>(h, name, -1, 3)};
}

IcpMethod parse_method(const std::string& s) {
  if (s == "point_to_point") return IcpMethod::point_to_point;
  if (s == "point_to_plane") return IcpMethod::point_to_plane;
  throw py::value_error("method: expected 'point_to_point' or 'point_to_plane', got '" + s + "'");
}

py::dict icp_dict(IcpResult r) {
  using R = IcpResult;
  return result_dict(std::move(r), RQ_FIELD(R, transform), RQ_FIELD(R, rmse), RQ_FIELD(R, fitness),
                     RQ_FIELD(R, correspondences), RQ_FIELD(R, iterations), RQ_FIELD(R, converged));
}

py::str class_name(HoleClass c) {
  switch (c) {
    case HoleClass::small: return "small";
    case HoleClass::planar: return "planar";
    case HoleClass::curved: return "curved";
    case HoleClass::outer: return "outer";
  }
  return "?";
}

py::dict hole_dict(Hole h) {
  return result_dict(std::move(h), RQ_FIELD_AS(Hole, loop, AsArray{}), RQ_FIELD(Hole, edges), RQ_FIELD(Hole, perimeter),
                     RQ_FIELD(Hole, area), RQ_FIELD(Hole, planarity), RQ_FIELD(Hole, centroid),
                     RQ_FIELD(Hole, normal), RQ_FIELD_AS(Hole, kind, class_name));
}

py::dict box_face_dict(BoxFace f) {
  return result_dict(std::move(f), RQ_FIELD(BoxFace, corners), RQ_FIELD(BoxFace, normal), RQ_FIELD(BoxFace, centre));
}

Eigen::Matrix4d as_transform(py::handle h) {
  return h.is_none() ? Eigen::Matrix4d::Identity() : matrix4(h, "initial");
}

}  // namespace

void bind_hole_filling(py::module_& m) {
  m.def(
      "icp",
      [](py::handle source, py::handle target, py::handle target_faces, const std::string& method,
         int max_iterations, float max_distance, float trim, py::handle initial, py::object progress) {
        auto S = f3(source, "source");
        auto T = f3(target, "target");
        auto TF = i3(target_faces, "target_faces");
        IcpOptions o;
        o.method = parse_method(method);
        o.max_iterations = max_iterations;
        o.max_correspondence_distance = max_distance;
        o.trim_fraction = trim;
        Eigen::Matrix4d init = as_transform(initial);
        IcpResult r = run_released(progress, [&](ProgressCallback cb) { return icp(S.map(), T.map(), TF.map(), o, init, cb); });
        return icp_dict(std::move(r));
      },
      py::arg("source"), py::arg("target"), py::arg("target_faces") = py::none(),
      py::arg("method") = "point_to_point", py::arg("max_iterations") = 50,
      py::arg("max_distance") = std::numeric_limits<float>::infinity(), py::arg("trim") = 0.0f,
      py::arg("initial") = py::none(), py::arg("progress") = py::none(),
      "Rigid ICP of source (N, 3) onto a target cloud (M, 3), or a mesh when target_faces (F, 3) is given.\n"
      "Returns dict(transform (4, 4) source->target, rmse, fitness, correspondences, iterations, converged).");

  m.def("transform_points",
        [](py::handle points, py::handle transform) {
          auto P = f3(points, "points");
          return to_numpy(transform_points(P.map(), as_transform(transform)));
        },
        py::arg("points"), py::arg("transform"), "Applies a (4, 4) rigid transform to (N, 3) points.");

  m.def("wendland_c2", &wendland_c2, py::arg("r"), py::arg("support"),
        "Wendland's phi(r) = (1 - r/R)^4_+ (4 r/R + 1).");

  m.def(
      "csrbf_interpolate",
      [](py::handle centres, py::handle displacements, py::handle queries, double support, double regularization) {
        auto C = f3(centres, "centres");
        auto D = f3(displacements, "displacements");
        auto Q = f3(queries, "queries");
        CsrbfOptions o;
        o.support = support;
        o.regularization = regularization;
        py::gil_scoped_release release;
        RowMatX3f out = csrbf_evaluate(csrbf_fit(C.map(), D.map(), o), Q.map());
        py::gil_scoped_acquire acquire;
        return to_numpy(std::move(out));
      },
      py::arg("centres"), py::arg("displacements"), py::arg("queries"), py::arg("support"),
      py::arg("regularization") = 0.0,
      "Fits the CSRBF field d(centres) = displacements (support R) and returns d(queries) (Q, 3).");

  m.def(
      "csrbf_deform",
      [](py::handle vertices, py::handle faces, py::handle target_vertices, py::handle target_faces,
         double support, double max_distance, double regularization, bool boundary_only,
         double max_normal_angle, py::object progress, bool reject_boundary, double rim_tolerance) {
        auto Vi = f3(vertices, "vertices");
        auto Fi = i3(faces, "faces");
        auto Vo = f3(target_vertices, "target_vertices");
        auto Fo = i3(target_faces, "target_faces");
        CsrbfDeformOptions o;
        o.support = support;
        o.max_distance = max_distance;
        o.regularization = regularization;
        o.boundary_only = boundary_only;
        o.max_normal_angle = max_normal_angle;
        o.reject_boundary = reject_boundary;
        o.rim_tolerance = rim_tolerance;
        CsrbfDeformResult r = run_released(progress, [&](ProgressCallback cb) {
          return csrbf_deform(Vi.map(), Fi.map(), Vo.map(), Fo.map(), o, cb);
        });
        using R = CsrbfDeformResult;
        return result_dict(std::move(r), RQ_FIELD(R, vertices), RQ_FIELD(R, constraints), RQ_FIELD(R, gap_before),
                           RQ_FIELD(R, gap_after));
      },
      py::arg("vertices"), py::arg("faces"), py::arg("target_vertices"), py::arg("target_faces"),
      py::arg("support") = 0.1, py::arg("max_distance") = 0.05, py::arg("regularization") = 1e-6,
      py::arg("boundary_only") = false, py::arg("max_normal_angle") = 60.0, py::arg("progress") = py::none(),
      py::arg("reject_boundary") = true, py::arg("rim_tolerance") = 0.0,
      "Local non-rigid registration (paper Fig. 11) of an insert onto a mesh: dict(vertices, constraints,\n"
      "gap_before, gap_after (inf = no surface within 4 * max_distance)).");

  m.def(
      "find_holes",
      [](py::handle vertices, py::handle faces, int max_small_edges, double max_planarity) {
        auto V = f3(vertices, "vertices");
        auto F = i3(faces, "faces");
        HoleOptions o;
        o.max_small_edges = max_small_edges;
        o.max_planarity = max_planarity;
        std::vector<Hole> holes;
        {
          py::gil_scoped_release release;  // seconds on a merged model: other threads run meanwhile
          holes = find_holes(V.map(), F.map(), o);
        }
        return list_of(hole_dict)(holes);
      },
      py::arg("vertices"), py::arg("faces"), py::arg("max_small_edges") = 60, py::arg("max_planarity") = 0.05,
      "Boundary loops, longest first: list of dict(loop, edges, perimeter, area, planarity, centroid, normal,\n"
      "kind in 'small', 'planar', 'curved', 'outer').");

  m.def(
      "close_holes",
      [](py::handle vertices, py::handle faces, int max_edges, bool refine, bool fair, bool keep_outer,
         std::vector<int32_t> keep_open, py::object progress, int max_polygon) {
        auto V = f3(vertices, "vertices");
        auto F = i3(faces, "faces");
        CloseHolesOptions o;
        o.max_edges = max_edges;
        o.refine = refine;
        o.fair = fair;
        o.keep_outer = keep_outer;
        o.keep_open = std::move(keep_open);
        o.max_polygon = max_polygon;
        CloseHolesResult r = run_released(progress, [&](ProgressCallback cb) { return close_holes(V.map(), F.map(), o, cb); });
        using R = CloseHolesResult;
        return result_dict(std::move(r), RQ_FIELD(R, vertices), RQ_FIELD(R, faces), RQ_FIELD(R, closed),
                           RQ_FIELD(R, skipped), RQ_FIELD(R, new_vertices), RQ_FIELD(R, new_faces),
                           RQ_FIELD(R, face_hole), RQ_FIELD(R, face_piece));
      },
      py::arg("vertices"), py::arg("faces"), py::arg("max_edges") = 60, py::arg("refine") = true,
      py::arg("fair") = true, py::arg("keep_outer") = true, py::arg("keep_open") = std::vector<int32_t>{},
      py::arg("progress") = py::none(), py::arg("max_polygon") = CloseHolesOptions{}.max_polygon,
      "Closes holes of at most max_edges edges (Liepa 2003), except loops through a vertex of keep_open; "
      "loops longer than max_polygon are cut by chords first. face_hole: the find_holes index of each new face, face_piece its piece; "
      "the originals come first in the result.");

  m.def(
      "oriented_bounding_box",
      [](py::handle points, double trim) {
        auto P = f3(points, "points");
        OrientedBox b = oriented_bounding_box(P.map(), trim);
        std::vector<BoxFace> faces;
        for (int f = 0; f < 6; ++f) faces.push_back(box_face(b, f));
        py::dict d = result_dict(b, RQ_FIELD(OrientedBox, centre), RQ_FIELD(OrientedBox, axes),
                                 RQ_FIELD(OrientedBox, half_extents));
        d["faces"] = list_of(box_face_dict)(std::move(faces));  // box_face(b, 0..5)
        return d;
      },
      py::arg("points"), py::arg("trim") = PlanarFillOptions{}.box_trim,
      "PCA-oriented bounding box: dict(centre, axes (columns), half_extents, faces[6]). trim: the fraction "
      "of points per side that may lie outside (stray returns); the default is planar_fill's box.");

  m.def(
      "planar_fill",
      [](py::handle points, py::handle colors, py::handle mesh_vertices, py::handle mesh_faces, int face,
         const std::string& mode, double spacing, double near_distance, double project_distance,
         double coverage_tolerance, bool diffuse_colour, bool csrbf, double csrbf_support, py::object progress,
         bool csrbf_rim_only, double hull_margin, py::handle stations, bool visibility, double visibility_tolerance,
         double max_hiding_fraction, double candidate_support, int hiding_dilation) {
        auto P = f3(points, "points");
        py::array_t<uint8_t, py::array::c_style> C(std::vector<py::ssize_t>{0, 3});
        if (!colors.is_none()) C = as_matrix<uint8_t>(colors, "colors", P.a.shape(0), 3);
        Mat3f MV = mesh_vertices.is_none() ? Mat3f{py::array_t<float, py::array::c_style>(std::vector<py::ssize_t>{0, 3})}
                                          : f3(mesh_vertices, "mesh_vertices");
        auto MF = i3(mesh_faces, "mesh_faces");
        Mat3f S = stations.is_none() ? Mat3f{py::array_t<float, py::array::c_style>(std::vector<py::ssize_t>{0, 3})}
                                     : f3(stations, "stations");
        PlanarFillOptions o;
        o.face = face;
        if (mode == "holes") o.mode = PlanarFillMode::holes;
        else if (mode == "hull") o.mode = PlanarFillMode::hull;
        else throw py::value_error("mode: expected 'holes' or 'hull', got '" + mode + "'");
        o.spacing = spacing;
        o.near_distance = near_distance;
        o.project_distance = project_distance;
        o.coverage_tolerance = coverage_tolerance;
        o.diffuse_colour = diffuse_colour;
        o.csrbf = csrbf;
        o.csrbf_support = csrbf_support;
        o.csrbf_rim_only = csrbf_rim_only;
        o.hull_margin = hull_margin;
        o.visibility = visibility;
        o.visibility_tolerance = visibility_tolerance;
        o.max_hiding_fraction = max_hiding_fraction;
        o.candidate_support = candidate_support;
        o.hiding_dilation = hiding_dilation;
        Map3u8 Cm(C.data(), Eigen::Index(C.shape(0)), 3);
        PlanarFillResult r = run_released(progress, [&](ProgressCallback cb) {
          return planar_fill(P.map(), Cm, MV.map(), MF.map(), S.map(), o, cb);
        });
        using R = PlanarFillResult;
        return result_dict(std::move(r), RQ_FIELD(R, vertices), RQ_FIELD(R, faces), RQ_FIELD(R, colors),
                           RQ_FIELD(R, face), RQ_FIELD(R, plane_point), RQ_FIELD(R, plane_normal),
                           RQ_FIELD(R, icp_transform), RQ_FIELD(R, icp_rmse), RQ_FIELD(R, near_points),
                           RQ_FIELD(R, projected_points), RQ_FIELD(R, hull_vertices), RQ_FIELD(R, hull_margin),
                           RQ_FIELD(R, diffused_vertices), RQ_FIELD(R, csrbf_constraints), RQ_FIELD(R, face_counts),
                           RQ_FIELD(R, stations), RQ_FIELD(R, face_open_cells), RQ_FIELD(R, face_hiding_cells),
                           RQ_FIELD(R, face_verdicts), RQ_FIELD(R, hiding_cells), RQ_FIELD(R, trimmed_cells),
                           RQ_FIELD(R, trimmed_area), RQ_FIELD(R, reason));
      },
      py::arg("points"), py::arg("colors") = py::none(), py::arg("mesh_vertices") = py::none(),
      py::arg("mesh_faces") = py::none(), py::arg("face") = -1, py::arg("mode") = "holes", py::arg("spacing") = 0.0,
      py::arg("near_distance") = 0.0, py::arg("project_distance") = 0.0, py::arg("coverage_tolerance") = 0.0,
      py::arg("diffuse_colour") = true, py::arg("csrbf") = true, py::arg("csrbf_support") = 0.0,
      py::arg("progress") = py::none(), py::arg("csrbf_rim_only") = true, py::arg("hull_margin") = -1.0,
      py::arg("stations") = py::none(), py::arg("visibility") = PlanarFillOptions{}.visibility,
      py::arg("visibility_tolerance") = PlanarFillOptions{}.visibility_tolerance,
      py::arg("max_hiding_fraction") = PlanarFillOptions{}.max_hiding_fraction,
      py::arg("candidate_support") = PlanarFillOptions{}.candidate_support,
      py::arg("hiding_dilation") = PlanarFillOptions{}.hiding_dilation,
      "Bounding-plane fill of a component (paper Fig. 9). face -1 = auto, 0..5 = box face; mode 'holes' (only where\n"
      "the mesh has no surface) or 'hull' (the paper). 0 = default for the distances (see planar_fill.h);\n"
      "csrbf_rim_only: only the insert's boundary pulls onto the mesh; hull_margin: inward clip of the hull\n"
      "(-1 = auto from the noise, 0 = none). stations (S, 3) float32: scanner positions for the visibility\n"
      "test (auto face = best-supported face that hides no scanned surface; cells seen through are trimmed).\n"
      "Returns dict(vertices, faces, colors, face, plane_point, plane_normal, icp_transform, ...).");

  m.def(
      "fit_patch",
      [](py::handle patch_vertices, py::handle patch_faces, py::handle mesh_vertices, py::handle mesh_faces,
         float icp_distance, float icp_trim, double support, double rim_distance, bool rigid, bool deform,
         py::object progress, bool reject_rim, bool boundary_only) {
        auto PV = f3(patch_vertices, "patch_vertices");
        auto PF = i3(patch_faces, "patch_faces");
        auto MV = f3(mesh_vertices, "mesh_vertices");
        auto MF = i3(mesh_faces, "mesh_faces");
        PatchFillOptions o;
        o.max_correspondence_distance = icp_distance;
        o.trim_fraction = icp_trim;
        o.csrbf.support = support;
        o.csrbf.max_distance = rim_distance;
        o.rigid = rigid;
        o.deform = deform;
        o.reject_rim = reject_rim;
        o.csrbf.boundary_only = boundary_only;
        PatchFillResult r = run_released(progress, [&](ProgressCallback cb) {
          return fit_patch(PV.map(), PF.map(), MV.map(), MF.map(), o, cb);
        });
        using R = PatchFillResult;
        return result_dict(std::move(r), RQ_FIELD(R, vertices), RQ_FIELD(R, transform), RQ_FIELD_AS(R, icp, icp_dict),
                           RQ_FIELD(R, constraints), RQ_FIELD(R, gap_rigid), RQ_FIELD(R, gap_after));
      },
      py::arg("patch_vertices"), py::arg("patch_faces"), py::arg("mesh_vertices"), py::arg("mesh_faces"),
      py::arg("icp_distance") = 0.1f, py::arg("icp_trim") = 0.3f, py::arg("support") = 0.0,
      py::arg("rim_distance") = 0.05, py::arg("rigid") = true, py::arg("deform") = true,
      py::arg("progress") = py::none(), py::arg("reject_rim") = true, py::arg("boundary_only") = false,
      "Curved missing region (paper Fig. 10): trimmed ICP of a patch onto the mesh, then CSRBF.\n"
      "reject_rim: pairs ending on the mesh's boundary (the hole's rim) are rejected in both steps;\n"
      "boundary_only: CSRBF constraints from the patch's boundary vertices only.");
}

}  // namespace rq::py_bind
