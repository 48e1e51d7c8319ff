// Local non-rigid registration with compactly supported radial basis functions (paper,
// section 3.4, Figure 11): Wendland's C2 function phi(r) = (1 - r/R)^4_+ (4 r/R + 1)
// (Wendland 1995) interpolates displacements given at centres; the interpolation matrix is
// sparse, symmetric and positive definite, so one sparse Cholesky solve (Eigen) fits it.
#pragma once
#include <limits>

#include "reliquary/types.h"

namespace rq {

// Wendland's phi(r) for support radius R (0 for r >= R).
double wendland_c2(double r, double R);

// A fitted vector field d(x) = sum_j w_j phi(|x - c_j|); zero farther than R from every centre.
struct CsrbfField {
  RowMatX3f centres;   // #C by 3
  RowMatX3d weights;   // #C by 3
  double support = 0;  // R
};

struct CsrbfOptions {
  double support = 0.1;         // R (length unit of the inputs), > 0
  double regularization = 0.0;  // lambda >= 0 added to the diagonal: smoothing instead of
                                // exact interpolation (lambda = 0 reproduces the constraints)
};

// Fits d(c_i) = D_i.  C  #C by 3 distinct centres;  D  #C by 3 displacements.
// Throws std::invalid_argument on mismatched sizes, non-finite input, R <= 0, or a singular
// system (coincident centres without regularisation).
CsrbfField csrbf_fit(const Eigen::Ref<const RowMatX3f>& C, const Eigen::Ref<const RowMatX3f>& D,
                     const CsrbfOptions& options = {});

// d(x) at #X by 3 points: #X by 3 displacements.
RowMatX3f csrbf_evaluate(const CsrbfField& field, const Eigen::Ref<const RowMatX3f>& X);

struct CsrbfDeformOptions {
  double support = 0.1;          // R of the field (length unit), > 0
  double regularization = 1e-6;  // lambda (see CsrbfOptions)
  // Vertices of the insert within this distance of the original surface become constraints
  // (their closest points); farther pairs are rejected (the paper's threshold).
  double max_distance = 0.05;
  // Constraints closer together than this are merged (the nearer-to-the-surface one kept):
  // near-duplicate centres make the system ill-conditioned. 0 = support / 8, at most half the
  // insert's mean edge length (neighbouring vertices stay centres: a thinned rim vertex is only
  // interpolated and keeps part of its gap).
  double min_centre_spacing = 0;
  bool boundary_only = false;    // constraints from the insert's boundary vertices only
  // Pairs whose original triangle turns more than this from the insert's vertex normal (in the
  // orientation most pairs agree on) are rejected: a wall insert must not be pulled onto a shelf
  // board meeting it, or onto the back of a cranium against it. Degrees; >= 180 = off. Not
  // tighter than about 60: the triangles of a scanned mesh (noise ~ a third of the edge) turn
  // 30 degrees and more from the surface.
  double max_normal_angle = 60;
  // Pairs whose closest point lies on the original mesh's boundary more than rim_tolerance
  // sideways (off the triangle's normal) are rejected (after Turk & Levoy 1994): an insert vertex
  // over the hole would be pulled sideways onto the hole's rim. The tolerance keeps vertices over
  // the scanned mesh's tiny holes (about one edge wide), whose partner is just across them.
  bool reject_boundary = true;
  double rim_tolerance = 0;      // length unit; 0 = the insert's mean edge length
};

// Result of deforming an insert onto the original surface.
//   vertices      #V by 3 deformed insert vertices
//   constraints   how many pairs became centres
//   gap_before    #V distance of each insert vertex to the original mesh before (inf = none
//                 within max_distance * 4)
//   gap_after     the same after
struct CsrbfDeformResult {
  RowMatX3f vertices;
  int constraints = 0;
  VecXf gap_before, gap_after;
};

// For each insert vertex near the original mesh (Vo, Fo): closest point (MeshIndex), pairs
// sorted by distance, pairs beyond max_distance rejected, centres thinned; the CSRBF of the
// displacements is applied to every insert vertex (zero beyond the support).
//   Vi, Fi  the insert (#Vi by 3, #Fi by 3);  Vo, Fo  the original mesh (non-empty)
// Throws std::invalid_argument on empty meshes or when no vertex is within max_distance.
CsrbfDeformResult csrbf_deform(const Eigen::Ref<const RowMatX3f>& Vi, const Eigen::Ref<const RowMatX3i>& Fi,
                               const Eigen::Ref<const RowMatX3f>& Vo, const Eigen::Ref<const RowMatX3i>& Fo,
                               const CsrbfDeformOptions& options = {}, const ProgressCallback& progress = {});

}  // namespace rq
