// Target-less multi-station registration: scanner stations in, one frame out, no initial poses.
//
// The paper's 17 stations were registered in ReCap before anything else (section 3.1); this does
// it from the scans alone. Per scan: voxel downsampling at two scales, PCA normals (normals.h),
// FPFH descriptors (fpfh.h, Rusu et al. 2009) and a range image of what the scanner saw (its free
// space). Per pair of scans: a robust global match (global_match.h: mutual nearest descriptors,
// geometric-consistency cliques as in TEASER, Yang et al. 2020); several hypotheses refined by
// trimmed point-to-plane ICP (icp.h) and kept side by side, each scored by its tight overlap minus
// the points it puts where the other scanner saw through (free space). A hypothesis with more than
// max_free_space of its points in free space is refused, as is a fit that leaves a motion
// unconstrained (planar scenes). Then the scans are joined into groups, the most decisive join
// first: a join is hypothesised by every candidate of every pair between the two groups and scored
// by EVERY pair across them (free space refused there too), so a symmetric twin that one pair
// cannot tell from the truth is outvoted or refused by the pairs it contradicts, and a join whose
// best two hypotheses score about the same (a symmetric room) is not made. Last, a pose graph over
// every pair the joined poses agree with, optimised jointly on SE(3) with a line process
// (pose_graph.h, Choi et al. 2015): loop closures spread the error, wrong links are switched off.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reliquary/types.h"

namespace rq {

struct RegistrationOptions {
  // Scales (metres for scanner data; any length unit works if all are given in it).
  float fine_voxel = 0.02f;       // cloud for the final ICP and the reported figures
  float feature_voxel = 0.1f;     // cloud for normals, descriptors and the coarse ICP
  float normal_radius = 0.25f;    // PCA neighbourhood of the feature cloud's normals
  float feature_radius = 0.5f;    // FPFH support
  float keypoint_voxel = 0.2f;    // descriptors are matched at one point per such voxel
  int max_keypoints = 5000;       // per scan (a seeded subset when more)
  float match_tolerance = 0.25f;  // global match: consistency and inlier distance
  int early_coarse_points = 2000; // the first coarse ICP round's source (of the 5000-point coarse
                                  // sample of the feature cloud; the second round uses all)
  int hypotheses = 8;             // global-match hypotheses through the coarse ICP per pair
  int fine_hypotheses = 3;        // the best of them (coarse agreement) through the fine ICP; all
                                  // that pass are kept as the pair's candidates
  float hopeless_overlap = 0.05f; // a coarse hypothesis whose coarse agreement (share of the
                                  // coarse sample within feature_voxel, free space counted
                                  // against it) is below this is not refined; a pair whose best is
                                  // below it gets no fine ICP ("no overlap"); 0 = refine all
  float fine_ratio = 0.25f;       // ... nor one scoring below this share of the pair's best (a
                                  // twin of the truth can score more than the truth here: 2.3x in
                                  // test_register_symmetric's twin room, where 0.5 lost the truth);
                                  // 0 = off
  int fine_points = 20000;        // ICP source points sampled from the fine cloud per pair
  int early_fine_points = 5000;   // of them, the first two fine ICP rounds' source (the last,
                                  // which sets the result, runs on all fine_points)
  float overlap_distance = 0.05f; // a fine point with a partner this close overlaps
  float plane_distance = 0.01f;   // the last fine ICP rounds (and the pose graph's information)
                                  // keep only pairs this close along the target normal: a pair
                                  // within overlap_distance but farther off the plane is a point
                                  // the other scanner did not see (the far side of a board, a
                                  // cranium's back); kept, such pairs bias every link toward its
                                  // other station, a drift of mm along a long room
  // Acceptance of a pair (a link):
  float min_overlap = 0.1f;       // overlap (fraction of the smaller fine sample) needed
  float ambiguity_ratio = 0.9f;   // a join of groups is made only when its second-best distinct
                                  // hypothesis scores below this share of the best (symmetry)
  float min_constraint = 0.002f;  // smallest / largest eigenvalue of the refined point-to-plane
                                  // information (rotation scaled by the extent) needed; below
                                  // it a motion is unconstrained (planar / corridor), rejected
  float max_free_space = 0.005f;  // a hypothesis putting more than this share of the scans' points
                                  // where the other scanner saw through (free space) is dropped:
                                  // right alignments measure about 0.05 %, symmetric twins 1-10 %;
                                  // 1 = no hard limit
  float free_space_weight = 4.f;  // in every score a point in free space counts this many
                                  // overlapping points against the hypothesis; 0 = no check
  int check_points = 4000;        // per scan, sampled from the fine cloud: hypothesis scores
  float free_space_cell_deg = 0.5f;  // direction cells of that check (coarser for a sparse scan:
                                     // about 8 returns per cell); without a scanner position the
                                     // scan's centroid stands in for it
  // Pose graph (pose_graph.h):
  double line_process_distance = 0.03;  // residual displacement at which a link starts to lose weight
  double switch_off_weight = 0.25;
  int reference = 0;              // scan whose frame is the output frame
  uint64_t seed = 1;              // sampling; the result is the same for a seed and any thread count
};

// One scan's result. matrix maps the scan's coordinates into the reference scan's.
struct RegisteredScan {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  bool registered = false;  // joined to the reference through used links
  double rms = 0;           // point-to-plane RMS over the scan's used links, at the final poses
  double overlap = 0;       // fraction of its fine sample within overlap_distance of another registered scan
  int points = 0;           // fine-cloud points (after downsampling)
};

// One link between scans a < b that was tried.
struct RegistrationLink {
  int a = 0, b = 0;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();  // b -> a, as measured by the pair
  double rms = 0;       // point-to-plane RMS of the pairs within overlap_distance (final poses when used)
  double overlap = 0;   // overlapping fraction of the smaller fine sample
  int inliers = 0;      // fine pairs within overlap_distance
  bool used = false;    // accepted and kept by the pose graph
  double weight = 0;    // line-process weight (0 when never in the graph)
  std::string status;   // "used", "switched off", "inconsistent" (the joined poses agree with
                        // none of its hypotheses), "ambiguous", "not joined to the reference",
                        // "unconstrained", "low overlap", "no overlap" (every hypothesis
                        // hopeless after the coarse ICP: no fine ICP), "free-space conflict", "no match",
                        // "too few points"
};

struct RegistrationResult {
  std::vector<RegisteredScan> scans;   // input order
  std::vector<RegistrationLink> links; // (a, b) in lexicographic order
  int reference = 0;
};

// Registers scans into the frame of scan `options.reference`.
//   scans       #scans point sets, each #P_i by 3 in its own coordinates
//   viewpoints  #scans by 3 scanner positions in each scan's coordinates (normals are oriented
//               toward them; descriptors need a consistent side), or 0 rows: each scan's centroid;
//               a non-finite row: that scan's centroid
//   initial     empty, or #scans 4 by 4 starting poses (scan -> common frame): then no global
//               match, pairs that overlap at these poses are only refined
// Throws std::invalid_argument for fewer than 2 scans, an empty scan (names its index), non-finite
// points, a reference outside the scans, viewpoints/initial of the wrong size, bad options.
// Runs in parallel (TBB); progress on the calling thread, cancel within about a pair's work.
RegistrationResult register_scans(const std::vector<Eigen::Ref<const RowMatX3f>>& scans,
                                  const Eigen::Ref<const RowMatX3f>& viewpoints,
                                  const std::vector<Eigen::Matrix4d>& initial,
                                  const RegistrationOptions& options = {},
                                  const ProgressCallback& progress = {});

}  // namespace rq
