// Normal estimation: PCA over neighbourhoods, oriented toward scanner stations, toward a point,
// or consistently over a neighbour graph (minimum spanning tree, Hoppe et al. 1992, "Surface
// reconstruction from unorganized points"). Ball pivoting needs them (paper, section 3.3).
#pragma once
#include <optional>

#include "reliquary/point_index.h"
#include "reliquary/types.h"

namespace rq {

enum class NormalOrientation {
  automatic,  // stations when given, else `toward` when set, else mst
  stations,   // toward the scanner station that saw each point
  toward,     // toward one point (e.g. the inside of a room)
  mst,        // consistent propagation over the kNN graph, seeded per component at max z (+z)
  none,       // as PCA leaves them (sign arbitrary)
};

struct NormalOptions {
  int k = 16;           // neighbours in the PCA, the point itself included (capped at #P);
                        // with radius > 0: at most k within the radius (0 = no cap)
  float radius = 0.f;   // > 0: neighbours within this distance (length unit of P)
  NormalOrientation orientation = NormalOrientation::automatic;
  std::optional<Eigen::Vector3f> toward;  // the point for NormalOrientation::toward
  int graph_k = 0;      // neighbours per point in the mst graph; 0 = k (16 when k = 0)
};

// Unit normals of P: the eigenvector of the smallest eigenvalue of each neighbourhood's
// covariance, then oriented as `options.orientation` says.
//   P                  #P by 3 positions, #P >= 3 (or 0: empty result)
//   station            #P station index per point, in [0, #S) (stations overload only)
//   station_positions  #S by 3 scanner positions, in P's frame (stations overload only)
//   returns            #P by 3 float32 unit normals; a zero row marks a point whose neighbourhood
//                      has fewer than 3 points or no spread (all coincident)
// Runs in parallel (TBB); progress in [0, 1] on the calling thread, false cancels.
// The mst orientation stores the #P by graph_k int32 graph plus O(#P) arrays (about
// 4 * (2 * graph_k + 8) bytes per point): 10 M points, graph_k 16, about 1.6 GB besides P.
RowMatX3f estimate_normals(const Eigen::Ref<const RowMatX3f>& P, const NormalOptions& options = {},
                           const ProgressCallback& progress = {});
RowMatX3f estimate_normals(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const VecXi>& station,
                           const Eigen::Ref<const RowMatX3f>& station_positions,
                           const NormalOptions& options = {}, const ProgressCallback& progress = {});

// Flips each normal N_i so that N_i . (S_station(i) - P_i) >= 0.
//   P, N  #P by 3;  station  #P in [0, #S);  S  #S by 3
void orient_normals_toward_stations(const Eigen::Ref<const RowMatX3f>& P, Eigen::Ref<RowMatX3f> N,
                                    const Eigen::Ref<const VecXi>& station,
                                    const Eigen::Ref<const RowMatX3f>& S);

// Flips each normal N_i so that N_i . (t - P_i) >= 0.
void orient_normals_toward_point(const Eigen::Ref<const RowMatX3f>& P, Eigen::Ref<RowMatX3f> N,
                                 const Eigen::Vector3f& t);

// Consistent orientation over a neighbour graph (Hoppe 1992): Prim's minimum spanning tree with
// edge weight 1 - |N_i . N_j| over the graph made symmetric, a binary heap and int32 arrays; each
// point takes the sign agreeing with its tree parent. Each connected component is seeded at its
// highest point (max z), whose normal is turned to +z.
//   P      #P by 3 positions (only z is used, for the seeds)
//   N      #P by 3 normals, flipped in place
//   graph  #P by g int32 neighbour indices (e.g. PointIndex::knn(P, g).indices; self entries skipped)
//   returns the number of connected components
int orient_normals_mst(const Eigen::Ref<const RowMatX3f>& P, Eigen::Ref<RowMatX3f> N,
                       const Eigen::Ref<const RowMatXi>& graph, const ProgressCallback& progress = {});

}  // namespace rq
