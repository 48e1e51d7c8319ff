// Welding the pieces of a model along their seams (Workflow II "Merge"): component meshes and
// their inserts (closed holes, plane fills, fitted patches) are separate meshes whose rims lie
// on or near each other. Boundary vertices of different pieces closer than a distance are
// merged, closest pairs first, and a weld is undone when it would make an edge or a vertex
// non-manifold, so the welded model stays manifold whenever its pieces are.
#pragma once
#include "reliquary/types.h"

namespace rq {

struct WeldOptions {
  double distance = 0;  // weld boundary vertices of different pieces closer than this;
                        // 0 = half the median boundary edge length (a rim's own spacing)
};

struct WeldResult {
  RowMatX3f vertices;         // #W by 3: the welded vertices (first member's position)
  RowMatX3i faces;            // #G by 3: re-indexed; degenerate and duplicate faces removed
  VecXi vertex_map;           // #V: input vertex -> output vertex
  double distance = 0;        // the weld distance used
  int64_t welded_vertices = 0;  // input vertices merged into another piece's vertex
  int64_t rejected_welds = 0;   // welds undone because they broke manifoldness
  int64_t removed_faces = 0;    // degenerate or duplicate faces dropped
};

// Welds the boundary vertices of different pieces of one mesh.
//   V      #V by 3 vertex positions
//   F      #F by 3 faces (0-based indices into V)
//   piece  #V piece id of each vertex (vertices of one piece are never welded together)
// Throws std::invalid_argument for non-finite positions, out-of-range indices, a piece array
// of the wrong length or a negative / non-finite distance.
WeldResult weld_pieces(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                       const Eigen::Ref<const VecXi>& piece, const WeldOptions& options = {},
                       const ProgressCallback& progress = {});

}  // namespace rq
