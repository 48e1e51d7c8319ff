// Automatic detection and closing of holes in a triangle mesh (beyond the paper, which fills
// missing regions by hand, section 3.4): boundary loops with size, area and planarity, a class
// telling which filler fits, and Liepa's hole filling (P. Liepa, "Filling holes in meshes",
// SGP 2003: minimum-weight triangulation, refinement, fairing) for the small ones.
#pragma once
#include <vector>

#include "reliquary/types.h"

namespace rq {

enum class HoleClass {
  small,   // at most HoleOptions::max_small_edges edges: close by triangulation and fairing
  planar,  // larger and nearly planar: fill from the bounding plane (planar_fill.h)
  curved,  // larger and curved: needs a patch (register_patch / csrbf_deform)
  outer,   // the longest loop of a mesh that is open by nature (e.g. a wall's outline)
};

struct Hole {
  std::vector<int32_t> loop;  // vertex indices in boundary order (the hole on the left)
  int edges = 0;
  double perimeter = 0;       // length unit of V
  double area = 0;            // of a fan triangulation about the loop's centroid
  double planarity = 0;       // RMS distance of the loop to its best-fit plane / sqrt(area)
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
  HoleClass kind = HoleClass::small;
};

struct HoleOptions {
  int max_small_edges = 60;        // loops with at most this many edges are "small"
  double max_planarity = 0.05;     // "planar" when planarity <= this
  bool mark_outer = true;          // mark the loop of largest perimeter as "outer"
};

// Boundary loops of a mesh (edges with one incident triangle), each as a Hole.
//   V  #V by 3;  F  #F by 3 in [0, #V)
// Loops are traced through each vertex's fan of faces, so faces need not be consistently
// oriented; loops through a vertex where several boundaries meet are split at that vertex.
// Throws std::invalid_argument on faces out of range or non-finite vertices.
std::vector<Hole> find_holes(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                             const HoleOptions& options = {});

struct CloseHolesOptions {
  int max_edges = 60;          // close loops with at most this many edges
  bool refine = true;          // Liepa's refinement: split triangles to the surrounding density
  double density = 1.4142135;  // Liepa's alpha (sqrt 2)
  bool fair = true;            // bi-Laplacian fairing of the new vertices (uniform weights), each moved
                               // along its hole's normal only
  bool keep_outer = true;      // never close the loop of largest perimeter
  std::vector<int32_t> keep_open;  // vertex ids: a loop through any of them stays open (openings)
  int max_polygon = 120;       // loops longer than this are first cut by chords into pieces of at
                               // most this many corners (the triangulation is cubic in a piece's size)
};

struct CloseHolesResult {
  RowMatX3f vertices;  // #V' by 3: the originals first, then the new ones
  RowMatX3i faces;     // #F' by 3: the originals first, then the new ones
  int closed = 0;      // loops closed
  int skipped = 0;     // loops not closed: too long, the outer loop, or no manifold triangulation
  int new_vertices = 0, new_faces = 0;
  VecXi face_hole;     // #F' - #F: for each new face, the index of its loop in find_holes' order
  VecXi face_piece;    // #F' - #F: for each new face, its piece (a loop cut by chords has several; a
                       // piece can be removed on its own: its outline is the loop's and chord edges)
};

// Closes small holes (Liepa 2003). Each loop is triangulated by the minimum-weight
// triangulation (weights: largest dihedral angle, then area), refusing any edge already in the
// mesh, so no non-manifold edge is created; then refined and faired. Loops are traced without
// needing consistently oriented faces (the new faces follow the faces around each loop); a loop
// longer than max_polygon is cut by its shortest relative chords first (cost O(n^2) per cut
// instead of O(n^3)), and a triangle without area is only made when nothing else closes a piece.
CloseHolesResult close_holes(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                             const CloseHolesOptions& options = {}, const ProgressCallback& progress = {});

}  // namespace rq
