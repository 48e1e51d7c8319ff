// Simplification for the web model: quadric-error edge collapse (Garland & Heckbert 1997) by
// meshoptimizer's meshopt_simplify. Each collapse moves a vertex onto one of its neighbours, so
// the result keeps a subset of the input vertices and per-vertex attributes (scan colours) carry
// over unchanged; a boundary vertex only slides along its boundary. meshoptimizer 0.18 does not
// test the link condition, so some collapses leave an edge with three triangles or fold two
// triangles onto each other; those are dropped afterwards (smallest first), which opens a few
// small holes (about 0.1 % of the triangles on the test sphere, 0.8 % on the 10 M chapel model).
#pragma once
#include <cstdint>

#include "reliquary/types.h"

namespace rq {

struct SimplifyOptions {
  int64_t target_faces = 100000;  // collapse until at most this many triangles (more remain when no
                                  // collapse is left; the clean-up may then drop a few)
  double max_error = 0;           // stop before a collapse's quadric error (vertex-to-plane distance,
                                  // length unit of V) exceeds this: a guide, not a bound on the
                                  // surface distance; 0 = no limit, only target_faces decides
  bool lock_border = false;       // never move a boundary vertex (the outline stays exact)
};

struct SimplifyResult {
  RowMatX3f vertices;             // #K by 3: the kept vertices
  RowMatX3i faces;                // #G by 3, into vertices
  VecXi vertex_map;               // #K: the row of V each kept vertex came from
  double error = 0;               // meshoptimizer's quadric error of the collapses made (unit of V)
  bool reached_target = false;    // #G <= target_faces
  int64_t nonmanifold_faces_dropped = 0;  // triangles left out so that no edge has three
};

// Simplifies (V, F).  V #V by 3, F #F by 3 (triangles).  Faces that become degenerate or repeat
// another's vertices are dropped, and so are the smallest triangles at an edge that would have
// three or more, or two running the same way: no edge of the result has more than two triangles,
// and kept neighbours agree in orientation.
// Throws std::invalid_argument for an empty mesh, non-finite vertices, indices out of range,
// target_faces < 1, or a negative / non-finite max_error. Progress is reported before and after
// the collapse (meshoptimizer has no callback); a false return cancels then, so a cancel during
// the collapse takes effect when it ends.
SimplifyResult simplify_mesh(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                             const SimplifyOptions& options = {}, const ProgressCallback& progress = {});

}  // namespace rq
