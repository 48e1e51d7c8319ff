// Screened Poisson surface reconstruction (Kazhdan & Hoppe, "Screened Poisson surface
// reconstruction", ACM TOG 32(3), 2013; after Kazhdan, Bolitho & Hoppe, "Poisson surface
// reconstruction", SGP 2006): the mesh method the charnel-chapel paper names as the alternative to
// ball pivoting (section 4), here as our own code.
//
// The points are scaled into a cube of side `scale` x the largest bounding-box side, cut into
// 2^depth cells per axis. The indicator function chi is a sum over levels d = 2..depth of
// degree-1 (trilinear) B-splines: every coarse level is a full grid, every finer level only a
// band of cells around the samples (an adaptive octree stored as 8^3-node bricks). The
// energy  int |grad chi - V|^2 + alpha sum_s w_s chi(p_s)^2  (V: the oriented points splatted
// into the finest level with a quadratic B-spline kernel; w_s: the area of a finest cell per
// occupied cell, so the density of the scan does not weight the surface; the screening term pulls
// chi to 0 at the samples, aggregated per cell at each level, with alpha scaled by 2^d at depth d
// as in the paper) is solved level by
// level, coarse to fine (cascadic multigrid, conjugate gradients per level): each finer level
// solves for a correction inside its band with the coarser solution fixed around it. The
// iso-surface chi = mean chi(samples) is extracted by marching cubes on the finest cells (on the
// piecewise-trilinear chi evaluated down the octree; each cube face cut by the asymptotic decider
// from its own four values, so neighbouring cells agree), or optionally by six Kuhn tetrahedra per
// cell, so the output is watertight and edge-manifold by construction (a closed 2-manifold unless
// it leaves the cube). Trimming by density removes what the solve invents away from the data.
// Parallel with TBB; every reduction runs in a fixed order, so the output is identical for any
// thread count.
#pragma once
#include <string>
#include <vector>

#include "reliquary/types.h"

namespace rq {

struct ScreenedPoissonOptions {
  // Octree depth D: the finest cell is (scale x largest bounding-box side) / 2^D. 1..11.
  int depth = 8;
  // > 0: target finest cell side in the points' units (metres); the depth is the smallest one
  // whose cell is at most this, and `depth` is ignored.
  double spacing = 0.0;
  // Side of the reconstruction cube / largest side of the points' bounding box (>= 1).
  double scale = 1.1;
  // Screening weight alpha (Kazhdan & Hoppe's default 4), applied as alpha 2^d at depth d (the
  // paper's scaling, so the screening keeps pace with the Laplacian as cells shrink); 0 = the
  // unscreened Poisson equation.
  double point_weight = 4.0;
  // Levels up to this depth are solved on the full grid; finer levels only near the samples.
  int full_depth = 5;
  // Band half-width, in cells of each level, around the cells that hold samples (>= 1).
  int band = 1;
  // Conjugate-gradient iterations per band level (at most), and on the full-grid levels.
  int iterations = 16;
  int full_iterations = 100;
  // A level's solve stops early when the residual falls below this fraction of its start.
  double tolerance = 1e-5;
  // Extraction: false = marching cubes on the finest cells (faces resolved by the asymptotic
  // decider; watertight and edge-manifold, about a third of the triangles of the tetrahedra),
  // true = six tetrahedra per finest cell (the only extraction before 2026-12-18).
  bool tetrahedra = false;
  // Trimming: vertices whose density is below this quantile of all vertex densities are removed
  // with their faces (0 = keep all; e.g. 0.05 drops the 5 % least supported). In [0, 1).
  double trim_quantile = 0.0;
  // ... and vertices whose density is below this quantile of the density at the input points
  // themselves (0 = off; e.g. 0.01: below what the 1 % least supported points have). Unlike
  // trim_quantile it does not depend on how many vertices the mesh has where: the surface the
  // solve invents away from the data (under a shelf board no station saw) has far less density
  // than any scanned point, and goes whatever its share of the vertices.
  double trim_sample_quantile = 0.0;
  // ... and vertices whose density is below this absolute value (samples; 0 = off).
  double trim_density = 0.0;
  // ... and vertices farther than this from every input point (points' units; 0 = off): the
  // surface the solve invents away from the data (under objects, behind shelves) goes, the
  // surface between neighbouring samples stays. Scan-only, so it can decide per component.
  double trim_distance = 0.0;
};

struct ScreenedPoissonReport {
  int depth = 0;                  // octree depth used
  double cell = 0.0;              // finest cell side, points' units
  double iso_value = 0.0;         // the extracted level of chi
  long long samples = 0;          // points used (non-zero finite normals)
  long long unusable_normals = 0; // points skipped: zero or non-finite normal
  long long sample_cells = 0;     // finest cells holding samples
  std::vector<long long> level_nodes;      // active nodes per level (index = depth)
  std::vector<int> level_iterations;       // CG iterations run per level
  std::vector<double> level_residuals;     // relative residual reached per level
  long long vertices = 0;         // in the result (after trimming)
  long long faces = 0;
  long long trimmed_vertices = 0; // removed by trimming
  long long trimmed_faces = 0;
  long long trimmed_by_distance = 0;  // of trimmed_vertices, those removed by trim_distance
  double trim_threshold = 0.0;    // density below which vertices were removed
  double sample_trim_threshold = 0.0;  // trim_sample_quantile's density threshold (0 = off)
};

struct ScreenedPoissonResult {
  RowMatX3f vertices;  // #V by 3, the points' units and frame
  RowMatX3i faces;     // #F by 3, counter-clockwise seen from outside (along the normals)
  VecXf density;       // #V: samples supporting each vertex (trilinear splat at depth D-1; away
                       // from the data the coarser levels' splat / 8 per level: > 0, decaying)
  RowMatX3u8 colors;   // #V by 3 (colour of the nearest point), or 0 by 3 without input colours
  ScreenedPoissonReport report;
};

// Reconstructs a watertight surface from oriented points.
//   P  #P by 3 positions
//   N  #P by 3 outward normals (need not be unit; zero or non-finite rows are skipped)
//   C  #P by 3 colours, or 0 by 3 for none
// Throws std::invalid_argument for bad input (no usable point, NaN positions, mismatched sizes,
// options out of range) and rq::Cancelled when progress returns false.
ScreenedPoissonResult screened_poisson(const Eigen::Ref<const RowMatX3f>& P,
                                       const Eigen::Ref<const RowMatX3f>& N,
                                       const Eigen::Ref<const RowMatX3u8>& C,
                                       const ScreenedPoissonOptions& options = {},
                                       const ProgressCallback& progress = {});

}  // namespace rq
