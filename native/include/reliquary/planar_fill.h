// Filling planar missing regions from a bounding plane (paper, section 3.4, Figure 9):
// oriented bounding box of a component -> one of its six faces -> a dense plane mesh ->
// rigid ICP to the component points near it -> projection of the points within a threshold ->
// 2D convex hull -> inserted triangle mesh, coloured from nearby points. Beyond the paper:
// a `holes` mode that inserts only where the component's mesh has no surface, colour diffused
// over the plane (Laplacian, seen vertices as Dirichlet constraints) inside big holes, and the
// gap to the original mesh closed by CSRBF (csrbf.h), and a visibility test: the scanners saw
// through free space, so an insert that a station's ray passes on its way to scanned surface
// would hide that surface; the auto face is chosen by that test (then by support), and the
// cells seen through are trimmed from any face's insert.
#pragma once
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reliquary/types.h"

namespace rq {

// An oriented box: centre + axes (columns, right-handed, unit) * half extents.
struct OrientedBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

// PCA-oriented bounding box of #P by 3 points (#P >= 1; non-finite rows are an error).
// trim: along each axis, up to this fraction of the points on either side may lie outside the
// box (then the box reaches 2 % of its extent past the trimmed range, never past the points):
// a few stray returns (mixed pixels, a glimpse through a door) must not move a face off the
// surface it should lie on. 0 = the exact bounding box.
OrientedBox oriented_bounding_box(const Eigen::Ref<const RowMatX3f>& P, double trim = 0.0);

// Face f in 0..5 of a box: axis f / 2, side -1 for even f, +1 for odd f; a plane of two
// triangles. corners 4 by 3 (counter-clockwise seen from outside), normal outward.
struct BoxFace {
  Eigen::Matrix<double, 4, 3, Eigen::RowMajor> corners;
  Eigen::Vector3d normal, centre;
};
BoxFace box_face(const OrientedBox& box, int face);

// Indices (into P) of the 2D convex hull of #P by 2 points, counter-clockwise (Andrew's
// monotone chain); collinear points on the hull are dropped.
std::vector<int32_t> convex_hull_2d(const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>& P);

enum class PlanarFillMode {
  hull,   // the paper: the whole convex hull of the projected points
  holes,  // only where the component's mesh has no surface within coverage_tolerance
};

struct PlanarFillOptions {
  // 0..5, or -1 = auto: with station positions, the face with most points within near_distance
  // among those whose insert hides at most max_hiding_fraction of its cells (visibility test);
  // without stations, the face with most points near.
  int face = -1;
  double box_trim = 0.001;       // oriented_bounding_box's trim: stray points do not inflate the box
  PlanarFillMode mode = PlanarFillMode::holes;
  double spacing = 0;            // grid spacing of the plane mesh; 0 = mean point spacing
  double near_distance = 0;      // points this close to the face plane register it; 0 = 2% of
                                 // the box diagonal
  double project_distance = 0;   // after ICP, points this close are projected; 0 = 3 * spacing
  double coverage_tolerance = 0; // holes mode: mesh within this of a cell, turned less than 30
                                 // degrees from the plane, covers it; 0 = 2 * spacing
  double colour_radius = 0;      // points this close colour a vertex; 0 = 2 * spacing
  double colour_band = 0;        // only points this close to the plane give colour; 0 = 1.5 * spacing
  bool diffuse_colour = true;    // fill the other vertices' colour by Laplacian diffusion
  int icp_iterations = 30;
  float icp_trim = 0.1f;         // trimmed fraction in the plane's ICP
  bool csrbf = true;             // close the gap to the mesh (holes mode, needs a mesh)
  // Constraints from the insert's boundary vertices only: the rim is pulled onto the mesh and,
  // the support being compact, the insert farther than csrbf_support from its boundary stays
  // exactly on the plane. false = every insert vertex near the mesh pulls (the interior then
  // takes on the mesh's noise near the hole's rim).
  bool csrbf_rim_only = true;
  double csrbf_support = 0;      // 0 = 3 * spacing (rim only), 6 * spacing (all vertices)
  double csrbf_max_distance = 0; // 0 = 2 * spacing
  // The convex hull of noisy points overshoots the true outline by about the noise: the insert
  // is clipped to the hull shrunk inward by this much. < 0 = auto: twice the robust spread
  // (1.4826 * median absolute distance) of the projected points about the plane, at most one
  // spacing; 0 = the hull itself.
  double hull_margin = -1;
  // Visibility test (needs the mesh and station positions): a cell of the insert hides scanned
  // surface when the ray from a station through its centre first meets the mesh more than
  // visibility_tolerance (metres, along the plane's normal) behind the plane.
  bool visibility = true;
  double visibility_tolerance = 0;   // 0 = project_distance (3 * spacing)
  double max_hiding_fraction = 0.02; // auto: a face hiding more of its cells than this is rejected
  double candidate_support = 0.1;    // auto: faces with fewer points near than this fraction of
                                     // the best face's are not considered
  int hiding_dilation = 1;           // cells around a hiding cell trimmed with it (cells)
};

// The inserted mesh and what led to it.
struct PlanarFillResult {
  RowMatX3f vertices;            // #V by 3
  RowMatX3i faces;               // #F by 3 (normal = plane_normal)
  RowMatX3u8 colors;             // #V by 3 (empty when the points had no colours)
  int face = -1;                 // the box face used
  Eigen::Vector3d plane_point = Eigen::Vector3d::Zero(), plane_normal = Eigen::Vector3d::Zero();
  Eigen::Matrix4d icp_transform = Eigen::Matrix4d::Identity();
  double icp_rmse = 0;
  int near_points = 0;           // points that registered the plane
  int projected_points = 0;      // points projected onto it
  int hull_vertices = 0;
  double hull_margin = 0;        // the inward offset used
  int diffused_vertices = 0;     // vertices coloured by diffusion
  int csrbf_constraints = 0;
  std::array<int, 6> face_counts{};  // points near each box face
  int stations = 0;              // stations the visibility test used (0: not tested)
  std::array<int, 6> face_open_cells{};    // cells each face's insert would fill (-1: not built)
  std::array<int, 6> face_hiding_cells{};  // of those, cells seen through (-1: not tested)
  std::array<std::string, 6> face_verdicts;  // per face: chosen / rejected / skipped, and why
  int hiding_cells = 0;          // cells of the chosen face seen through (all trimmed)
  int trimmed_cells = 0;         // cells trimmed: the hiding ones grown by hiding_dilation
  double trimmed_area = 0;       // m^2 of those cells
  std::string reason;            // why the insert was trimmed or is empty ("" otherwise)
};

// Fills the planar missing region of a component.
//   P   #P by 3 component points;  C  #P by 3 colours or empty
//   MV, MF  the component's mesh (holes mode, CSRBF and the visibility test; may be empty in hull mode)
//   S   #S by 3 positions of the stations that scanned the component (same frame as P), or
//       empty: no visibility test
// An insert never covers what a station saw through: when every supported face (auto) would,
// the result is empty and `reason` says so. Throws std::invalid_argument when the face asked
// for sees no points (fewer than 3 near it), when holes mode gets no mesh, or on malformed input.
PlanarFillResult planar_fill(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const RowMatX3u8>& C,
                             const Eigen::Ref<const RowMatX3f>& MV, const Eigen::Ref<const RowMatX3i>& MF,
                             const Eigen::Ref<const RowMatX3f>& S, const PlanarFillOptions& options,
                             const ProgressCallback& progress = {});

// The same without stations (no visibility test).
PlanarFillResult planar_fill(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const RowMatX3u8>& C,
                             const Eigen::Ref<const RowMatX3f>& MV, const Eigen::Ref<const RowMatX3i>& MF,
                             const PlanarFillOptions& options = {}, const ProgressCallback& progress = {});

}  // namespace rq
