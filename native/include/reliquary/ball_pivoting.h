// Ball pivoting surface reconstruction (Bernardini, Mittleman, Rushmeier, Silva, Taubin, "The
// ball-pivoting algorithm for surface reconstruction", IEEE TVCG 1999), as used in section 3.3
// of the charnel-chapel paper: radii are multiples of the mean point spacing r (10r, 25r there),
// and later passes with a larger ball bridge the holes the smaller ball left.
//
// Parallel like Digne's "An analysis and implementation of a parallel ball pivoting algorithm"
// (IPOL 2014): the cloud is cut into slabs meshed independently, then the fronts left at the slab
// borders are pivoted on by a stitching step. The slabs depend on the data only, so the output is
// identical for any thread count.
#pragma once
#include <string>
#include <vector>

#include "reliquary/types.h"

namespace rq {

struct BallPivotingOptions {
  // Ball radii, one pass each, strictly increasing. `radii` are multiples of the mean
  // nearest-neighbour distance r (estimated from the points); `radii_abs` are lengths in the
  // points' units (metres) and, when non-empty, take precedence over `radii`.
  std::vector<double> radii = {2.0, 4.0};
  std::vector<double> radii_abs;
  // Connected components (by shared edges) with fewer faces than this are dropped; 0 keeps all.
  int min_component_faces = 0;
  // A triangle is accepted only when its normal makes a positive dot product with the normal of
  // each of its three vertices (> min_normal_dot).
  double min_normal_dot = 0.0;
  // Points per slab of the parallel decomposition (approximate); 0 = one slab (sequential).
  int points_per_block = 20000;
};

struct BallPivotingReport {
  double mean_spacing = 0.0;             // r, the mean nearest-neighbour distance (spacing.h, sampled)
  std::vector<double> radii;             // absolute radius of each pass
  std::vector<long long> faces_per_pass; // faces created by each pass (before clean-up)
  int passes = 0;
  int blocks = 0;                        // slabs of the parallel decomposition
  long long faces = 0;                   // faces in the result
  long long boundary_edges = 0;          // edges with one face in the result
  long long nonmanifold_faces_removed = 0;  // faces removed to split pinched vertices
  long long dropped_components = 0;      // components below min_component_faces
  long long dropped_component_faces = 0;
  long long unusable_normals = 0;        // points skipped: zero or non-finite normal
  long long unused_points = 0;           // points that are no face's vertex
  std::string message;                   // why the mesh is empty or sparse, when it is
};

struct BallPivotingResult {
  RowMatX3i faces;  // #F by 3 indices into the input points, counter-clockwise seen from outside
  BallPivotingReport report;
};

// Meshes oriented points with a ball rolling on their outer side.
//   P  #P by 3 positions
//   N  #P by 3 outward normals (need not be unit; zero or non-finite rows are skipped)
// Faces agree with the normals of their vertices; the mesh is edge- and vertex-manifold,
// consistently oriented, without duplicate faces. Throws std::invalid_argument for bad input
// (fewer than 3 points, NaN positions, mismatched sizes, radii <= 0 / not increasing / absurd
// for the data), Cancelled when progress returns false.
BallPivotingResult ball_pivoting(const Eigen::Ref<const RowMatX3f>& P,
                                 const Eigen::Ref<const RowMatX3f>& N,
                                 const BallPivotingOptions& options = {},
    const ProgressCallback& progress = {});

}  // namespace rq
