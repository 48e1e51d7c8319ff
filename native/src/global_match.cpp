// Global match: mutual nearest descriptors (blocked GEMM distances), a consistency graph as
// bitsets, greedy maximal cliques from the best-connected seeds, Kabsch on each clique.
#include "reliquary/global_match.h"

#include <tbb/parallel_for.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace rq {

Eigen::Matrix4d rigid_fit(const Eigen::Ref<const RowMatX3d>& A, const Eigen::Ref<const RowMatX3d>& B) {
  if (A.rows() != B.rows() || A.rows() < 3)
    throw std::invalid_argument("rigid_fit: expected two (N, 3) sets with N >= 3, got " +
                                std::to_string(A.rows()) + " and " + std::to_string(B.rows()));
  const Eigen::Vector3d ca = A.colwise().mean().transpose(), cb = B.colwise().mean().transpose();
  Eigen::Matrix3d H = (A.rowwise() - ca.transpose()).transpose() * (B.rowwise() - cb.transpose());
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = R;
  M.topRightCorner<3, 1>() = cb - R * ca;
  return M;
}

namespace {

struct Nearest {
  int32_t index = -1;
  float best = std::numeric_limits<float>::infinity();    // squared descriptor distance
  float second = std::numeric_limits<float>::infinity();
};

void keep_two(Nearest& n, float d, int32_t j) {
  if (d < n.best) {
    n.second = n.best;
    n.best = d;
    n.index = j;
  } else if (d < n.second) {
    n.second = d;
  }
}

// For every row of Q its nearest and second-nearest row of R, and for every row of R the same in
// Q (squared Euclidean), from one blocked GEMM: each block of Q's rows gives its rows' results and
// a partial result per row of R, merged in block order (so ties go to the lower index, as a scan
// in order would).
void mutual_nearest_descriptors(const RowMatXf& Q, const RowMatXf& R, std::vector<Nearest>& q_in_r,
                                std::vector<Nearest>& r_in_q) {
  q_in_r.assign(Q.rows(), Nearest());
  r_in_q.assign(R.rows(), Nearest());
  if (R.rows() == 0 || Q.rows() == 0) return;
  const Eigen::VectorXf rn = R.rowwise().squaredNorm();
  const Eigen::Index block = 256;
  const Eigen::Index blocks = (Q.rows() + block - 1) / block;
  std::vector<Nearest> partial(size_t(blocks) * R.rows());  // per block, per row of R (distances without |r|^2)
  tbb::parallel_for(Eigen::Index(0), blocks, [&](Eigen::Index b) {
    const Eigen::Index start = b * block, count = std::min(block, Q.rows() - start);
    Eigen::MatrixXf D = -2.f * (Q.middleRows(start, count) * R.transpose());
    Nearest* col = &partial[size_t(b) * R.rows()];
    for (Eigen::Index i = 0; i < count; ++i) {
      const float qn = Q.row(start + i).squaredNorm();
      Nearest n;
      for (Eigen::Index j = 0; j < R.rows(); ++j) {
        const float d = D(i, j) + rn(j);
        keep_two(n, d, int32_t(j));
        keep_two(col[j], D(i, j) + qn, int32_t(start + i));
      }
      n.best = std::max(0.f, n.best + qn);
      n.second = std::max(0.f, n.second + qn);
      q_in_r[start + i] = n;
    }
  });
  tbb::parallel_for(Eigen::Index(0), R.rows(), [&](Eigen::Index j) {
    Nearest n;
    for (Eigen::Index b = 0; b < blocks; ++b) {
      const Nearest& p = partial[size_t(b) * R.rows() + j];
      keep_two(n, p.best, p.index);
      if (p.second < n.second) n.second = p.second;
    }
    n.best = std::max(0.f, n.best + rn(j));
    n.second = std::max(0.f, n.second + rn(j));
    r_in_q[j] = n;
  });
}

double angle_between(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  const Eigen::Matrix3d d = a.topLeftCorner<3, 3>() * b.topLeftCorner<3, 3>().transpose();
  return Eigen::AngleAxisd(d).angle();
}

}  // namespace

GlobalMatchResult global_match(const Eigen::Ref<const RowMatX3f>& S, const Eigen::Ref<const RowMatXf>& FS,
                               const Eigen::Ref<const RowMatX3f>& T, const Eigen::Ref<const RowMatXf>& FT,
                               const GlobalMatchOptions& o, const ProgressCallback& progress) {
  if (FS.rows() != S.rows() || FT.rows() != T.rows())
    throw std::invalid_argument("global_match: expected one descriptor row per point, got " +
                                std::to_string(FS.rows()) + " for " + std::to_string(S.rows()) +
                                " source and " + std::to_string(FT.rows()) + " for " +
                                std::to_string(T.rows()) + " target points");
  if (FS.cols() != FT.cols())
    throw std::invalid_argument("global_match: descriptor widths differ (" + std::to_string(FS.cols()) +
                                " and " + std::to_string(FT.cols()) + ")");
  if (!(o.tolerance > 0.f) || !std::isfinite(o.tolerance))
    throw std::invalid_argument("global_match: tolerance must be > 0, got " + std::to_string(o.tolerance));
  if (o.min_clique < 3) throw std::invalid_argument("global_match: min_clique must be >= 3");
  require_finite_rows(S, "global_match source");
  require_finite_rows(T, "global_match target");
  if (!FS.allFinite() || !FT.allFinite()) throw std::invalid_argument("global_match: descriptors are not finite");
  GlobalMatchResult res;
  if (S.rows() < o.min_clique || T.rows() < o.min_clique) return res;

  // 1. Mutual nearest descriptors, ordered by the ratio best / second best (Lowe 2004).
  const RowMatXf fs = FS, ft = FT;
  std::vector<Nearest> st, ts;
  mutual_nearest_descriptors(fs, ft, st, ts);
  report_progress(progress, 0.6f);
  struct Corr {
    int32_t s, t;
    float ratio;
  };
  std::vector<Corr> corr;
  for (Eigen::Index i = 0; i < S.rows(); ++i) {
    const int32_t j = st[i].index;
    if (j < 0 || ts[j].index != i) continue;
    const float ratio = st[i].second > 0 ? std::sqrt(st[i].best / st[i].second) : 1.f;
    corr.push_back({int32_t(i), j, ratio});
  }
  std::stable_sort(corr.begin(), corr.end(), [](const Corr& a, const Corr& b) { return a.ratio < b.ratio; });
  if (int(corr.size()) > o.max_correspondences) corr.resize(o.max_correspondences);
  const int n = int(corr.size());
  res.correspondences = n;
  if (n < o.min_clique) return res;

  // 2. Consistency graph: |d_S(i, j) - d_T(i, j)| <= tolerance, as bitsets.
  const int words = (n + 63) / 64;
  std::vector<uint64_t> adj(size_t(n) * words, 0);
  std::vector<int> degree(n, 0);
  tbb::parallel_for(0, n, [&](int i) {
    const Eigen::Vector3f si = S.row(corr[i].s).transpose(), ti = T.row(corr[i].t).transpose();
    uint64_t* row = &adj[size_t(i) * words];
    int d = 0;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const float ds = (S.row(corr[j].s).transpose() - si).norm();
      const float dt = (T.row(corr[j].t).transpose() - ti).norm();
      if (std::abs(ds - dt) <= o.tolerance) {
        row[j >> 6] |= uint64_t(1) << (j & 63);
        ++d;
      }
    }
    degree[i] = d;
  });
  report_progress(progress, 0.75f);

  // 3. Greedy maximal cliques from the best-connected seeds; each gives a Kabsch hypothesis.
  std::vector<int> by_degree(n);
  std::iota(by_degree.begin(), by_degree.end(), 0);
  std::stable_sort(by_degree.begin(), by_degree.end(), [&](int a, int b) { return degree[a] > degree[b]; });
  const int seeds = std::min(n, std::max(1, o.seeds));
  std::vector<MatchHypothesis> found(seeds);
  const float tol2 = o.tolerance * o.tolerance;
  auto count_inliers = [&](const Eigen::Matrix4d& M, std::vector<int>* members) {
    const Eigen::Matrix3f R = M.topLeftCorner<3, 3>().cast<float>();
    const Eigen::Vector3f t = M.topRightCorner<3, 1>().cast<float>();
    int c = 0;
    for (int k = 0; k < n; ++k)
      if ((R * S.row(corr[k].s).transpose() + t - T.row(corr[k].t).transpose()).squaredNorm() <= tol2) {
        ++c;
        if (members) members->push_back(k);
      }
    return c;
  };
  auto fit = [&](const std::vector<int>& members) {
    RowMatX3d A(members.size(), 3), B(members.size(), 3);
    for (size_t k = 0; k < members.size(); ++k) {
      A.row(k) = S.row(corr[members[k]].s).cast<double>();
      B.row(k) = T.row(corr[members[k]].t).cast<double>();
    }
    return rigid_fit(A, B);
  };
  tbb::parallel_for(0, seeds, [&](int q) {
    const int seed = by_degree[q];
    if (degree[seed] + 1 < o.min_clique) return;
    // Greedy: each candidate (by degree) joins when it is linked to every member so far, i.e. its
    // bit is set in the AND of the members' rows (kept as one bitset: a word per 64 candidates).
    std::vector<int> clique{seed};
    std::vector<uint64_t> common(adj.begin() + size_t(seed) * words, adj.begin() + size_t(seed + 1) * words);
    for (int c : by_degree) {
      if (c == seed || !((common[c >> 6] >> (c & 63)) & 1u)) continue;
      if (degree[c] + 1 < int(clique.size())) break;  // cannot be in a clique this large (sorted)
      clique.push_back(c);
      const uint64_t* row = &adj[size_t(c) * words];
      for (int w = 0; w < words; ++w) common[w] &= row[w];
    }
    if (int(clique.size()) < o.min_clique) return;
    Eigen::Matrix4d M = fit(clique);
    // Two rounds of re-fitting on all inliers of the clique's motion.
    for (int round = 0; round < 2; ++round) {
      std::vector<int> members;
      count_inliers(M, &members);
      if (int(members.size()) < 3) break;
      M = fit(members);
    }
    found[q].transform = M;
    found[q].inliers = count_inliers(M, nullptr);
    found[q].clique = int(clique.size());
  });
  report_progress(progress, 0.95f);

  // 4. Distinct hypotheses, most inliers first (ties: larger clique, then seed order).
  std::vector<int> order(seeds);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (found[a].inliers != found[b].inliers) return found[a].inliers > found[b].inliers;
    return found[a].clique > found[b].clique;
  });
  const double distinct_angle = double(o.distinct_angle_deg) * M_PI / 180.0;
  for (int q : order) {
    if (found[q].clique < o.min_clique || found[q].inliers < o.min_clique) continue;
    bool same = false;
    for (const MatchHypothesis& h : res.hypotheses)
      if (angle_between(h.transform, found[q].transform) < distinct_angle &&
          (h.transform.topRightCorner<3, 1>() - found[q].transform.topRightCorner<3, 1>()).norm() < o.distinct_shift)
        same = true;
    if (same) continue;
    res.hypotheses.push_back(found[q]);
    if (int(res.hypotheses.size()) >= o.hypotheses) break;
  }
  report_progress(progress, 1.f);
  return res;
}

}  // namespace rq
