// Simplification for the web model: quadric-error edge collapse (Garland & Heckbert 1997) by
// meshoptimizer's meshopt_simplify. Each collapse moves a vertex onto one of its neighbours, so
// the result keeps a subset of the input vertices and per-vertex attributes (scan colours) carry
// over unchanged; a boundary vertex only slides along its boundary, so holes keep their outline
// and the mesh is not torn.
#pragma once
#include <cstdint>

#include "reliquary/types.h"

namespace rq {

struct SimplifyOptions {
  int64_t target_faces = 100000;  // stop at this many triangles (or fewer, when no collapse is left)
  double max_error = 0;           // stop before a collapse moves the surface further than this
                                  // (length unit of V); 0 = no limit, only target_faces decides
  bool lock_border = false;       // never move a boundary vertex (the outline stays exact)
};

struct SimplifyResult {
  RowMatX3f vertices;             // #K by 3: the kept vertices
  RowMatX3i faces;                // #G by 3, into vertices
  VecXi vertex_map;               // #K: the row of V each kept vertex came from
  double error = 0;               // the largest surface deviation of the collapses made (unit of V)
  bool reached_target = false;    // #G <= target_faces
  int64_t nonmanifold_faces_dropped = 0;  // triangles left out so that no edge has three
};

// Simplifies (V, F).  V #V by 3, F #F by 3 (triangles).  Faces that become degenerate or repeat
// another's vertices are dropped, and so are the smallest triangles at an edge that the collapses
// left with three or more (meshoptimizer does not test the link condition): no edge of the
// result has more than two triangles.
// Throws std::invalid_argument for an empty mesh, non-finite vertices, indices out of range,
// target_faces < 1, or a negative / non-finite max_error. Progress is reported before and after
// (meshoptimizer has no callback); a false return cancels before the work starts.
SimplifyResult simplify_mesh(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                             const SimplifyOptions& options = {}, const ProgressCallback& progress = {});

}  // namespace rq
