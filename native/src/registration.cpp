// register_scans: prepare every scan (two voxel scales, normals, FPFH, samples), match and refine
// every pair in parallel, keep the pairs that pass the overlap / ambiguity / constraint checks,
// initialise along a maximum spanning tree, optimise the pose graph, refine once more from the
// graph's poses, and report per scan and per link.
#include "reliquary/registration.h"

#include <tbb/parallel_for.h>
#include <tbb/blocked_range.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include "reliquary/fpfh.h"
#include "reliquary/global_match.h"
#include "reliquary/icp.h"
#include "reliquary/normals.h"
#include "reliquary/point_index.h"
#include "reliquary/pose_graph.h"
#include "reliquary/voxel_downsample.h"

namespace rq {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

struct Prepared {
  bool usable = false;
  RowMatX3f fine, fine_normals;
  std::unique_ptr<PointIndex> fine_index;
  RowMatX3f feature, feature_normals;
  std::unique_ptr<PointIndex> feature_index;
  RowMatX3f keypoints;
  RowMatXf descriptors;
  RowMatX3f sample;         // of the fine cloud: ICP source and figures
  RowMatX3f early_sample;   // a subset of sample: the first fine ICP rounds
  RowMatX3f coarse_sample;  // of the feature cloud: coarse ICP source
  RowMatX3f early_coarse_sample;  // a subset of it: the first coarse ICP round
  RowMatX3f check;          // of the fine cloud: hypothesis scores (pairs and joins of groups)
  // Free space seen from the scanner: per direction cell the nearest range (3 x 3 cells dilated),
  // +inf where nothing returned. Empty when the scanner position is unknown.
  Eigen::Vector3f view = Eigen::Vector3f::Zero();
  std::vector<float> nearest_range;
  int azimuth_cells = 0, elevation_cells = 0;
  float cell = 0;

  int cell_of(const Eigen::Vector3f& d) const {
    const float r = d.norm();
    if (!(r > 0)) return -1;
    const float az = std::atan2(d.y(), d.x()) + float(M_PI);
    const float el = std::asin(std::max(-1.f, std::min(1.f, d.z() / r))) + float(M_PI / 2);
    const int a = std::min(azimuth_cells - 1, int(az / cell)), e = std::min(elevation_cells - 1, int(el / cell));
    return e * azimuth_cells + a;
  }

  // From the scan as captured (not downsampled: near the scanner a voxel spans several cells).
  void build_free_space(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Vector3f& v, float cell_deg) {
    view = v;
    cell = cell_deg * float(M_PI / 180);
    azimuth_cells = int(std::ceil(2 * M_PI / cell));
    elevation_cells = int(std::ceil(M_PI / cell));
    std::vector<float> raw(size_t(azimuth_cells) * elevation_cells, std::numeric_limits<float>::infinity());
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      const Eigen::Vector3f d = P.row(i).transpose() - view;
      const int c = cell_of(d);
      if (c >= 0) raw[c] = std::min(raw[c], d.norm());
    }
    nearest_range = raw;
    for (int e = 0; e < elevation_cells; ++e)
      for (int a = 0; a < azimuth_cells; ++a) {
        float m = raw[size_t(e) * azimuth_cells + a];
        for (int de = -1; de <= 1; ++de)
          for (int da = -1; da <= 1; ++da) {
            const int ee = e + de, aa = (a + da + azimuth_cells) % azimuth_cells;
            if (ee < 0 || ee >= elevation_cells) continue;
            m = std::min(m, raw[size_t(ee) * azimuth_cells + aa]);
          }
        nearest_range[size_t(e) * azimuth_cells + a] = m;
      }
  }

  // Points of `P` (in this scan's frame) lying in space this scanner saw through (a return more
  // than `margin` behind the point in every nearby direction): none for a right alignment, some
  // for a symmetric twin (its walls and stacks land where this scanner looked past). 0 when the
  // scanner position is unknown.
  int free_space_count(const RowMatX3f& P, float margin) const {
    if (nearest_range.empty()) return 0;
    int violating = 0;
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      const Eigen::Vector3f d = P.row(i).transpose() - view;
      const int c = cell_of(d);
      if (c < 0 || !std::isfinite(nearest_range[c])) continue;
      if (nearest_range[c] > d.norm() + margin) ++violating;
    }
    return violating;
  }
};

RowMatX3f random_rows(const RowMatX3f& P, int count, uint64_t seed) {
  if (P.rows() <= count) return P;
  std::vector<int32_t> idx(P.rows());
  std::iota(idx.begin(), idx.end(), 0);
  std::mt19937_64 rng(seed);
  for (int i = 0; i < count; ++i) {  // partial Fisher-Yates, then sorted (memory order)
    std::uniform_int_distribution<int64_t> pick(i, int64_t(idx.size()) - 1);
    std::swap(idx[i], idx[pick(rng)]);
  }
  idx.resize(count);
  std::sort(idx.begin(), idx.end());
  RowMatX3f out(count, 3);
  for (int i = 0; i < count; ++i) out.row(i) = P.row(idx[i]);
  return out;
}

Eigen::Matrix4d inverse_rigid(const Eigen::Matrix4d& M) {
  Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
  I.topLeftCorner<3, 3>() = M.topLeftCorner<3, 3>().transpose();
  I.topRightCorner<3, 1>() = -M.topLeftCorner<3, 3>().transpose() * M.topRightCorner<3, 1>();
  return I;
}

double rotation_angle(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  return Eigen::AngleAxisd(Eigen::Matrix3d(a.topLeftCorner<3, 3>() * b.topLeftCorner<3, 3>().transpose())).angle();
}

// Figures of b's sample against a's fine cloud at x_a = T x_b.
struct PairFigures {
  int inliers = 0;          // b's sample points with a partner within overlap_distance
  double fraction = 0;      // inliers / sample size
  double rms = 0;           // point-to-plane
  Mat6 information = Mat6::Zero();  // mean J J' in b's frame, J = (p x n, n)
  double constraint = 0;    // smallest / largest eigenvalue of the centred, scaled information
};

PairFigures figures(const Prepared& A, const Prepared& B, const Eigen::Matrix4d& T, float distance,
                    bool coarse = false) {
  PairFigures f;
  const RowMatX3f& src = coarse ? B.coarse_sample : B.sample;
  const RowMatX3f& tgt = coarse ? A.feature : A.fine;
  const RowMatX3f& tn = coarse ? A.feature_normals : A.fine_normals;
  const RowMatX3f moved = transform_points(src, T);
  const NearestResult nr = (coarse ? A.feature_index : A.fine_index)->nearest(moved);
  const Eigen::Matrix3d Rt = T.topLeftCorner<3, 3>().transpose();
  std::vector<int> keep;
  double sq = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < moved.rows(); ++i) {
    if (!(nr.distances(i) <= distance)) continue;
    const Eigen::Vector3f n = tn.row(nr.indices(i)).transpose();
    if (n.squaredNorm() == 0) continue;
    const double r = n.dot(moved.row(i).transpose() - tgt.row(nr.indices(i)).transpose());
    sq += r * r;
    keep.push_back(int(i));
    centre += src.row(i).transpose().cast<double>();
  }
  f.inliers = int(keep.size());
  f.fraction = src.rows() ? double(keep.size()) / double(src.rows()) : 0;
  if (keep.size() < 6 || coarse) return f;
  f.rms = std::sqrt(sq / double(keep.size()));
  centre /= double(keep.size());
  double radius2 = 0;
  for (int i : keep) radius2 += (B.sample.row(i).transpose().cast<double>() - centre).squaredNorm();
  const double L = std::sqrt(radius2 / double(keep.size())) + 1e-12;
  Mat6 C = Mat6::Zero();
  for (int i : keep) {
    const Eigen::Vector3d p = B.sample.row(i).transpose().cast<double>();
    const Eigen::Vector3d n = Rt * A.fine_normals.row(nr.indices(i)).transpose().cast<double>();
    Eigen::Matrix<double, 6, 1> J, Jc;
    J << p.cross(n), n;
    Jc << (p - centre).cross(n) / L, n;
    f.information += J * J.transpose();
    C += Jc * Jc.transpose();
  }
  f.information /= double(keep.size());
  Eigen::SelfAdjointEigenSolver<Mat6> es(C);
  const double top = es.eigenvalues().maxCoeff();
  f.constraint = top > 0 ? std::max(0.0, es.eigenvalues().minCoeff()) / top : 0;
  return f;
}

IcpOptions icp_options(float distance, int iterations) {
  IcpOptions o;
  o.method = IcpMethod::point_to_plane;
  o.max_iterations = iterations;
  o.max_correspondence_distance = distance;
  o.trim_fraction = 0.05f;
  o.rotation_tolerance = 1e-6;
  o.translation_tolerance = 1e-5;
  o.relative_rmse_tolerance = 1e-4;
  o.min_correspondences = 10;
  return o;
}

// One round of the coarse ICP (feature clouds) from `start`: round 0 (gate match_tolerance, on B's
// early coarse sample) or round 1 (gate feature_voxel, the whole coarse sample); false when ICP
// found too few pairs on the way.
bool refine_coarse_round(const Prepared& A, const Prepared& B, const RegistrationOptions& o, int round,
                         const Eigen::Matrix4d& start, Eigen::Matrix4d& out) {
  try {
    out = icp(round == 0 ? B.early_coarse_sample : B.coarse_sample, *A.feature_index, A.feature, A.feature_normals,
              icp_options(round == 0 ? o.match_tolerance : o.feature_voxel, 30), start)
              .transform;
    return out.allFinite();
  } catch (const std::invalid_argument&) {
    return false;
  }
}

// Coarse (optional) then fine ICP from `start`; false when ICP found too few pairs on the way.
// The first two fine rounds (gates 2 and 1 overlap_distance) run on B's early sample (a subset of
// its fine sample), the last (plane_distance) on the whole fine sample: it alone sets the result.
bool refine(const Prepared& A, const Prepared& B, const RegistrationOptions& o, Eigen::Matrix4d start,
            bool coarse, Eigen::Matrix4d& out) {
  Eigen::Matrix4d M = start;
  if (coarse && !(refine_coarse_round(A, B, o, 0, M, M) && refine_coarse_round(A, B, o, 1, M, M))) return false;
  try {
    M = icp(B.early_sample, *A.fine_index, A.fine, A.fine_normals, icp_options(2.f * o.overlap_distance, 30), M).transform;
    M = icp(B.early_sample, *A.fine_index, A.fine, A.fine_normals, icp_options(o.overlap_distance, 40), M).transform;
    IcpOptions tight = icp_options(o.overlap_distance, 40);
    tight.max_plane_distance = o.plane_distance;
    M = icp(B.sample, *A.fine_index, A.fine, A.fine_normals, tight, M).transform;
    out = M;
    return out.allFinite();
  } catch (const std::invalid_argument&) {
    return false;
  }
}

double link_overlap(const Prepared& A, const Prepared& B, const Eigen::Matrix4d& T, float distance,
                    const PairFigures& fb) {
  const PairFigures fa = figures(B, A, inverse_rigid(T), distance);
  return std::max(fa.fraction, fb.fraction);
}

// Agreement of the alignment x_a = T x_b, from both sides (the check samples): each sample's share
// with a partner within overlap_distance on the other scan, weighted 1 - d^2 / distance^2 so a
// tight fit counts more than a loose one, minus free_space_weight times the share lying where the
// other scanner saw through (free space: a point there contradicts what that scanner measured).
// About the overlap for a right alignment; lower, often negative, for a symmetric twin.
struct Agreement {
  double score = 0;
  double overlap = 0;  // the larger unweighted share of the two sides
  double free = 0;     // share of both samples in the other's free space
};

Agreement agreement(const Prepared& A, const Prepared& B, const Eigen::Matrix4d& T, const RegistrationOptions& o) {
  Agreement g;
  if (!A.usable || !B.usable) return g;
  const double d2 = double(o.overlap_distance) * o.overlap_distance;
  double weighted = 0, violating = 0, total = 0;
  for (int side = 0; side < 2; ++side) {
    const Prepared& S = side ? A : B;  // moved into D's frame
    const Prepared& D = side ? B : A;
    const RowMatX3f moved = transform_points(S.check, side ? inverse_rigid(T) : T);
    const NearestResult nr = D.fine_index->nearest(moved);
    int near = 0;
    for (Eigen::Index i = 0; i < moved.rows(); ++i) {
      const double d = nr.distances(i);
      if (!(d <= o.overlap_distance)) continue;
      ++near;
      weighted += 1.0 - d * d / d2;
    }
    violating += D.free_space_count(moved, 2.f * o.overlap_distance);
    total += double(moved.rows());
    if (moved.rows()) g.overlap = std::max(g.overlap, double(near) / double(moved.rows()));
  }
  if (total == 0) return g;
  g.free = violating / total;
  g.score = (weighted - o.free_space_weight * violating) / total;
  return g;
}

// The same on the feature clouds for ranking coarse hypotheses (looser: the coarse fit is off by
// about a feature voxel).
double coarse_agreement(const Prepared& A, const Prepared& B, const Eigen::Matrix4d& T, const RegistrationOptions& o) {
  const PairFigures f = figures(A, B, T, o.feature_voxel, true);
  const RowMatX3f moved_b = transform_points(B.coarse_sample, T);
  const RowMatX3f moved_a = transform_points(A.coarse_sample, inverse_rigid(T));
  const double violating = A.free_space_count(moved_b, 2.f * o.feature_voxel) +
                           B.free_space_count(moved_a, 2.f * o.feature_voxel);
  const double total = double(B.coarse_sample.rows() + A.coarse_sample.rows());
  return (double(f.inliers) - o.free_space_weight * violating * double(B.coarse_sample.rows()) / total) /
         double(std::max<Eigen::Index>(1, B.coarse_sample.rows()));
}

// One refined hypothesis of a pair.
struct Candidate {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();  // b -> a
  PairFigures f;  // b's fine sample against a
  Agreement g;
};

struct PairOutcome {
  RegistrationLink link;
  std::vector<Candidate> candidates;  // plausible refined hypotheses, best agreement first
  bool ambiguous = false;             // the pair alone cannot tell its best two apart
  // The candidate the joined poses agree with (index into candidates), -1: none.
  int chosen = -1;
};

bool same_motion(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, double angle, double shift) {
  return rotation_angle(a, b) < angle && (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm() < shift;
}

PairOutcome process_pair(const Prepared& A, const Prepared& B, int a, int b, const RegistrationOptions& o,
                         const Eigen::Matrix4d* initial_guess) {
  PairOutcome out;
  out.link.a = a;
  out.link.b = b;
  out.link.status = "no match";
  if (!A.usable || !B.usable) {
    out.link.status = "too few points";
    return out;
  }
  const double same_angle = 0.5 * M_PI / 180, same_shift = 2 * o.overlap_distance;
  std::vector<Candidate> refined;
  auto add = [&](const Eigen::Matrix4d& T) {
    for (const Candidate& c : refined)
      if (same_motion(c.T, T, same_angle, same_shift)) return;
    refined.push_back({T, figures(A, B, T, o.overlap_distance), agreement(A, B, T, o)});
  };
  if (initial_guess) {
    Eigen::Matrix4d T;
    if (refine(A, B, o, *initial_guess, true, T)) add(T);
  } else {
    GlobalMatchOptions go;
    go.tolerance = o.match_tolerance;
    go.hypotheses = o.hypotheses;
    const GlobalMatchResult gm = global_match(B.keypoints, B.descriptors, A.keypoints, A.descriptors, go);
    // Every hypothesis through the coarse ICP (hypotheses that its first round brings to the same
    // motion go on once), ranked by its coarse agreement (free space counted against it); the best
    // few through the fine ICP. None is dropped for being second while it scores about as well as
    // the best (fine_ratio): a twin and the truth both go on, and the joins of groups (below)
    // decide between them. One far below the best, or below hopeless_overlap, is not refined: a
    // pair whose every hypothesis is hopeless gets no fine ICP at all ("no overlap").
    struct Coarse {
      Eigen::Matrix4d T;
      double score;
    };
    std::vector<Eigen::Matrix4d> first_round;
    std::vector<Coarse> coarse;
    for (const MatchHypothesis& h : gm.hypotheses) {
      Eigen::Matrix4d T1, T;
      if (!refine_coarse_round(A, B, o, 0, h.transform, T1)) continue;
      bool seen = false;
      for (const Eigen::Matrix4d& f : first_round) seen = seen || same_motion(f, T1, same_angle, same_shift);
      if (seen) continue;
      first_round.push_back(T1);
      if (!refine_coarse_round(A, B, o, 1, T1, T)) continue;
      for (const Coarse& c : coarse) seen = seen || same_motion(c.T, T, same_angle, same_shift);
      if (!seen) coarse.push_back({T, coarse_agreement(A, B, T, o)});
    }
    std::stable_sort(coarse.begin(), coarse.end(), [](const Coarse& x, const Coarse& y) { return x.score > y.score; });
    const double worth = coarse.empty() ? 0.0 : std::max(double(o.hopeless_overlap), double(o.fine_ratio) * coarse[0].score);
    for (size_t c = 0; c < coarse.size() && c < size_t(o.fine_hypotheses) && coarse[c].score >= worth; ++c) {
      Eigen::Matrix4d T;
      if (refine(A, B, o, coarse[c].T, false, T)) add(T);
    }
    if (!coarse.empty() && coarse[0].score < o.hopeless_overlap) {
      out.link.transform = coarse[0].T;
      out.link.overlap = std::max(0.0, coarse[0].score);
      out.link.status = "no overlap";
      return out;
    }
  }
  // Plausible: enough overlap, every motion constrained, not mostly in free space.
  std::string reason = "no match";
  for (const Candidate& c : refined) {
    std::string why;
    if (c.f.inliers < 30 || c.g.overlap < o.min_overlap) why = "low overlap";
    else if (c.g.free > o.max_free_space) why = "free-space conflict";
    else if (c.f.constraint < o.min_constraint) why = "unconstrained";
    else if (!(c.g.score > 0)) why = "free-space conflict";
    if (why.empty()) out.candidates.push_back(c);
    else if (reason == "no match" || (reason == "low overlap" && why != "low overlap")) reason = why;
  }
  std::stable_sort(out.candidates.begin(), out.candidates.end(),
                   [](const Candidate& x, const Candidate& y) { return x.g.score > y.g.score; });
  const Candidate* best = out.candidates.empty() ? (refined.empty() ? nullptr : &refined[0]) : &out.candidates[0];
  if (best) {
    out.link.transform = best->T;
    out.link.inliers = best->f.inliers;
    out.link.rms = best->f.rms;
    out.link.overlap = best->g.overlap;
  }
  if (out.candidates.empty()) {
    out.link.status = reason;
    return out;
  }
  out.ambiguous = out.candidates.size() > 1 &&
                  out.candidates[1].g.score >= double(o.ambiguity_ratio) * out.candidates[0].g.score;
  out.link.status = out.ambiguous ? "ambiguous" : "accepted";
  return out;
}

// Joins scans into rigid groups, the most decisive join first. A join of groups X and Y is
// hypothesised by every candidate of every pair between them (composed with the poses inside the
// groups) and scored by the agreement of EVERY pair across X and Y at that hypothesis, so a twin
// that one pair cannot tell from the truth is outvoted by the pairs it contradicts (a wall in
// another station's free space, stacks that do not meet), and a wrong link inside a loop is
// never chosen. A join is made when its best hypothesis scores at least min_overlap and the
// second best (a distinct motion) less than ambiguity_ratio of it; the order is by the margin
// between them. group[i]: the scan's group; pose[i]: scan -> its group's frame.
void join_groups(const std::vector<Prepared>& prep, const std::vector<std::pair<int, int>>& pairs,
                 const std::vector<PairOutcome>& outcome, const RegistrationOptions& o, std::vector<int>& group,
                 std::vector<Eigen::Matrix4d>& pose) {
  const int n = int(prep.size());
  group.resize(n);
  std::iota(group.begin(), group.end(), 0);
  pose.assign(n, Eigen::Matrix4d::Identity());
  struct Join {
    int x = -1, y = -1;
    Eigen::Matrix4d H = Eigen::Matrix4d::Identity();  // y's group frame -> x's group frame
    double best = 0, second = 0;
    bool valid = false;
  };
  const double angle = 2 * M_PI / 180, shift = 4 * o.overlap_distance;
  const int max_tries = 8;
  auto evaluate = [&](int X, int Y) {
    Join j;
    j.x = X;
    j.y = Y;
    // Hypotheses from the candidates of pairs across, strongest pairwise first.
    struct Hyp {
      Eigen::Matrix4d H;
      double pair_score;
    };
    std::vector<Hyp> hyps;
    for (size_t k = 0; k < pairs.size(); ++k) {
      const int a = pairs[k].first, b = pairs[k].second;
      const bool ab = group[a] == X && group[b] == Y, ba = group[a] == Y && group[b] == X;
      if (!ab && !ba) continue;
      for (const Candidate& c : outcome[k].candidates) {
        const Eigen::Matrix4d Hab = pose[a] * c.T * inverse_rigid(pose[b]);  // group[b] -> group[a]
        hyps.push_back({ab ? Hab : inverse_rigid(Hab), c.g.score});
      }
    }
    std::stable_sort(hyps.begin(), hyps.end(), [](const Hyp& p, const Hyp& q) { return p.pair_score > q.pair_score; });
    std::vector<Eigen::Matrix4d> distinct;
    for (const Hyp& h : hyps) {
      bool seen = false;
      for (const Eigen::Matrix4d& d : distinct) seen = seen || same_motion(d, h.H, angle, shift);
      if (!seen) distinct.push_back(h.H);
      if (int(distinct.size()) >= max_tries) break;
    }
    if (distinct.empty()) return j;
    std::vector<int> xs, ys;
    for (int i = 0; i < n; ++i) {
      if (group[i] == X) xs.push_back(i);
      if (group[i] == Y) ys.push_back(i);
    }
    // A hypothesis that puts any pair across in free space beyond max_free_space is out, as a
    // candidate of one pair would be.
    std::vector<double> score(distinct.size(), 0.0);
    for (size_t h = 0; h < distinct.size(); ++h)
      for (int i : xs)
        for (int q : ys) {
          const Agreement g = agreement(prep[i], prep[q], inverse_rigid(pose[i]) * distinct[h] * pose[q], o);
          score[h] += g.free > o.max_free_space ? -std::numeric_limits<double>::infinity() : g.score;
        }
    size_t top = 0;
    for (size_t h = 1; h < distinct.size(); ++h)
      if (score[h] > score[top]) top = h;
    if (!std::isfinite(score[top])) return j;
    j.H = distinct[top];
    j.best = score[top];
    j.second = 0;
    for (size_t h = 0; h < distinct.size(); ++h)
      if (h != top) j.second = std::max(j.second, score[h]);
    j.valid = true;
    return j;
  };
  std::map<std::pair<int, int>, Join> cache;
  while (true) {
    std::vector<std::pair<int, int>> keys;
    for (size_t k = 0; k < pairs.size(); ++k) {
      if (outcome[k].candidates.empty()) continue;
      const int X = std::min(group[pairs[k].first], group[pairs[k].second]);
      const int Y = std::max(group[pairs[k].first], group[pairs[k].second]);
      if (X != Y && !cache.count({X, Y}) && std::find(keys.begin(), keys.end(), std::make_pair(X, Y)) == keys.end())
        keys.emplace_back(X, Y);
    }
    std::vector<Join> fresh(keys.size());
    tbb::parallel_for(size_t(0), keys.size(), [&](size_t q) { fresh[q] = evaluate(keys[q].first, keys[q].second); });
    for (size_t q = 0; q < keys.size(); ++q) cache[keys[q]] = fresh[q];
    const Join* pick = nullptr;
    for (const auto& kv : cache) {
      const Join& j = kv.second;
      if (!j.valid || j.best < o.min_overlap || j.second >= double(o.ambiguity_ratio) * j.best) continue;
      if (!pick || j.best - j.second > pick->best - pick->second) pick = &j;
    }
    if (!pick) break;
    const Join j = *pick;
    for (int i = 0; i < n; ++i)
      if (group[i] == j.y) {
        group[i] = j.x;
        pose[i] = j.H * pose[i];
      }
    for (auto it = cache.begin(); it != cache.end();) {
      const bool stale = it->first.first == j.x || it->first.second == j.x || it->first.first == j.y ||
                         it->first.second == j.y;
      it = stale ? cache.erase(it) : std::next(it);
    }
  }
}

void prepare(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Vector3f* viewpoint, const RegistrationOptions& o,
             uint64_t seed, Prepared& s) {
  VoxelDownsampleOptions vo;
  vo.voxel_size = o.fine_voxel;
  s.fine = voxel_downsample(P, vo).positions;
  if (s.fine.rows() < 50) return;
  s.fine_index = std::make_unique<PointIndex>(s.fine);
  NormalOptions fno;
  fno.k = 16;
  fno.orientation = NormalOrientation::none;
  s.fine_normals = estimate_normals(s.fine, fno);
  vo.voxel_size = o.feature_voxel;
  s.feature = voxel_downsample(s.fine, vo).positions;
  if (s.feature.rows() < 20) return;
  s.feature_index = std::make_unique<PointIndex>(s.feature);
  NormalOptions no;
  no.k = 30;
  no.radius = o.normal_radius;
  no.orientation = NormalOrientation::toward;
  no.toward = viewpoint ? *viewpoint : Eigen::Vector3f(s.fine.colwise().mean().transpose());
  s.feature_normals = estimate_normals(s.feature, no);
  FpfhOptions fo;
  fo.radius = o.feature_radius;
  const RowMatXf fpfh = compute_fpfh(s.feature, s.feature_normals, *s.feature_index, fo);
  // Keypoints: the feature point nearest each keypoint voxel's centroid, with a descriptor.
  vo.voxel_size = o.keypoint_voxel;
  const RowMatX3f centroids = voxel_downsample(s.feature, vo).positions;
  const NearestResult nr = s.feature_index->nearest(centroids);
  std::vector<int32_t> pick(nr.indices.data(), nr.indices.data() + nr.indices.size());
  std::sort(pick.begin(), pick.end());
  pick.erase(std::unique(pick.begin(), pick.end()), pick.end());
  pick.erase(std::remove_if(pick.begin(), pick.end(),
                            [&](int32_t i) { return s.feature_normals.row(i).squaredNorm() == 0 || fpfh.row(i).sum() == 0; }),
             pick.end());
  if (int(pick.size()) > o.max_keypoints) {
    std::mt19937_64 rng(seed);
    std::shuffle(pick.begin(), pick.end(), rng);
    pick.resize(o.max_keypoints);
    std::sort(pick.begin(), pick.end());
  }
  s.keypoints.resize(pick.size(), 3);
  s.descriptors.resize(pick.size(), kFpfhBins);
  for (size_t k = 0; k < pick.size(); ++k) {
    s.keypoints.row(k) = s.feature.row(pick[k]);
    s.descriptors.row(k) = fpfh.row(pick[k]);
  }
  if (o.max_free_space < 1.f || o.free_space_weight > 0.f) {
    // Cells no finer than about 8 returns each on average (a sparse scan leaves gaps in a fine
    // range image, and a gap would show the wall behind a surface as free space).
    const float sparse_deg = float(std::sqrt(4 * M_PI * 8 / double(P.rows())) * 180 / M_PI);
    s.build_free_space(P, *no.toward, std::max(o.free_space_cell_deg, sparse_deg));
  }
  s.sample = random_rows(s.fine, o.fine_points, seed * 2654435761u + 1);
  s.early_sample = random_rows(s.sample, o.early_fine_points, seed * 2654435761u + 4);
  s.coarse_sample = random_rows(s.feature, 5000, seed * 2654435761u + 2);
  s.early_coarse_sample = random_rows(s.coarse_sample, o.early_coarse_points, seed * 2654435761u + 5);
  s.check = random_rows(s.fine, o.check_points, seed * 2654435761u + 3);
  s.usable = s.keypoints.rows() >= 10;
}

void validate_options(const RegistrationOptions& o) {
  auto positive = [](float v, const char* name) {
    if (!(v > 0.f) || !std::isfinite(v))
      throw std::invalid_argument(std::string("register_scans: ") + name + " must be > 0, got " + std::to_string(v));
  };
  positive(o.fine_voxel, "fine_voxel");
  positive(o.feature_voxel, "feature_voxel");
  positive(o.normal_radius, "normal_radius");
  positive(o.feature_radius, "feature_radius");
  positive(o.keypoint_voxel, "keypoint_voxel");
  positive(o.match_tolerance, "match_tolerance");
  positive(o.overlap_distance, "overlap_distance");
  positive(o.plane_distance, "plane_distance");
  if (o.max_keypoints < 10) throw std::invalid_argument("register_scans: max_keypoints must be >= 10");
  if (o.fine_points < 100) throw std::invalid_argument("register_scans: fine_points must be >= 100");
  if (o.early_coarse_points < 100)
    throw std::invalid_argument("register_scans: early_coarse_points must be >= 100, got " + std::to_string(o.early_coarse_points));
  if (o.early_fine_points < 100)
    throw std::invalid_argument("register_scans: early_fine_points must be >= 100, got " + std::to_string(o.early_fine_points));
  if (!(o.hopeless_overlap >= 0.f && o.hopeless_overlap <= 1.f))
    throw std::invalid_argument("register_scans: hopeless_overlap must be in [0, 1], got " + std::to_string(o.hopeless_overlap));
  if (!(o.fine_ratio >= 0.f && o.fine_ratio <= 1.f))
    throw std::invalid_argument("register_scans: fine_ratio must be in [0, 1], got " + std::to_string(o.fine_ratio));
  if (o.hypotheses < 1) throw std::invalid_argument("register_scans: hypotheses must be >= 1");
  if (o.fine_hypotheses < 1) throw std::invalid_argument("register_scans: fine_hypotheses must be >= 1");
  positive(o.free_space_cell_deg, "free_space_cell_deg");
  if (o.check_points < 100) throw std::invalid_argument("register_scans: check_points must be >= 100");
  if (!(o.free_space_weight >= 0.f) || !std::isfinite(o.free_space_weight))
    throw std::invalid_argument("register_scans: free_space_weight must be >= 0, got " + std::to_string(o.free_space_weight));
  if (!(o.max_free_space >= 0.f && o.max_free_space <= 1.f))
    throw std::invalid_argument("register_scans: max_free_space must be in [0, 1], got " + std::to_string(o.max_free_space));
}

}  // namespace

RegistrationResult register_scans(const std::vector<Eigen::Ref<const RowMatX3f>>& scans,
                                  const Eigen::Ref<const RowMatX3f>& viewpoints,
                                  const std::vector<Eigen::Matrix4d>& initial,
                                  const RegistrationOptions& o, const ProgressCallback& progress) {
  const int n = int(scans.size());
  if (n < 2) throw std::invalid_argument("register_scans: expected at least 2 scans, got " + std::to_string(n));
  for (int i = 0; i < n; ++i) {
    if (scans[i].rows() == 0) throw std::invalid_argument("register_scans: scan " + std::to_string(i) + " is empty");
    require_finite_rows(scans[i], ("register_scans scan " + std::to_string(i)).c_str());
  }
  if (o.reference < 0 || o.reference >= n)
    throw std::invalid_argument("register_scans: reference " + std::to_string(o.reference) + " outside [0, " +
                                std::to_string(n) + ")");
  if (viewpoints.rows() != 0 && viewpoints.rows() != n)
    throw std::invalid_argument("register_scans: expected viewpoints (" + std::to_string(n) + ", 3) or none, got (" +
                                std::to_string(viewpoints.rows()) + ", 3)");
  if (!initial.empty() && int(initial.size()) != n)
    throw std::invalid_argument("register_scans: expected " + std::to_string(n) + " initial poses or none, got " +
                                std::to_string(initial.size()));
  for (const Eigen::Matrix4d& M : initial)
    if (!M.allFinite()) throw std::invalid_argument("register_scans: an initial pose is not finite");
  validate_options(o);
  const bool guided = !initial.empty();

  // 1. Per scan (each step parallel inside).
  std::vector<Prepared> prep(n);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3f vp;
    const bool has_vp = viewpoints.rows() == n && viewpoints.row(i).allFinite();
    if (has_vp) vp = viewpoints.row(i).transpose();
    prepare(scans[i], has_vp ? &vp : nullptr, o, o.seed + uint64_t(i) * 7919u, prep[i]);
    report_progress(progress, 0.3f * float(i + 1) / float(n));
  }

  // 2. Every pair (a < b), in parallel batches so progress and cancel come between them.
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) pairs.emplace_back(a, b);
  std::vector<PairOutcome> outcome(pairs.size());
  std::vector<Eigen::Matrix4d> guess(pairs.size());
  if (guided)
    for (size_t k = 0; k < pairs.size(); ++k) guess[k] = inverse_rigid(initial[pairs[k].first]) * initial[pairs[k].second];
  // One parallel loop over all pairs (a pair's cost varies by 10x: batches of a core's count left
  // cores idle); progress and cancel from the calling thread whenever it finishes a pair.
  {
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<size_t> done{0};
    tbb::parallel_for(tbb::blocked_range<size_t>(0, pairs.size(), 1), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t k = r.begin(); k < r.end(); ++k) {
        const int a = pairs[k].first, b = pairs[k].second;
        outcome[k] = process_pair(prep[a], prep[b], a, b, o, guided ? &guess[k] : nullptr);
        const size_t finished = ++done;
        if (std::this_thread::get_id() == caller)
          report_progress(progress, 0.3f + 0.55f * float(finished) / float(pairs.size()));
      }
    });
    report_progress(progress, 0.85f);
  }

  // 3. Groups and the poses inside them: joined by agreement, or given by the initial poses.
  std::vector<int> group;
  std::vector<Eigen::Matrix4d> pose(n, Eigen::Matrix4d::Identity());
  if (guided) {
    group.resize(n);
    std::iota(group.begin(), group.end(), 0);
    for (int i = 0; i < n; ++i) pose[i] = initial[i];
    bool changed = true;  // groups: connected through pairs that refined to something plausible
    while (changed) {
      changed = false;
      for (size_t k = 0; k < pairs.size(); ++k) {
        const int ga = group[pairs[k].first], gb = group[pairs[k].second];
        if (outcome[k].candidates.empty() || ga == gb) continue;
        for (int& g : group)
          if (g == std::max(ga, gb)) g = std::min(ga, gb);
        changed = true;
      }
    }
  } else {
    join_groups(prep, pairs, outcome, o, group, pose);
  }
  {
    const Eigen::Matrix4d to_ref = inverse_rigid(pose[o.reference]);
    for (int i = 0; i < n; ++i)
      if (group[i] == group[o.reference] || guided) pose[i] = to_ref * pose[i];
  }
  std::vector<bool> reached(n, false);
  for (int i = 0; i < n; ++i) reached[i] = group[i] == group[o.reference];
  // Each pair inside a group: the candidate the group's poses agree with (none: a wrong link the
  // joins did not follow, or the pair measured nothing plausible).
  for (size_t k = 0; k < pairs.size(); ++k) {
    PairOutcome& out = outcome[k];
    const int a = pairs[k].first, b = pairs[k].second;
    if (group[a] != group[b]) continue;
    const Eigen::Matrix4d T = inverse_rigid(pose[a]) * pose[b];
    const double agree_shift = guided ? 0.5 * o.match_tolerance : 4 * o.overlap_distance;
    for (size_t c = 0; c < out.candidates.size() && out.chosen < 0; ++c)
      if (same_motion(out.candidates[c].T, T, (guided ? 5.0 : 2.0) * M_PI / 180, agree_shift)) out.chosen = int(c);
    if (out.chosen >= 0) {
      const Candidate& c = out.candidates[size_t(out.chosen)];
      out.link.transform = c.T;
      out.link.inliers = c.f.inliers;
      out.link.rms = c.f.rms;
      out.link.overlap = c.g.overlap;
      out.link.status = "accepted";
    } else if (!out.candidates.empty()) {
      out.link.status = "inconsistent";
    }
  }

  // 4. Pose graph over accepted links between reached scans; then once more from its poses.
  std::vector<size_t> graph_links;
  for (size_t k = 0; k < pairs.size(); ++k)
    if (outcome[k].chosen >= 0 && reached[pairs[k].first] && reached[pairs[k].second]) graph_links.push_back(k);
  PoseGraphOptions po;
  po.line_process_distance = o.line_process_distance;
  po.switch_off_weight = o.switch_off_weight;
  PoseGraphResult pg;
  for (int round = 0; round < 2; ++round) {
    std::vector<PoseGraphLink> links;
    for (size_t k : graph_links) {
      PoseGraphLink l;
      l.a = pairs[k].first;
      l.b = pairs[k].second;
      l.transform = outcome[k].link.transform;
      l.information = outcome[k].candidates[size_t(outcome[k].chosen)].f.information;
      links.push_back(l);
    }
    pg = optimize_pose_graph(pose, links, o.reference, po);
    pose = pg.poses;
    report_progress(progress, 0.85f + 0.05f * float(round + 1));
    if (round == 1) break;
    // Re-measure each kept link from the graph's poses (fine ICP only): closer starts, better pairs.
    tbb::parallel_for(size_t(0), graph_links.size(), [&](size_t q) {
      if (!pg.used[q]) return;
      const size_t k = graph_links[q];
      const int a = pairs[k].first, b = pairs[k].second;
      Eigen::Matrix4d T;
      if (refine(prep[a], prep[b], o, inverse_rigid(pose[a]) * pose[b], false, T)) {
        const PairFigures f = figures(prep[a], prep[b], T, o.overlap_distance);
        if (f.inliers >= 30) {
          outcome[k].link.transform = T;
          outcome[k].candidates[size_t(outcome[k].chosen)].T = T;
          outcome[k].candidates[size_t(outcome[k].chosen)].f = f;
        }
      }
    });
    report_progress(progress, 0.93f);
  }

  // 5. Which scans are joined to the reference through used links.
  RegistrationResult res;
  res.reference = o.reference;
  res.scans.resize(n);
  std::vector<std::vector<int>> adjacent(n);
  std::vector<bool> used(pairs.size(), false);
  std::vector<double> weight(pairs.size(), 0.0);
  for (size_t q = 0; q < graph_links.size(); ++q) {
    used[graph_links[q]] = pg.used[q];
    weight[graph_links[q]] = pg.weights[q];
    if (pg.used[q]) {
      adjacent[pairs[graph_links[q]].first].push_back(pairs[graph_links[q]].second);
      adjacent[pairs[graph_links[q]].second].push_back(pairs[graph_links[q]].first);
    }
  }
  std::vector<bool> joined(n, false);
  std::queue<int> todo;
  joined[o.reference] = true;
  todo.push(o.reference);
  while (!todo.empty()) {
    const int i = todo.front();
    todo.pop();
    for (int j : adjacent[i])
      if (!joined[j]) {
        joined[j] = true;
        todo.push(j);
      }
  }
  for (int i = 0; i < n; ++i) {
    res.scans[i].registered = joined[i];
    res.scans[i].matrix = joined[i] ? pose[i] : (guided ? pose[i] : Eigen::Matrix4d::Identity());
    res.scans[i].points = int(prep[i].fine.rows());
  }

  // 6. Figures at the final poses: per link, per scan.
  std::vector<double> sum_sq(n, 0.0);
  std::vector<int> used_count(n, 0);
  tbb::parallel_for(size_t(0), pairs.size(), [&](size_t k) {
    RegistrationLink& l = outcome[k].link;
    l.weight = weight[k];
    l.used = used[k] && joined[l.a] && joined[l.b];
    if (l.status == "accepted") {
      const bool in_graph = reached[l.a] && reached[l.b];
      l.status = l.used ? "used" : (in_graph ? "switched off" : "not joined to the reference");
    }
    if (joined[l.a] && joined[l.b] && (outcome[k].chosen >= 0 || l.overlap > 0)) {
      const Eigen::Matrix4d T = inverse_rigid(pose[l.a]) * pose[l.b];
      const PairFigures f = figures(prep[l.a], prep[l.b], T, o.overlap_distance);
      if (l.used) {
        l.rms = f.rms;
        l.inliers = f.inliers;
        l.overlap = link_overlap(prep[l.a], prep[l.b], T, o.overlap_distance, f);
      }
    }
  });
  for (size_t k = 0; k < pairs.size(); ++k) {
    const RegistrationLink& l = outcome[k].link;
    if (!l.used) continue;
    for (int e : {l.a, l.b}) {
      sum_sq[e] += l.rms * l.rms;
      ++used_count[e];
    }
  }
  tbb::parallel_for(0, n, [&](int i) {
    RegisteredScan& s = res.scans[i];
    if (used_count[i]) s.rms = std::sqrt(sum_sq[i] / used_count[i]);
    if (!joined[i] || !prep[i].usable) return;
    std::vector<bool> near(prep[i].sample.rows(), false);
    for (int j = 0; j < n; ++j) {
      if (j == i || !joined[j] || !prep[j].usable) continue;
      const RowMatX3f moved = transform_points(prep[i].sample, inverse_rigid(pose[j]) * pose[i]);
      const NearestResult nr = prep[j].fine_index->nearest(moved);
      for (Eigen::Index p = 0; p < moved.rows(); ++p)
        if (nr.distances(p) <= o.overlap_distance) near[p] = true;
    }
    s.overlap = near.empty() ? 0 : double(std::count(near.begin(), near.end(), true)) / double(near.size());
  });
  for (size_t k = 0; k < pairs.size(); ++k) res.links.push_back(outcome[k].link);
  report_progress(progress, 1.f);
  return res;
}

}  // namespace rq
