// Poisson-disk subsampling of a point cloud (paper 3.3, [CCS12]): a subset of the input points
// in which no two samples are closer than a radius r (exact: squared distances compared in
// double), and which is maximal: every input point lies within r of a sample.
//
// Algorithm (dart throwing over the input points, as MeshLab's point-cloud Poisson pruning):
// points are bucketed in a grid of cell r (parallel radix sort by cell key); the grid is cut in
// tiles of 8^3 cells, visited in a seeded random order; inside a tile, cells are visited in
// rounds, each round in a fresh random order, and in each round a cell takes its next candidate
// (each cell's points are shuffled too) that no sample has removed, accepts it and removes
// every point closer than r in the 27 neighbouring cells. One candidate per cell per round,
// rather than filling a cell at once, spreads the acceptance order like global dart throwing;
// tiles keep the work in cache (about 1.6x faster than a global random order, with the order
// only correlated at tile seams). Every point ends accepted or removed by a sample closer than
// r, hence maximal; an accepted point was never closer than r to an earlier sample, hence the
// minimum distance. Deterministic for a seed (own splitmix64 generator, no thread-dependent
// order). The sampling loop itself is sequential; bucketing and sorting are parallel.
//
// Target count: radius search, not weighted sample elimination (Yuksel 2015). WSE returns
// exactly the asked count, but what it returns is a greedy elimination by weights, with no
// guaranteed minimum distance and no coverage guarantee, and it needs neighbour lists within
// 2·r_max of every point in a heap (memory-heavy at 60 M points). A radius search (as MeshLab
// does) keeps both guarantees — the result is the Poisson-disk set of the radius it found —
// at the cost of a count within a tolerance rather than exact. The search is a safeguarded
// secant in log r / log count (count ~ r^-2 on surfaces) inside a bisection bracket; each
// step is one full sampling pass (a few per search).
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "reliquary/types.h"

namespace rq {

struct PoissonDiskOptions {
  double radius = 0;        // metres; > 0 samples by radius
  int64_t target_count = 0; // > 0 searches a radius giving about this many samples (not both)
  uint64_t seed = 0;
  double count_tolerance = 0.01;  // target count: stop when |count - target| <= tol · target
  int max_iterations = 40;        // target count: sampling passes at most (the closest wins)
};

struct PoissonDiskResult {
  std::vector<int64_t> indices;  // ascending indices into P
  double radius = 0;             // the radius used (found, for a target count)
  int iterations = 1;            // sampling passes run
};

// Poisson-disk subsample.
//   P  #P by 3 positions
// Exactly one of radius / target_count. target_count == #P returns every point (radius 0).
// Throws std::invalid_argument for an empty cloud, non-finite positions, radius <= 0 or
// so small that the grid overflows, target_count <= 0 or > #P, both or neither given; Cancelled.
PoissonDiskResult poisson_disk_sample(const Eigen::Ref<const RowMatX3f>& P,
                                      const PoissonDiskOptions& options,
    const ProgressCallback& progress = {});

}  // namespace rq
