// Pose-graph optimisation on SE(3) with a line process (Choi, Zhou & Koltun 2015, "Robust
// reconstruction of indoor scenes", section 4): every link carries a weight l in [0, 1] that
// the optimisation itself lowers when the link disagrees with the rest, so loop closures spread
// the error over the graph and wrong links are switched off instead of bending it.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "reliquary/types.h"

namespace rq {

// A measured relative pose: x_a = transform * x_b (b's coordinates into a's frame).
struct PoseGraphLink {
  int a = 0, b = 0;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
  // 6 by 6 information of the twist (rotation vector, translation) that perturbs b's points in
  // b's frame, normalised so that e' I e is a mean squared point displacement (length unit ^ 2),
  // e.g. the mean of J J' over point-to-plane pairs, J = (p x n, n).
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Identity();
};

struct PoseGraphOptions {
  double line_process_distance = 0.03;  // length unit: mu = this ^ 2; links whose residual
                                        // displacement is well above it lose their weight
  double switch_off_weight = 0.25;      // links ending below this weight are reported unused
  int max_iterations = 100;             // Gauss-Newton (Levenberg-Marquardt) steps
  double tolerance = 1e-10;             // stop when a step moves every pose by less (radians, length unit)
};

struct PoseGraphResult {
  std::vector<Eigen::Matrix4d> poses;  // node -> frame of the fixed node (its pose stays as given)
  std::vector<double> weights;         // line-process weight per link, in [0, 1]
  std::vector<bool> used;              // weight >= switch_off_weight
  std::vector<double> residuals;       // per link sqrt(e' I e) at the end (length unit)
  int iterations = 0;
};

// Optimises node poses (x_frame = poses[i] * x_i) given links between them.
//   initial  #nodes 4 by 4 starting poses (e.g. composed along a spanning tree)
//   fixed    the node whose pose is held (the reference)
// Throws std::invalid_argument for link ends outside [0, #nodes), a = b, fixed outside, non-finite
// matrices. Progress per iteration; false cancels (rq::Cancelled).
PoseGraphResult optimize_pose_graph(const std::vector<Eigen::Matrix4d>& initial,
                                    const std::vector<PoseGraphLink>& links, int fixed,
                                    const PoseGraphOptions& options = {},
                                    const ProgressCallback& progress = {});

}  // namespace rq
