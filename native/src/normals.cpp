#include "reliquary/normals.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>

#include "detail/timed_batches.h"

namespace rq {

namespace {

// Unit normal of a neighbourhood (smallest-eigenvalue eigenvector of its covariance), or zero.
template <class GetPoint>
Eigen::Vector3f pca_normal(int count, GetPoint&& point) {
  if (count < 3) return Eigen::Vector3f::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int j = 0; j < count; ++j) mean += point(j).template cast<double>();
  mean /= count;
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (int j = 0; j < count; ++j) {
    const Eigen::Vector3d d = point(j).template cast<double>() - mean;
    c.noalias() += d * d.transpose();
  }
  if (!(c.trace() > 0.0)) return Eigen::Vector3f::Zero();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(c);
  Eigen::Vector3d n = es.eigenvectors().col(0);
  const double len = n.norm();
  if (!(len > 0.0) || !std::isfinite(len)) return Eigen::Vector3f::Zero();
  return (n / len).cast<float>();
}

NormalOrientation resolve(const NormalOptions& o, bool have_stations) {
  switch (o.orientation) {
    case NormalOrientation::automatic:
      return have_stations ? NormalOrientation::stations
                           : (o.toward ? NormalOrientation::toward : NormalOrientation::mst);
    case NormalOrientation::stations:
      if (!have_stations)
        throw std::invalid_argument("orientation 'stations' needs station (per point) and station_positions");
      return NormalOrientation::stations;
    case NormalOrientation::toward:
      if (!o.toward) throw std::invalid_argument("orientation 'toward' needs a toward point");
      return NormalOrientation::toward;
    default:
      return o.orientation;
  }
}

void check_stations(Eigen::Index n, const Eigen::Ref<const VecXi>& station, const Eigen::Ref<const RowMatX3f>& S) {
  if (station.size() != n)
    throw std::invalid_argument("station: expected one index per point (" + std::to_string(n) + "), got " +
                                std::to_string(station.size()));
  require_finite_rows(S, "station_positions");
  for (Eigen::Index i = 0; i < n; ++i)
    if (station[i] < 0 || station[i] >= S.rows())
      throw std::invalid_argument("station: point " + std::to_string(i) + " names station " +
                                  std::to_string(station[i]) + " but there are " + std::to_string(S.rows()) +
                                  " station positions");
}

// Prim over a graph of n vertices (g neighbours each, adj row-major n by g); normals at
// nrm + i * stride; z(i) the height used for seeds. Returns the number of components.
template <class Height>
int orient_mst_core(float* nrm, Eigen::Index stride, Height&& z, const int32_t* adj, Eigen::Index n, int g,
                    const ProgressCallback& progress);

RowMatX3f estimate(const Eigen::Ref<const RowMatX3f>& P, const NormalOptions& o, bool have_stations,
                   const Eigen::Ref<const VecXi>* station, const Eigen::Ref<const RowMatX3f>* S,
                   const ProgressCallback& progress) {
  require_finite_rows(P, "positions");
  const Eigen::Index n = P.rows();
  if (o.k < 0) throw std::invalid_argument("k: expected >= 0, got " + std::to_string(o.k));
  if (!(o.radius >= 0.f) || !std::isfinite(o.radius))
    throw std::invalid_argument("radius: expected a finite value >= 0, got " + std::to_string(o.radius));
  if (o.radius == 0.f && o.k < 3) throw std::invalid_argument("k: PCA normals need k >= 3 (or a radius), got " + std::to_string(o.k));
  if (o.graph_k < 0) throw std::invalid_argument("graph_k: expected >= 0, got " + std::to_string(o.graph_k));
  const NormalOrientation orientation = resolve(o, have_stations);
  if (orientation == NormalOrientation::stations) check_stations(n, *station, *S);
  if (o.toward && !o.toward->allFinite()) throw std::invalid_argument("toward: not finite");
  if (n == 0) return RowMatX3f(0, 3);
  if (n < 3) throw std::invalid_argument("positions: normals need at least 3 points, got " + std::to_string(n));

  const bool mst = orientation == NormalOrientation::mst;
  const int k = int(std::min<Eigen::Index>(o.k, n));
  const int gk = mst ? int(std::min<Eigen::Index>(o.graph_k ? o.graph_k : (o.k ? o.k : 16), n)) : 0;
  // With a kNN neighbourhood the graph comes from the same query.
  const int kq = o.radius > 0.f ? gk : std::max(k, gk);
  const float pca_share = mst ? 0.6f : 1.f;

  auto index_owner = std::make_unique<PointIndex>(P);
  const PointIndex& index = *index_owner;
  const std::vector<int32_t> order = index.order();
  // The mst runs in the index's (Morton) order: the graph's neighbours then sit close in memory,
  // which makes Prim's random accesses mostly cache hits. Normals go to slot j = point order[j].
  std::vector<int32_t> rank;
  if (mst) {
    rank.resize(n);
    tbb::parallel_for(Eigen::Index(0), n, [&](Eigen::Index j) { rank[order[j]] = int32_t(j); });
  }
  RowMatX3f N(n, 3);
  RowMatXi graph(mst ? n : 0, mst ? gk : 0);
  detail::TimedBatches batches(n);  // ~0.1 s each: cancel lands whatever k costs
  for (Eigen::Index start = 0, end; start < n; start = end) {
    end = batches.next(start);
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(start, end, 1), [&](const auto& r) {
      std::vector<int32_t> idx(std::max(kq, 1));
      std::vector<float> dist(std::max(kq, 1));
      for (Eigen::Index j = r.begin(); j < r.end(); ++j) {
        const Eigen::Index i = order[j];  // the index's memory order: cache-friendly
        const Eigen::Index row = mst ? j : i;
        const Eigen::Vector3f p = P.row(i).transpose();
        if (kq > 0) index.knn(p, kq, idx.data(), dist.data());
        if (mst)
          for (int c = 0; c < gk; ++c) graph(j, c) = rank[idx[c]];
        if (o.radius > 0.f) {
          Neighbours nb = index.radius_search(p, o.radius);
          const int count = o.k > 0 ? std::min<int>(o.k, int(nb.indices.size())) : int(nb.indices.size());
          N.row(row) = pca_normal(count, [&](int c) { return P.row(nb.indices[c]).transpose(); }).transpose();
        } else {
          N.row(row) = pca_normal(k, [&](int c) { return P.row(idx[c]).transpose(); }).transpose();
        }
      }
    });
    report_progress(progress, pca_share * float(end) / float(n));
  }
  std::vector<int32_t>().swap(rank);
  index_owner.reset();  // the orientation needs no index: free it before the mst's arrays

  switch (orientation) {
    case NormalOrientation::stations: orient_normals_toward_stations(P, N, *station, *S); break;
    case NormalOrientation::toward: orient_normals_toward_point(P, N, *o.toward); break;
    case NormalOrientation::mst: {
      ProgressCallback sub;
      if (progress) sub = [&](float f) { return progress(pca_share + (1.f - pca_share) * f); };
      orient_mst_core(N.data(), 3, [&](Eigen::Index j) { return P(order[j], 2); }, graph.data(), n, gk, sub);
      graph.resize(0, 0);
      RowMatX3f by_point(n, 3);
      tbb::parallel_for(Eigen::Index(0), n, [&](Eigen::Index j) { by_point.row(order[j]) = N.row(j); });
      N = std::move(by_point);
      break;
    }
    default: break;
  }
  report_progress(progress, 1.f);
  return N;
}

// An indexed binary min-heap of vertices keyed by float (Prim's frontier).
class VertexHeap {
 public:
  explicit VertexHeap(std::vector<float>& key, std::vector<int32_t>& slot) : key_(key), slot_(slot) {}
  bool empty() const { return heap_.empty(); }
  void push(int32_t v) {
    slot_[v] = int32_t(heap_.size());
    heap_.push_back(v);
    up(slot_[v]);
  }
  void decreased(int32_t v) { up(slot_[v]); }
  int32_t pop() {
    const int32_t top = heap_[0];
    const int32_t last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_[0] = last;
      slot_[last] = 0;
      down(0);
    }
    return top;
  }

 private:
  bool less(int32_t a, int32_t b) const { return key_[a] < key_[b] || (key_[a] == key_[b] && a < b); }
  void up(int32_t i) {
    const int32_t v = heap_[i];
    while (i > 0) {
      const int32_t parent = (i - 1) / 2;
      if (!less(v, heap_[parent])) break;
      heap_[i] = heap_[parent];
      slot_[heap_[i]] = i;
      i = parent;
    }
    heap_[i] = v;
    slot_[v] = i;
  }
  void down(int32_t i) {
    const int32_t n = int32_t(heap_.size());
    const int32_t v = heap_[i];
    while (true) {
      int32_t c = 2 * i + 1;
      if (c >= n) break;
      if (c + 1 < n && less(heap_[c + 1], heap_[c])) ++c;
      if (!less(heap_[c], v)) break;
      heap_[i] = heap_[c];
      slot_[heap_[i]] = i;
      i = c;
    }
    heap_[i] = v;
    slot_[v] = i;
  }
  std::vector<float>& key_;
  std::vector<int32_t>& slot_;
  std::vector<int32_t> heap_;
};

}  // namespace

RowMatX3f estimate_normals(const Eigen::Ref<const RowMatX3f>& P, const NormalOptions& options,
                           const ProgressCallback& progress) {
  return estimate(P, options, false, nullptr, nullptr, progress);
}

RowMatX3f estimate_normals(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const VecXi>& station,
                           const Eigen::Ref<const RowMatX3f>& station_positions, const NormalOptions& options,
                           const ProgressCallback& progress) {
  return estimate(P, options, true, &station, &station_positions, progress);
}

void orient_normals_toward_stations(const Eigen::Ref<const RowMatX3f>& P, Eigen::Ref<RowMatX3f> N,
                                    const Eigen::Ref<const VecXi>& station, const Eigen::Ref<const RowMatX3f>& S) {
  if (N.rows() != P.rows())
    throw std::invalid_argument("normals: expected " + std::to_string(P.rows()) + " rows, got " + std::to_string(N.rows()));
  check_stations(P.rows(), station, S);
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, P.rows(), 1 << 14), [&](const auto& r) {
    for (Eigen::Index i = r.begin(); i < r.end(); ++i)
      if (N.row(i).dot(S.row(station[i]) - P.row(i)) < 0.f) N.row(i) = -N.row(i);
  });
}

void orient_normals_toward_point(const Eigen::Ref<const RowMatX3f>& P, Eigen::Ref<RowMatX3f> N, const Eigen::Vector3f& t) {
  if (N.rows() != P.rows())
    throw std::invalid_argument("normals: expected " + std::to_string(P.rows()) + " rows, got " + std::to_string(N.rows()));
  if (!t.allFinite()) throw std::invalid_argument("toward: not finite");
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, P.rows(), 1 << 14), [&](const auto& r) {
    for (Eigen::Index i = r.begin(); i < r.end(); ++i)
      if (N.row(i).dot(t.transpose() - P.row(i)) < 0.f) N.row(i) = -N.row(i);
  });
}

int orient_normals_mst(const Eigen::Ref<const RowMatX3f>& P, Eigen::Ref<RowMatX3f> N,
                       const Eigen::Ref<const RowMatXi>& graph, const ProgressCallback& progress) {
  const Eigen::Index n = P.rows();
  const int g = int(graph.cols());
  if (N.rows() != n) throw std::invalid_argument("normals: expected " + std::to_string(n) + " rows, got " + std::to_string(N.rows()));
  if (graph.rows() != n)
    throw std::invalid_argument("graph: expected " + std::to_string(n) + " rows, got " + std::to_string(graph.rows()));
  if (n == 0) return 0;
  const int32_t* adj = graph.data();
  const std::size_t edges = std::size_t(n) * g;
  for (std::size_t e = 0; e < edges; ++e)
    if (adj[e] < 0 || adj[e] >= n)
      throw std::invalid_argument("graph: entry " + std::to_string(e / g) + "," + std::to_string(e % g) + " is " +
                                  std::to_string(adj[e]) + ", not a point index");

  return orient_mst_core(N.data(), N.outerStride(), [&](Eigen::Index i) { return P(i, 2); }, adj, n, g, progress);
}

namespace {

template <class Height>
int orient_mst_core(float* nrm, Eigen::Index stride, Height&& z, const int32_t* adj, Eigen::Index n, int g,
                    const ProgressCallback& progress) {
  const std::size_t edges = std::size_t(n) * g;
  auto normal = [&](int32_t i) { return Eigen::Map<Eigen::Vector3f>(nrm + i * stride); };
  // Reverse edges in CSR form, so that Prim sees the kNN graph as undirected.
  std::vector<int64_t> start(n + 1, 0);
  for (std::size_t e = 0; e < edges; ++e) ++start[adj[e] + 1];
  for (Eigen::Index i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<int32_t> reverse(edges);
  {
    std::vector<int64_t> cursor(start.begin(), start.end() - 1);
    for (Eigen::Index u = 0; u < n; ++u)
      for (int c = 0; c < g; ++c) reverse[cursor[adj[u * g + c]]++] = int32_t(u);
  }
  report_progress(progress, 0.1f);

  // Seeds: the highest unvisited point starts each component.
  std::vector<int32_t> by_height(n);
  std::iota(by_height.begin(), by_height.end(), 0);
  tbb::parallel_sort(by_height.begin(), by_height.end(), [&](int32_t a, int32_t b) {
    return z(a) > z(b) || (z(a) == z(b) && a < b);
  });
  report_progress(progress, 0.2f);

  constexpr int32_t kUnseen = -1, kDone = -2;
  std::vector<float> key(n, std::numeric_limits<float>::infinity());
  std::vector<int32_t> slot(n, kUnseen), parent(n, -1);
  VertexHeap heap(key, slot);
  int components = 0;
  Eigen::Index popped = 0;
  const Eigen::Index report_every = std::max<Eigen::Index>(1 << 18, n / 50);
  auto relax = [&](int32_t u, int32_t v) {
    if (v == u || slot[v] == kDone) return;
    const float w = 1.f - std::abs(normal(u).dot(normal(v)));
    if (w < key[v]) {
      key[v] = w;
      parent[v] = u;
      if (slot[v] == kUnseen) heap.push(v);
      else heap.decreased(v);
    }
  };
  for (const int32_t seed : by_height) {
    if (slot[seed] == kDone) continue;
    ++components;
    if (normal(seed)[2] < 0.f) normal(seed) = -normal(seed);
    key[seed] = 0.f;
    heap.push(seed);
    while (!heap.empty()) {
      const int32_t u = heap.pop();
      slot[u] = kDone;
      if (parent[u] >= 0 && normal(u).dot(normal(parent[u])) < 0.f) normal(u) = -normal(u);
      for (int c = 0; c < g; ++c) relax(u, adj[std::size_t(u) * g + c]);
      for (int64_t e = start[u]; e < start[u + 1]; ++e) relax(u, reverse[e]);
      if (++popped % report_every == 0) report_progress(progress, 0.2f + 0.8f * float(popped) / float(n));
    }
  }
  report_progress(progress, 1.f);
  return components;
}

}  // namespace

}  // namespace rq
