// Cutting planes from landmarks (paper 3.2): least-squares planes through >= 3 picked points.
//
// The paper fits z = a0·x + a1·y + a2, which minimises vertical residuals and cannot represent
// a vertical wall. The default here is the orthogonal (total least squares) fit: the plane
// through the centroid whose normal is the smallest right singular vector of the centred
// landmarks; it minimises perpendicular distances and works for any orientation.
#pragma once
#include <string>

#include <Eigen/Core>

#include "reliquary/types.h"

namespace rq {

enum class PlaneFitMethod {
  orthogonal,  // total least squares (SVD), any orientation — the default
  z,           // the paper's z = a0·x + a1·y + a2 (ordinary least squares on z)
};

const char* to_string(PlaneFitMethod method);        // "orthogonal" | "z"
PlaneFitMethod plane_fit_method(const std::string& name);  // throws std::invalid_argument

struct PlaneFitOptions {
  PlaneFitMethod method = PlaneFitMethod::orthogonal;
  // Landmarks closer than this coincide: coincident_tolerance (metres) plus 1e-12 times the
  // largest coordinate magnitude (double rounding at survey coordinates).
  double coincident_tolerance = 1e-6;
  // Collinear when the second singular value of the centred landmarks is below
  // collinear_tolerance times the first, i.e. their spread across the best line is less than
  // 0.1% of their spread along it: such a plane could rotate freely about that line.
  double collinear_tolerance = 1e-3;
  // The z form is refused for planes steeper than this (degrees from horizontal): near
  // vertical its coefficients blow up and its residuals stop meaning distance.
  double max_z_tilt_degrees = 85.0;
};

// A fitted plane: {x : dot(x - point, normal) = 0}.
//   residuals  #M signed perpendicular distances dot(q_i - point, normal) (both methods)
// Normal orientation: n_z > 0; for a vertical plane n_y > 0, then n_x > 0. The z form's
// normal is (-a0, -a1, 1) / |(-a0, -a1, 1)|; point is the landmarks' centroid (both methods
// pass through it).
struct PlaneFit {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double rms = 0;  // sqrt(mean(residuals^2))
  Eigen::VectorXd residuals;
  PlaneFitMethod method = PlaneFitMethod::orthogonal;
  Eigen::Vector3d z_coefficients = Eigen::Vector3d::Zero();  // (a0, a1, a2), z form only
};

// Fits a plane to landmarks.
//   Q  #M by 3 landmark positions, M >= 3
// Throws std::invalid_argument, saying which: fewer than 3 landmarks, a non-finite landmark,
// coincident landmarks (fewer than 3 distinct points), collinear landmarks, or the z form
// asked for a (near-)vertical plane.
PlaneFit fit_plane(const Eigen::Ref<const RowMatX3d>& Q, const PlaneFitOptions& options = {});

}  // namespace rq
