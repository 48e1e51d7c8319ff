// Zero-area triangles out of a mesh (beyond the paper: viewers and distance queries trip on
// them). Welding pieces (mesh_weld.h), closing collinear rims (mesh_holes.h) and simplifying
// leave slivers: triangles whose three corners are collinear or repeated. They are removed
// without opening the surface where possible:
//   1. flips: a sliver (a, b, o) with o on its longest edge ab is removed by flipping ab with the
//      neighbouring triangle (b, a, d) into (a, d, o) and (d, b, o) (only when the edge o-d does
//      not exist yet); on the boundary (no neighbour), on a non-manifold edge or with repeated
//      vertices the sliver is dropped (it covers nothing);
//   2. collapses: a sliver a flip cannot remove goes by collapsing its middle vertex o onto the
//      nearer end of its longest edge, where the link condition holds (the two vertices share
//      no neighbour but the ones across their common edges: no two sheets glued together);
//   3. the last ones (on coincident vertices, where a collapse would glue two sheets) are dropped.
// A triangle has no area when the cross product of its edges, in double precision, is exactly 0.
#pragma once
#include <cstdint>
#include <vector>

#include "reliquary/types.h"

namespace rq {

struct DegenerateOptions {
  int passes = 4;  // rounds of flips, then rounds of collapses (each round re-finds the slivers)
};

struct DegenerateResult {
  RowMatX3i faces;        // the faces left, in input order (flipped faces rewritten in place)
  int64_t flipped = 0;    // slivers removed by a flip
  int64_t dropped = 0;    // slivers dropped (boundary, non-manifold edge, repeated vertex, the last ones)
  int64_t collapsed = 0;  // faces removed by vertex collapses (each sliver with its neighbour across)
  int64_t fixed = 0;      // flipped + dropped + collapsed
};

// Removes the zero-area triangles of a mesh; vertices are neither moved nor removed (a collapsed
// vertex is left unused).
//   V  #V by 3;  F  #F by 3 in [0, #V)
// Deterministic (the slivers are treated in face order); the counting passes run in parallel.
// Throws std::invalid_argument for faces out of range or passes < 0.
DegenerateResult drop_degenerate(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                                 const DegenerateOptions& options = {}, const ProgressCallback& progress = {});

// Per face: 1 when the triangle has no area (see above), else 0.  V #V by 3;  F #F by 3 in [0, #V)
// Throws std::invalid_argument for faces out of range.
std::vector<uint8_t> zero_area_mask(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F);

}  // namespace rq
