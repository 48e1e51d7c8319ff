// Bridging the seams of a merged model (beyond the paper, section 3.4: "no hole left"): the
// component meshes of a scene are cut apart by the segmentation planes and meshed one by one,
// so after the merge weld their borders still face each other across gaps of a few centimetres.
// Facing boundary chains within a gap distance are matched (each rim vertex to the nearest rim
// vertex ahead of it, across the hole, whose own hole direction points back) and the strip
// between them is triangulated by a greedy shortest-diagonal zipper (after Turk & Levoy 1994,
// "Zippered polygon meshes", and the shortest-diagonal rule of Fuchs, Kedem & Uselton 1977 for
// contour tiling), so the model becomes one surface. A bridge never crosses scanned surface: a
// diagonal that meets the mesh on its way, or runs along it, is refused, and no triangle is
// added whose edges would carry a third face (the result stays edge-manifold). Faces are first
// re-oriented consistently per connected part (pieces meshed with opposite normals), so the
// strips and the later hole closing see oriented boundary loops.
#pragma once
#include <vector>

#include "reliquary/types.h"

namespace rq {

struct SeamOptions {
  double gap = 0.05;            // bridge rim vertices at most this far apart (metres)
  double max_angle = 60.0;      // degrees: a bridge leaves each rim within this of its hole direction
  int min_chain = 3;            // strips with fewer rim vertices on their longer side are not made
  int min_hops = 12;            // two rim vertices of one loop closer than this along it are not
                                // bridged (a notch, left to hole closing)
  double max_diagonal = 1.5;    // a strip's diagonals at most this x gap, else the strip stops there
  bool orient = true;           // make faces consistently oriented per connected part first
};

struct SeamResult {
  RowMatX3i faces;                  // #F' by 3: the input faces (re-oriented) first, then the strips'
  VecXi strip;                      // #F' - #F: the strip each new face belongs to (0-based)
  int strips = 0;                   // strips made
  int64_t new_faces = 0;
  int64_t flipped_faces = 0;        // input faces re-oriented
  int64_t bridged_edges = 0;        // boundary edges the strips made interior
  int64_t refused_crossing = 0;     // candidate bridges refused: they met the mesh on the way
  std::vector<double> strip_area;   // m^2 per strip
  std::vector<double> strip_gap;    // median diagonal length per strip (metres)
};

// Bridges the seams of one mesh; adds faces only (no vertex is moved or added).
//   V  #V by 3 vertex positions;  F  #F by 3 faces in [0, #V)
// Throws std::invalid_argument for non-finite positions, out-of-range indices or options out of
// range (gap <= 0, max_angle outside (0, 180), min_chain < 2).
SeamResult bridge_seams(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                        const SeamOptions& options = {}, const ProgressCallback& progress = {});

}  // namespace rq
