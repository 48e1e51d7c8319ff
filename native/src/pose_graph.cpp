// Pose graph: Levenberg-Marquardt over right-multiplied twists with numerical Jacobians, the
// line-process weights l = (mu / (mu + f))^2 re-evaluated every step (Choi et al. 2015, eq. 6).
#include "reliquary/pose_graph.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rq {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Twist (rotation vector, translation) -> rigid motion, and back: the parametrisation the
// information matrices are written in (small motions: x -> x + w x p + v).
Eigen::Matrix4d from_twist(const Vec6& x) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  const Eigen::Vector3d w = x.head<3>();
  const double angle = w.norm();
  if (angle > 0) M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  M.topRightCorner<3, 1>() = x.tail<3>();
  return M;
}

Vec6 to_twist(const Eigen::Matrix4d& M) {
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(M.topLeftCorner<3, 3>()));
  Vec6 x;
  x.head<3>() = aa.axis() * aa.angle();
  x.tail<3>() = M.topRightCorner<3, 1>();
  return x;
}

Eigen::Matrix4d inverse_rigid(const Eigen::Matrix4d& M) {
  Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
  I.topLeftCorner<3, 3>() = M.topLeftCorner<3, 3>().transpose();
  I.topRightCorner<3, 1>() = -M.topLeftCorner<3, 3>().transpose() * M.topRightCorner<3, 1>();
  return I;
}

// e = twist(Z^-1 Xa^-1 Xb): the motion of b's points left over by the link.
Vec6 residual(const Eigen::Matrix4d& Zinv, const Eigen::Matrix4d& Xa, const Eigen::Matrix4d& Xb) {
  return to_twist(Zinv * inverse_rigid(Xa) * Xb);
}

}  // namespace

PoseGraphResult optimize_pose_graph(const std::vector<Eigen::Matrix4d>& initial,
                                    const std::vector<PoseGraphLink>& links, int fixed,
                                    const PoseGraphOptions& o, const ProgressCallback& progress) {
  const int n = int(initial.size());
  if (fixed < 0 || fixed >= n)
    throw std::invalid_argument("optimize_pose_graph: fixed node " + std::to_string(fixed) + " outside [0, " +
                                std::to_string(n) + ")");
  for (const Eigen::Matrix4d& M : initial)
    if (!M.allFinite()) throw std::invalid_argument("optimize_pose_graph: an initial pose is not finite");
  for (size_t k = 0; k < links.size(); ++k) {
    const PoseGraphLink& l = links[k];
    if (l.a < 0 || l.a >= n || l.b < 0 || l.b >= n || l.a == l.b)
      throw std::invalid_argument("optimize_pose_graph: link " + std::to_string(k) + " joins " + std::to_string(l.a) +
                                  " and " + std::to_string(l.b) + ", expected two different nodes in [0, " +
                                  std::to_string(n) + ")");
    if (!l.transform.allFinite() || !l.information.allFinite())
      throw std::invalid_argument("optimize_pose_graph: link " + std::to_string(k) + " is not finite");
  }
  if (!(o.line_process_distance > 0)) throw std::invalid_argument("optimize_pose_graph: line_process_distance must be > 0");

  PoseGraphResult res;
  res.poses = initial;
  const double mu = o.line_process_distance * o.line_process_distance;
  std::vector<Eigen::Matrix4d> Zinv(links.size());
  for (size_t k = 0; k < links.size(); ++k) Zinv[k] = inverse_rigid(links[k].transform);
  // Variables: a twist per node except the fixed one.
  std::vector<int> slot(n, -1);
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (i != fixed) slot[i] = m++;
  res.weights.assign(links.size(), 1.0);

  auto cost = [&](const std::vector<Eigen::Matrix4d>& X, std::vector<double>* weights) {
    double total = 0;
    for (size_t k = 0; k < links.size(); ++k) {
      const Vec6 e = residual(Zinv[k], X[links[k].a], X[links[k].b]);
      const double f = e.dot(links[k].information * e);
      const double w = std::pow(mu / (mu + f), 2);
      if (weights) (*weights)[k] = w;
      // Line process: l f + mu (sqrt(l) - 1)^2 at the optimal l.
      total += w * f + mu * std::pow(std::sqrt(w) - 1.0, 2);
    }
    return total;
  };
  double current = cost(res.poses, &res.weights);
  double lambda = 1e-6;
  const double h = 1e-7;
  for (int it = 0; it < o.max_iterations && m > 0; ++it) {
    report_progress(progress, float(it) / float(o.max_iterations));
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(6 * m, 6 * m);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(6 * m);
    for (size_t k = 0; k < links.size(); ++k) {
      const PoseGraphLink& l = links[k];
      const Eigen::Matrix4d& Xa = res.poses[l.a];
      const Eigen::Matrix4d& Xb = res.poses[l.b];
      const Vec6 e = residual(Zinv[k], Xa, Xb);
      Eigen::Matrix<double, 6, 12> J = Eigen::Matrix<double, 6, 12>::Zero();
      for (int d = 0; d < 6; ++d) {
        Vec6 dx = Vec6::Zero();
        dx(d) = h;
        const Eigen::Matrix4d Ep = from_twist(dx), Em = from_twist(-dx);
        if (slot[l.a] >= 0)
          J.col(d) = (residual(Zinv[k], Xa * Ep, Xb) - residual(Zinv[k], Xa * Em, Xb)) / (2 * h);
        if (slot[l.b] >= 0)
          J.col(6 + d) = (residual(Zinv[k], Xa, Xb * Ep) - residual(Zinv[k], Xa, Xb * Em)) / (2 * h);
      }
      const Mat6 W = res.weights[k] * l.information;
      const int ends[2] = {slot[l.a], slot[l.b]};
      for (int u = 0; u < 2; ++u) {
        if (ends[u] < 0) continue;
        const auto Ju = J.middleCols<6>(6 * u);
        g.segment<6>(6 * ends[u]) += Ju.transpose() * W * e;
        for (int v = 0; v < 2; ++v) {
          if (ends[v] < 0) continue;
          H.block<6, 6>(6 * ends[u], 6 * ends[v]) += Ju.transpose() * W * J.middleCols<6>(6 * v);
        }
      }
    }
    // Nodes no link reaches keep their pose.
    for (int i = 0; i < 6 * m; ++i)
      if (H(i, i) == 0) H(i, i) = 1;
    bool accepted = false;
    Eigen::VectorXd step;
    for (int attempt = 0; attempt < 10 && !accepted; ++attempt) {
      Eigen::MatrixXd A = H;
      A.diagonal() += lambda * (H.diagonal().array() + 1e-12).matrix();
      step = -A.ldlt().solve(g);
      std::vector<Eigen::Matrix4d> trial = res.poses;
      for (int i = 0; i < n; ++i)
        if (slot[i] >= 0) trial[i] = res.poses[i] * from_twist(step.segment<6>(6 * slot[i]));
      std::vector<double> w(links.size());
      const double c = cost(trial, &w);
      if (c <= current) {
        res.poses = trial;
        res.weights = w;
        current = c;
        lambda = std::max(1e-9, lambda / 3);
        accepted = true;
      } else {
        lambda *= 10;
      }
    }
    res.iterations = it + 1;
    if (!accepted || step.lpNorm<Eigen::Infinity>() < o.tolerance) break;
  }
  res.used.resize(links.size());
  res.residuals.resize(links.size());
  for (size_t k = 0; k < links.size(); ++k) {
    const Vec6 e = residual(Zinv[k], res.poses[links[k].a], res.poses[links[k].b]);
    res.residuals[k] = std::sqrt(std::max(0.0, e.dot(links[k].information * e)));
    res.used[k] = res.weights[k] >= o.switch_off_weight;
  }
  report_progress(progress, 1.f);
  return res;
}

}  // namespace rq
