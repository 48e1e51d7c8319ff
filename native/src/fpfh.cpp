// FPFH (Rusu et al. 2009): SPFH per point from its neighbours' Darboux-frame angles, then the
// distance-weighted sum of the neighbours' SPFH, as PCL and Open3D compute it.
#include "reliquary/fpfh.h"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace rq {

namespace {

// The three angles of the pair (p1, n1), (p2, n2); false when undefined.
bool pair_features(const Eigen::Vector3f& p1, const Eigen::Vector3f& n1, const Eigen::Vector3f& p2,
                   const Eigen::Vector3f& n2, float f[3]) {
  Eigen::Vector3f d = p2 - p1;
  const float len = d.norm();
  if (len == 0.f) return false;
  Eigen::Vector3f a = n1, b = n2;
  const float angle1 = n1.dot(d) / len, angle2 = n2.dot(d) / len;
  float f3;
  if (std::acos(std::min(1.f, std::abs(angle1))) > std::acos(std::min(1.f, std::abs(angle2)))) {
    a = n2;
    b = n1;
    d = -d;
    f3 = -angle2;
  } else {
    f3 = angle1;
  }
  Eigen::Vector3f v = d.cross(a);
  const float vn = v.norm();
  if (vn == 0.f) return false;
  v /= vn;
  const Eigen::Vector3f w = a.cross(v);
  f[0] = std::atan2(w.dot(b), a.dot(b));  // [-pi, pi]
  f[1] = v.dot(b);                        // [-1, 1]
  f[2] = f3;                              // [-1, 1]
  return true;
}

inline int bin(float value, float lo, float hi) {
  int b = int(std::floor(11.f * (value - lo) / (hi - lo)));
  return std::max(0, std::min(10, b));
}

}  // namespace

RowMatXf compute_fpfh(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const RowMatX3f>& N,
                      const FpfhOptions& o, const ProgressCallback& progress) {
  if (N.rows() != P.rows())
    throw std::invalid_argument("compute_fpfh: expected normals (" + std::to_string(P.rows()) +
                                ", 3), got (" + std::to_string(N.rows()) + ", 3)");
  if (P.rows() == 0) return RowMatXf(0, kFpfhBins);
  PointIndex index(P);
  return compute_fpfh(P, N, index, o, progress);
}

RowMatXf compute_fpfh(const Eigen::Ref<const RowMatX3f>& P, const Eigen::Ref<const RowMatX3f>& N,
                      const PointIndex& index, const FpfhOptions& o, const ProgressCallback& progress) {
  if (N.rows() != P.rows())
    throw std::invalid_argument("compute_fpfh: expected normals (" + std::to_string(P.rows()) +
                                ", 3), got (" + std::to_string(N.rows()) + ", 3)");
  if (index.size() != P.rows())
    throw std::invalid_argument("compute_fpfh: the index holds " + std::to_string(index.size()) +
                                " points, expected " + std::to_string(P.rows()));
  if (!(o.radius > 0.f) || !std::isfinite(o.radius))
    throw std::invalid_argument("compute_fpfh: radius must be > 0, got " + std::to_string(o.radius));
  if (o.max_neighbours < 1)
    throw std::invalid_argument("compute_fpfh: max_neighbours must be >= 1, got " + std::to_string(o.max_neighbours));
  const Eigen::Index n = P.rows();
  RowMatXf spfh = RowMatXf::Zero(n, kFpfhBins);
  RowMatXf out = RowMatXf::Zero(n, kFpfhBins);
  if (n == 0) return out;
  // Neighbour lists are kept (at most max_neighbours each) for the second pass.
  const int kmax = std::min<int>(o.max_neighbours + 1, int(n));
  std::vector<int32_t> nb_index(size_t(n) * kmax, -1);
  std::vector<float> nb_dist(size_t(n) * kmax, 0.f);
  std::vector<int32_t> nb_count(n, 0);
  const Eigen::Index batch = std::max<Eigen::Index>(1 << 14, n / 32);
  for (int pass = 0; pass < 2; ++pass) {
    for (Eigen::Index start = 0; start < n; start += batch) {
      const Eigen::Index end = std::min(n, start + batch);
      tbb::parallel_for(tbb::blocked_range<Eigen::Index>(start, end, 128), [&](const auto& r) {
        std::vector<int32_t> idx(kmax);
        std::vector<float> dist(kmax);
        for (Eigen::Index i = r.begin(); i < r.end(); ++i) {
          int32_t* li = &nb_index[size_t(i) * kmax];
          float* ld = &nb_dist[size_t(i) * kmax];
          if (pass == 0) {
            const Eigen::Vector3f p = P.row(i).transpose();
            const int got = index.knn(p, kmax, idx.data(), dist.data());
            int c = 0;
            for (int j = 0; j < got; ++j) {
              if (dist[j] > o.radius) break;
              if (idx[j] == i) continue;
              li[c] = idx[j];
              ld[c] = dist[j];
              ++c;
            }
            nb_count[i] = c;
            const Eigen::Vector3f ni = N.row(i).transpose();
            if (ni.squaredNorm() == 0.f || c == 0) continue;
            const float increment = 100.f / float(c);
            for (int j = 0; j < c; ++j) {
              const Eigen::Vector3f nj = N.row(li[j]).transpose();
              float f[3];
              if (nj.squaredNorm() == 0.f || !pair_features(p, ni, P.row(li[j]).transpose(), nj, f)) continue;
              spfh(i, bin(f[0], -float(M_PI), float(M_PI))) += increment;
              spfh(i, 11 + bin(f[1], -1.f, 1.f)) += increment;
              spfh(i, 22 + bin(f[2], -1.f, 1.f)) += increment;
            }
          } else {
            float sum[3] = {0, 0, 0};
            for (int j = 0; j < nb_count[i]; ++j) {
              if (ld[j] == 0.f) continue;
              const float w = 1.f / ld[j];
              for (int b = 0; b < kFpfhBins; ++b) {
                const float v = spfh(li[j], b) * w;
                sum[b / 11] += v;
                out(i, b) += v;
              }
            }
            for (int b = 0; b < kFpfhBins; ++b) {
              if (sum[b / 11] > 0.f) out(i, b) *= 100.f / sum[b / 11];
              out(i, b) += spfh(i, b);
            }
          }
        }
      });
      report_progress(progress, 0.5f * float(pass) + 0.5f * float(end) / float(n));
    }
  }
  return out;
}

}  // namespace rq
