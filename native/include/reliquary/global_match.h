// Robust global alignment of two point sets from local descriptors, with no initial pose:
// correspondences by mutual nearest descriptor (Lowe's ratio orders them), then pruning by
// pairwise geometric consistency and maximal cliques of the consistency graph (the approach of
// TEASER, Yang, Shi & Carlone 2020, and of Bailey et al. 1999's "pairwise consistency"): rigid
// motions preserve distances, so true correspondences form a large clique, outliers almost never
// do. Deterministic (no sampling); survives far more than 95 % outliers.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "reliquary/point_index.h"
#include "reliquary/types.h"

namespace rq {

struct GlobalMatchOptions {
  float tolerance = 0.25f;          // length unit of the inputs: two correspondences are consistent
                                    // when their point distances in S and T differ by at most this;
                                    // an inlier lies this close to its partner after the transform
  int max_correspondences = 3000;   // mutual pairs kept, best descriptor ratio first
  int seeds = 300;                  // cliques are grown greedily from this many seeds (highest
                                    // consistency degree first)
  int min_clique = 4;               // smaller cliques give no hypothesis
  int hypotheses = 4;               // distinct transforms returned, most inliers first
  float distinct_angle_deg = 10.f;  // hypotheses differing by less than this rotation ...
  float distinct_shift = 0.5f;      // ... and this translation (length unit) count as one
};

struct MatchHypothesis {
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();  // S -> T: x_t = R x_s + t
  int inliers = 0;  // correspondences within tolerance after the transform
  int clique = 0;   // size of the consistent clique it came from
};

struct GlobalMatchResult {
  std::vector<MatchHypothesis> hypotheses;  // most inliers first; empty when nothing consistent
  int correspondences = 0;                  // mutual nearest-descriptor pairs considered
};

// Aligns S to T.
//   S   #S by 3 source keypoints;  FS  #S by D descriptors (e.g. fpfh.h, D = 33)
//   T   #T by 3 target keypoints;  FT  #T by D descriptors
// Throws std::invalid_argument for row counts that differ, descriptor widths that differ,
// non-finite values, tolerance <= 0. Fewer than min_clique points on a side: no hypotheses.
// Progress between stages; false cancels (rq::Cancelled).
GlobalMatchResult global_match(const Eigen::Ref<const RowMatX3f>& S, const Eigen::Ref<const RowMatXf>& FS,
                               const Eigen::Ref<const RowMatX3f>& T, const Eigen::Ref<const RowMatXf>& FT,
                               const GlobalMatchOptions& options = {}, const ProgressCallback& progress = {});

// The rigid motion (no scale) minimising sum |R a_i + t - b_i|^2 (Kabsch / Umeyama), in double.
//   A, B  #A by 3 paired points, #A >= 3
Eigen::Matrix4d rigid_fit(const Eigen::Ref<const RowMatX3d>& A, const Eigen::Ref<const RowMatX3d>& B);

}  // namespace rq
