// Reconstruction quality against ground truth: precision, recall, F-score at a distance tau,
// Chamfer and Hausdorff distances, and mesh topology (boundary / non-manifold edges, components).
//
// Both surfaces are sampled uniformly by area (seeded), and distances to the other surface come
// from MeshIndex (exact closest points on triangles). Recall is measured on the *visible* part of
// the true surface: a truth sample is visible when a scan point lies within `visibility_radius`
// of it (or, with visible_from_stations, when an unobstructed line of sight reaches it from a
// station). The unseen remainder is reported separately, as a hole filler may cover it.
// Ground truth comes from the TLS simulator (tls_simulator.h); the measures follow
// Knapitsch et al., "Tanks and Temples" (2017).
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "reliquary/types.h"

namespace rq {

// Topology of a triangle mesh.  V #V by 3, F #F by 3.
struct MeshTopology {
  int64_t vertices = 0;             // rows of V
  int64_t triangles = 0;            // rows of F
  int64_t degenerate_triangles = 0; // repeated index or zero area
  int64_t edges = 0;                // distinct undirected edges
  int64_t boundary_edges = 0;       // edges with one triangle
  int64_t nonmanifold_edges = 0;    // edges with three or more triangles
  int64_t components = 0;           // connected through shared vertices (unused vertices ignored)
  double area = 0.0;
};
MeshTopology mesh_topology(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F);

// `count` points on the surface, uniform by area, deterministic for a seed (any thread count).
//   points #count by 3, triangles #count (the triangle each sample lies on)
struct SurfaceSamples {
  RowMatX3f points;
  VecXi triangles;
};
SurfaceSamples sample_surface(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                              int64_t count, uint64_t seed);

struct EvaluateOptions {
  double tau = 0.01;               // metres: a sample within tau of the other surface is a match
  int64_t samples = 1000000;       // per surface
  uint64_t seed = 1;
  double visibility_radius = 0.0;  // metres; 0 = tau. Used with scan points.
};

struct Evaluation {
  double precision = 0;   // share of reconstruction samples within tau of the truth
  double recall = 0;      // share of visible truth samples within tau of the reconstruction
  double fscore = 0;      // harmonic mean of precision and recall
  double chamfer = 0;     // (mean rec->truth + mean visible truth->rec) / 2, metres
  double hausdorff = 0;   // max of both directed maxima (visible truth), metres
  double accuracy = 0;    // mean rec->truth distance
  double completeness = 0;  // mean visible truth->rec distance
  double recall_all = 0;  // recall over all truth samples, seen or not
  double unseen_fraction = 0;  // share of the true area no scan point came near
  double unseen_covered = 0;   // share of the unseen truth within tau of the reconstruction (0 if none)
  bool visibility_known = false;  // false: no scan given, every truth sample counts as visible
  int64_t reconstruction_samples = 0, reference_samples = 0, visible_samples = 0;
  MeshTopology reconstruction, reference;
};

// Scores a reconstruction (Vr, Fr) against the truth (Vt, Ft). `scan` #S by 3 points of the
// simulated scan that decide visibility (0 rows: all truth visible). Throws std::invalid_argument
// for an empty or zero-area mesh, saying which one; non-manifold meshes are measured, not refused.
Evaluation evaluate_reconstruction(const Eigen::Ref<const RowMatX3f>& Vr, const Eigen::Ref<const RowMatX3i>& Fr,
                                   const Eigen::Ref<const RowMatX3f>& Vt, const Eigen::Ref<const RowMatX3i>& Ft,
                                   const Eigen::Ref<const RowMatX3f>& scan, const EvaluateOptions& options,
    const ProgressCallback& progress = {});

// Visibility by line of sight: points[i] is visible when, from some station, the ray towards it
// first meets the surface (V, F) within `tolerance` of it, inside the scanner's field of view
// (elevation >= elevation_min_deg) and range [min_range, max_range].
struct LineOfSightOptions {
  double tolerance = 0.005;  // metres
  double min_range = 0.4, max_range = 120.0;
  double elevation_min_deg = -45.0;
};
std::vector<uint8_t> visible_from_stations(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F,
                                           const Eigen::Ref<const RowMatX3f>& points,
                                           const std::vector<Eigen::Vector3d>& stations,
                                           const LineOfSightOptions& options = {});

}  // namespace rq
