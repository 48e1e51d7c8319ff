// ICP: closest points through MeshIndex / PointIndex, rejection, closed-form or linearised step.
#include "reliquary/icp.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "reliquary/mesh_index.h"
#include "detail/mesh_rim.h"
#include "reliquary/normals.h"
#include "reliquary/point_index.h"

namespace rq {

RowMatX3f transform_points(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Matrix4d& M) {
  RowMatX3f out(P.rows(), 3);
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = M.topRightCorner<3, 1>();
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    out.row(i) = (R * P.row(i).transpose().cast<double>() + t).cast<float>().transpose();
  return out;
}

namespace {

void require_finite(const Eigen::Ref<const RowMatX3f>& P, const char* what) {
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    if (!P.row(i).allFinite())
      throw std::invalid_argument(std::string(what) + ": row " + std::to_string(i) + " is not finite");
}

struct Pair {
  int source;
  Eigen::Vector3f q, n;
  float d;
};

// Closest target points of the (already transformed) source points.
class Target {
 public:
  Target(const Eigen::Ref<const RowMatX3f>& T, const Eigen::Ref<const RowMatX3i>& F, const IcpOptions& o) {
    if (F.rows() > 0) {
      mesh_ = std::make_unique<MeshIndex>(T, F);
      if (o.reject_boundary) {
        F_ = F;
        rim_ = std::make_unique<detail::MeshRim>(F, T.rows());
      }
      if (o.method == IcpMethod::point_to_plane) {
        N_.resize(F.rows(), 3);
        for (Eigen::Index f = 0; f < F.rows(); ++f) {
          Eigen::Vector3f a = T.row(F(f, 0)), b = T.row(F(f, 1)), c = T.row(F(f, 2));
          Eigen::Vector3f n = (b - a).cross(c - a);
          float len = n.norm();
          N_.row(f) = len > 0 ? Eigen::RowVector3f((n / len).transpose()) : Eigen::RowVector3f::Zero();
        }
      }
    } else {
      owned_ = std::make_unique<PointIndex>(T);
      points_ = owned_.get();
      T_ = T;
      if (o.method == IcpMethod::point_to_plane) {
        if (T.rows() < 3) throw std::invalid_argument("icp: point-to-plane on a target cloud needs at least 3 points");
        NormalOptions no;
        no.k = std::max(3, std::min<int>(o.normal_neighbours, int(T.rows())));
        no.orientation = NormalOrientation::none;
        N_ = estimate_normals(T, no);
      }
    }
  }

  // A cloud target whose index and normals were prepared by the caller.
  Target(const PointIndex& index, const Eigen::Ref<const RowMatX3f>& T, const Eigen::Ref<const RowMatX3f>& TN)
      : points_(&index), T_(T), N_(TN) {}

  std::vector<Pair> pairs(const RowMatX3f& S, float max_distance) const {
    std::vector<Pair> out;
    out.reserve(S.rows());
    const bool normals = N_.rows() > 0;
    if (mesh_) {
      ClosestPointOptions co;
      co.max_distance = max_distance;
      ClosestPoints c = mesh_->closest_points(S, co);
      for (Eigen::Index i = 0; i < S.rows(); ++i) {
        if (c.triangles(i) < 0 || !(c.distances(i) <= max_distance)) continue;
        if (rim_ && rim_->on_rim(F_, c.triangles(i), c.barycentrics.row(i).transpose())) continue;
        Pair p{int(i), c.points.row(i).transpose(), Eigen::Vector3f::Zero(), c.distances(i)};
        if (normals) p.n = N_.row(c.triangles(i)).transpose();
        if (normals && p.n.squaredNorm() == 0) continue;
        out.push_back(p);
      }
    } else {
      NearestResult r = points_->nearest(S);
      for (Eigen::Index i = 0; i < S.rows(); ++i) {
        if (!(r.distances(i) <= max_distance)) continue;
        Pair p{int(i), T_.row(r.indices(i)).transpose(), Eigen::Vector3f::Zero(), r.distances(i)};
        if (normals) p.n = N_.row(r.indices(i)).transpose();
        if (normals && p.n.squaredNorm() == 0) continue;
        out.push_back(p);
      }
    }
    return out;
  }

 private:
  std::unique_ptr<MeshIndex> mesh_;
  std::unique_ptr<detail::MeshRim> rim_;
  RowMatX3i F_;
  std::unique_ptr<PointIndex> owned_;
  const PointIndex* points_ = nullptr;
  RowMatX3f T_;
  RowMatX3f N_;
};

// Increment (R, t) minimising the pair residuals, in double, about the pairs' centroid.
Eigen::Matrix4d step(const RowMatX3f& S, const std::vector<Pair>& pairs, IcpMethod method) {
  Eigen::Vector3d cs = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
  for (const Pair& p : pairs) {
    cs += S.row(p.source).transpose().cast<double>();
    ct += p.q.cast<double>();
  }
  cs /= double(pairs.size());
  ct /= double(pairs.size());
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  if (method == IcpMethod::point_to_point) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (const Pair& p : pairs)
      H += (S.row(p.source).transpose().cast<double>() - cs) * (p.q.cast<double>() - ct).transpose();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
    Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
    M.topLeftCorner<3, 3>() = R;
    M.topRightCorner<3, 1>() = ct - R * cs;
    return M;
  }
  // Point-to-plane: r = n.(p - q) + w.(p x n) + t.n, with p, q about cs.
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  for (const Pair& pr : pairs) {
    Eigen::Vector3d p = S.row(pr.source).transpose().cast<double>() - cs;
    Eigen::Vector3d q = pr.q.cast<double>() - cs;
    Eigen::Vector3d n = pr.n.cast<double>();
    Eigen::Matrix<double, 6, 1> J;
    J << p.cross(n), n;
    A += J * J.transpose();
    b -= J * n.dot(p - q);
  }
  // Truncated eigen-solve: directions the geometry leaves free (sliding on a plane) get no
  // motion instead of noise-driven jumps.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(A);
  const double top = es.eigenvalues().maxCoeff();
  Eigen::Matrix<double, 6, 1> y = es.eigenvectors().transpose() * b;
  for (int k = 0; k < 6; ++k) y(k) = es.eigenvalues()(k) > 1e-6 * top ? y(k) / es.eigenvalues()(k) : 0.0;
  Eigen::Matrix<double, 6, 1> x = es.eigenvectors() * y;
  Eigen::Vector3d w = x.head<3>();
  double angle = w.norm();
  Eigen::Matrix3d R = angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix()
                                : Eigen::Matrix3d::Identity();
  // x' = R (x - cs) + cs + t
  M.topLeftCorner<3, 3>() = R;
  M.topRightCorner<3, 1>() = cs + x.tail<3>() - R * cs;
  return M;
}

IcpResult run_icp(const Eigen::Ref<const RowMatX3f>& S, const Target& target, const IcpOptions& o,
                  const Eigen::Matrix4d& initial, const ProgressCallback& progress);

// The checks both icp() overloads share: the initial transform and the options.
void require_valid_start(const Eigen::Matrix4d& initial, const IcpOptions& o) {
  if (!initial.allFinite()) throw std::invalid_argument("icp: the initial transform is not finite");
  if (!(o.trim_fraction >= 0.f && o.trim_fraction < 1.f))
    throw std::invalid_argument("icp: trim_fraction must be in [0, 1), got " + std::to_string(o.trim_fraction));
  if (o.max_iterations < 1) throw std::invalid_argument("icp: max_iterations must be >= 1");
  if (!(o.max_correspondence_distance > 0.f))
    throw std::invalid_argument("icp: max_correspondence_distance must be > 0");
  if (!(o.max_plane_distance > 0.f))
    throw std::invalid_argument("icp: max_plane_distance must be > 0, got " + std::to_string(o.max_plane_distance));
}

}  // namespace

IcpResult icp(const Eigen::Ref<const RowMatX3f>& S, const Eigen::Ref<const RowMatX3f>& T,
              const Eigen::Ref<const RowMatX3i>& TF, const IcpOptions& o, const Eigen::Matrix4d& initial,
              const ProgressCallback& progress) {
  if (S.rows() == 0) throw std::invalid_argument("icp: the source is empty (expected #S by 3 points, got 0)");
  if (T.rows() == 0) throw std::invalid_argument("icp: the target is empty (expected #T by 3 points, got 0)");
  require_finite(S, "icp source");
  require_finite(T, "icp target");
  for (Eigen::Index f = 0; f < TF.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (TF(f, k) < 0 || TF(f, k) >= T.rows())
        throw std::invalid_argument("icp: target face " + std::to_string(f) + " has vertex index " +
                                    std::to_string(TF(f, k)) + ", expected [0, " + std::to_string(T.rows()) + ")");
  require_valid_start(initial, o);

  Target target(T, TF, o);
  return run_icp(S, target, o, initial, progress);
}

IcpResult icp(const Eigen::Ref<const RowMatX3f>& S, const PointIndex& index,
              const Eigen::Ref<const RowMatX3f>& T, const Eigen::Ref<const RowMatX3f>& TN,
              const IcpOptions& o, const Eigen::Matrix4d& initial, const ProgressCallback& progress) {
  if (S.rows() == 0) throw std::invalid_argument("icp: the source is empty (expected #S by 3 points, got 0)");
  if (T.rows() == 0) throw std::invalid_argument("icp: the target is empty (expected #T by 3 points, got 0)");
  if (index.size() != T.rows())
    throw std::invalid_argument("icp: the target index holds " + std::to_string(index.size()) +
                                " points, expected #T = " + std::to_string(T.rows()));
  if (o.method == IcpMethod::point_to_plane && TN.rows() != T.rows())
    throw std::invalid_argument("icp: expected target normals (" + std::to_string(T.rows()) + ", 3), got (" +
                                std::to_string(TN.rows()) + ", 3)");
  require_finite(S, "icp source");
  require_valid_start(initial, o);
  Target target(index, T, o.method == IcpMethod::point_to_plane ? RowMatX3f(TN) : RowMatX3f());
  return run_icp(S, target, o, initial, progress);
}

namespace {

IcpResult run_icp(const Eigen::Ref<const RowMatX3f>& S, const Target& target, const IcpOptions& o,
                  const Eigen::Matrix4d& initial, const ProgressCallback& progress) {
  IcpResult res;
  res.transform = initial;
  double previous_rmse = -1;
  const int needed = std::max(3, o.min_correspondences);
  for (int it = 0; it < o.max_iterations; ++it) {
    report_progress(progress, float(it) / float(o.max_iterations));
    RowMatX3f moved = transform_points(S, res.transform);
    std::vector<Pair> pairs = target.pairs(moved, o.max_correspondence_distance);
    if (o.method == IcpMethod::point_to_plane && std::isfinite(o.max_plane_distance))
      pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                                 [&](const Pair& p) {
                                   return !(std::abs(p.n.dot(moved.row(p.source).transpose() - p.q)) <=
                                            o.max_plane_distance);
                                 }),
                  pairs.end());
    if (o.trim_fraction > 0.f && !pairs.empty()) {
      size_t keep = std::max<size_t>(1, size_t(std::ceil(double(pairs.size()) * (1.0 - o.trim_fraction))));
      std::nth_element(pairs.begin(), pairs.begin() + (keep - 1), pairs.end(),
                       [](const Pair& a, const Pair& b) { return a.d < b.d; });
      pairs.resize(keep);
    }
    if (int(pairs.size()) < needed)
      throw std::invalid_argument("icp: " + std::to_string(pairs.size()) +
                                  " correspondences within max_correspondence_distance " +
                                  std::to_string(o.max_correspondence_distance) + ", need at least " +
                                  std::to_string(needed) + " (is the source near the target?)");
    double sq = 0;
    for (const Pair& p : pairs) {
      double r = o.method == IcpMethod::point_to_plane
                     ? double(p.n.dot(moved.row(p.source).transpose() - p.q))
                     : double(p.d);
      sq += r * r;
    }
    res.rmse = std::sqrt(sq / double(pairs.size()));
    res.correspondences = int(pairs.size());
    res.fitness = double(pairs.size()) / double(S.rows());
    Eigen::Matrix4d d = step(moved, pairs, o.method);
    res.transform = d * res.transform;
    res.iterations = it + 1;
    const double angle = Eigen::AngleAxisd(Eigen::Matrix3d(d.topLeftCorner<3, 3>())).angle();
    const double shift = d.topRightCorner<3, 1>().norm();
    const bool small_step = angle < o.rotation_tolerance && shift < o.translation_tolerance;
    const bool flat = previous_rmse >= 0 && std::abs(previous_rmse - res.rmse) <= o.relative_rmse_tolerance * res.rmse;
    previous_rmse = res.rmse;
    if (small_step || flat) {
      res.converged = true;
      break;
    }
  }
  report_progress(progress, 1.f);
  return res;
}

}  // namespace

}  // namespace rq
