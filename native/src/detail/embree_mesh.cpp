// Embree-backed MeshIndex: BVH build, closest-point queries (rtcPointQuery) and ray casts.
#include "detail/embree_mesh.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <mutex>
#include <string>

#include "reliquary/mesh_index.h"

namespace rq {
namespace detail {

RTCDevice embree_device() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    if (!d) throw std::runtime_error("Embree: cannot create a device");
    return d;
  }();
  return device;
}

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                          Eigen::Vector3d& bary) {
  // Ericson, Real-Time Collision Detection, 5.1.5: Voronoi regions of the vertices and edges.
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) { bary = {1, 0, 0}; return a; }
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) { bary = {0, 1, 0}; return b; }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0 && d1 - d3 > 0) {
    const double v = d1 / (d1 - d3);
    bary = {1 - v, v, 0};
    return a + v * ab;
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) { bary = {0, 0, 1}; return c; }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0 && d2 - d6 > 0) {
    const double w = d2 / (d2 - d6);
    bary = {1 - w, 0, w};
    return a + w * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0 && (d4 - d3) + (d5 - d6) > 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    bary = {0, 1 - w, w};
    return b + w * (c - b);
  }
  const double sum = va + vb + vc;
  if (!(std::abs(sum) > 0) || !std::isfinite(sum)) {
    // Degenerate (collinear) triangle: the best of its three edges.
    Eigen::Vector3d best = a;
    bary = {1, 0, 0};
    double best_d = (p - a).squaredNorm();
    const Eigen::Vector3d* P[3] = {&a, &b, &c};
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector3d& s = *P[e];
      const Eigen::Vector3d& t = *P[(e + 1) % 3];
      const Eigen::Vector3d st = t - s;
      const double len2 = st.squaredNorm();
      const double u = len2 > 0 ? std::clamp((p - s).dot(st) / len2, 0.0, 1.0) : 0.0;
      const Eigen::Vector3d q = s + u * st;
      const double d = (p - q).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = q;
        bary.setZero();
        bary[e] = 1 - u;
        bary[(e + 1) % 3] = u;
      }
    }
    return best;
  }
  const double denom = 1.0 / sum;
  const double v = vb * denom, w = vc * denom;
  bary = {1 - v - w, v, w};
  return a + ab * v + ac * w;
}

EmbreeMesh::EmbreeMesh(const float* V, size_t nv, const int32_t* F, size_t nf) : nv_(nv), nf_(nf) {
  vertices_.assign(V, V + 3 * nv);
  vertices_.push_back(0.f);
  indices_.resize(3 * nf);
  for (size_t i = 0; i < 3 * nf; ++i) indices_[i] = uint32_t(F[i]);
  RTCDevice device = embree_device();
  scene_ = rtcNewScene(device);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  if (nf > 0) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vertices_.data(), 0,
                               3 * sizeof(float), nv);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, indices_.data(), 0,
                               3 * sizeof(uint32_t), nf);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene_);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE)
    throw std::runtime_error("Embree: building the BVH failed (out of memory?)");
  packets16_ = rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_RAY_STREAM_SUPPORTED) != 0;  // packets compiled in
}

EmbreeMesh::~EmbreeMesh() {
  if (scene_) rtcReleaseScene(scene_);
}

namespace {

struct QueryState {
  const EmbreeMesh* mesh;
  Eigen::Vector3d query;
  double best_d2;
  int32_t triangle = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d bary = Eigen::Vector3d::Zero();
};

bool closest_point_callback(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<QueryState*>(args->userPtr);
  const uint32_t* t = s->mesh->triangle(args->primID);
  Eigen::Vector3d bary;
  const Eigen::Vector3d q = closest_point_on_triangle(s->query, s->mesh->vertex(t[0]),
                                                      s->mesh->vertex(t[1]), s->mesh->vertex(t[2]), bary);
  const double d2 = (q - s->query).squaredNorm();
  if (d2 < s->best_d2 || (d2 == s->best_d2 && int32_t(args->primID) < s->triangle)) {
    s->best_d2 = d2;
    s->triangle = int32_t(args->primID);
    s->point = q;
    s->bary = bary;
    // Shrink the search sphere (float, rounded up so equal-distance ties are still visited).
    args->query->radius = std::nextafter(float(std::sqrt(d2)), std::numeric_limits<float>::infinity());
    return true;
  }
  return false;
}

}  // namespace
}  // namespace detail

using detail::EmbreeMesh;

namespace {

bool finite3(const Eigen::Vector3f& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

// Runs body(begin, end) over [0, n) in blocks; progress between blocks on the calling thread.
template <class Body>
void run_blocks(Eigen::Index n, bool parallel, const ProgressCallback& progress, Body&& body) {
  const Eigen::Index block = progress ? std::max<Eigen::Index>(1 << 14, n / 100) : n;
  for (Eigen::Index b0 = 0; b0 < n; b0 += block) {
    const Eigen::Index b1 = std::min(n, b0 + block);
    if (parallel)
      tbb::parallel_for(tbb::blocked_range<Eigen::Index>(b0, b1, 256),
                        [&](const tbb::blocked_range<Eigen::Index>& r) { body(r.begin(), r.end()); });
    else
      body(b0, b1);
    report_progress(progress, float(b1) / float(n));
  }
}

}  // namespace

MeshIndex::MeshIndex(const Eigen::Ref<const RowMatX3f>& V, const Eigen::Ref<const RowMatX3i>& F) {
  if (!V.allFinite()) throw std::invalid_argument("MeshIndex: vertices must be finite (found NaN or inf)");
  const Eigen::Index nv = V.rows();
  for (Eigen::Index i = 0; i < F.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      if (F(i, k) < 0 || F(i, k) >= nv)
        throw std::invalid_argument("MeshIndex: face " + std::to_string(i) + " refers to vertex " +
                                    std::to_string(F(i, k)) + ", expected an index in [0, " +
                                    std::to_string(nv) + ")");
  // Ref rows may be strided; copy through plain matrices.
  RowMatX3f Vc = V;
  RowMatX3i Fc = F;
  impl_ = std::make_unique<EmbreeMesh>(Vc.data(), size_t(nv), Fc.data(), size_t(Fc.rows()));
}

MeshIndex::~MeshIndex() = default;
MeshIndex::MeshIndex(MeshIndex&&) noexcept = default;
MeshIndex& MeshIndex::operator=(MeshIndex&&) noexcept = default;

Eigen::Index MeshIndex::num_vertices() const { return Eigen::Index(impl_->num_vertices()); }
Eigen::Index MeshIndex::num_triangles() const { return Eigen::Index(impl_->num_triangles()); }

MeshIndex::Closest MeshIndex::closest_point(const Eigen::Vector3f& q, float max_distance) const {
  Closest out;
  if (!finite3(q) || impl_->num_triangles() == 0 || !(max_distance >= 0)) return out;
  detail::QueryState s{impl_.get(), q.cast<double>(), double(max_distance) * double(max_distance)};
  if (std::isinf(max_distance)) s.best_d2 = std::numeric_limits<double>::infinity();
  RTCPointQuery query;
  query.x = q.x();
  query.y = q.y();
  query.z = q.z();
  query.radius = max_distance;
  query.time = 0.f;
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(impl_->scene(), &query, &context, detail::closest_point_callback, &s);
  if (s.triangle < 0) return out;
  out.point = s.point.cast<float>();
  out.distance = float(std::sqrt(s.best_d2));
  out.triangle = s.triangle;
  out.barycentric = s.bary.cast<float>();
  return out;
}

ClosestPoints MeshIndex::closest_points(const Eigen::Ref<const RowMatX3f>& Q, const ClosestPointOptions& options,
                                        const ProgressCallback& progress) const {
  const Eigen::Index n = Q.rows();
  ClosestPoints r;
  r.points.setZero(n, 3);
  r.distances.setConstant(n, std::numeric_limits<float>::infinity());
  r.triangles.setConstant(n, -1);
  r.barycentrics.setZero(n, 3);
  run_blocks(n, options.parallel, progress, [&](Eigen::Index b, Eigen::Index e) {
    for (Eigen::Index i = b; i < e; ++i) {
      const Closest c = closest_point(Q.row(i).transpose(), options.max_distance);
      if (c.triangle < 0) continue;
      r.points.row(i) = c.point.transpose();
      r.distances[i] = c.distance;
      r.triangles[i] = c.triangle;
      r.barycentrics.row(i) = c.barycentric.transpose();
    }
  });
  return r;
}

MeshIndex::Hit MeshIndex::first_hit(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_min,
                                   float t_max) const {
  Hit h;
  if (!finite3(o) || !finite3(d) || d.squaredNorm() == 0.f || impl_->num_triangles() == 0 ||
      !(t_max >= t_min))
    return h;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = o.x();
  rh.ray.org_y = o.y();
  rh.ray.org_z = o.z();
  rh.ray.dir_x = d.x();
  rh.ray.dir_y = d.y();
  rh.ray.dir_z = d.z();
  rh.ray.tnear = t_min;
  rh.ray.tfar = t_max;
  rh.ray.time = 0.f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene(), &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
  h.distance = rh.ray.tfar;
  h.triangle = int32_t(rh.hit.primID);
  h.barycentric = {1.f - rh.hit.u - rh.hit.v, rh.hit.u, rh.hit.v};
  return h;
}

void MeshIndex::ray_cast_packet(const float* O, const float* D, size_t n, float t_min, float t_max,
                                float* dist, int32_t* tri, float* bary) const {
  const float inf = std::numeric_limits<float>::infinity();
  auto store = [&](size_t i, const Hit& h) {
    dist[i] = h.distance;
    tri[i] = h.triangle;
    if (bary) for (int k = 0; k < 3; ++k) bary[3 * i + k] = h.barycentric[k];
  };
  if (!impl_->packets16() || impl_->num_triangles() == 0) {
    for (size_t i = 0; i < n; ++i)
      store(i, first_hit(Eigen::Vector3f(O + 3 * i), Eigen::Vector3f(D + 3 * i), t_min, t_max));
    return;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[16];
  for (size_t b = 0; b < n; b += 16) {
    const size_t m = std::min<size_t>(16, n - b);
    for (size_t k = 0; k < 16; ++k) {
      const size_t i = b + std::min(k, m - 1);
      const Eigen::Vector3f o(O + 3 * i), d(D + 3 * i);
      const bool ok = k < m && finite3(o) && finite3(d) && d.squaredNorm() > 0.f && t_max >= t_min;
      valid[k] = ok ? -1 : 0;
      rh.ray.org_x[k] = o.x(); rh.ray.org_y[k] = o.y(); rh.ray.org_z[k] = o.z();
      rh.ray.dir_x[k] = ok ? d.x() : 1.f; rh.ray.dir_y[k] = ok ? d.y() : 0.f; rh.ray.dir_z[k] = ok ? d.z() : 0.f;
      rh.ray.tnear[k] = t_min;
      rh.ray.tfar[k] = t_max;
      rh.ray.time[k] = 0.f;
      rh.ray.mask[k] = 0xFFFFFFFFu;
      rh.ray.id[k] = unsigned(k);
      rh.ray.flags[k] = 0;
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.primID[k] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, impl_->scene(), &context, &rh);
    for (size_t k = 0; k < m; ++k) {
      Hit h;
      if (valid[k] && rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID) {
        h.distance = rh.ray.tfar[k];
        h.triangle = int32_t(rh.hit.primID[k]);
        h.barycentric = {1.f - rh.hit.u[k] - rh.hit.v[k], rh.hit.u[k], rh.hit.v[k]};
      } else {
        h.distance = inf;
      }
      store(b + k, h);
    }
  }
}

RayHits MeshIndex::ray_cast(const Eigen::Ref<const RowMatX3f>& O, const Eigen::Ref<const RowMatX3f>& D,
                            const RayCastOptions& options, const ProgressCallback& progress) const {
  if (O.rows() != D.rows())
    throw std::invalid_argument("ray_cast: expected as many directions as origins, got " +
                                std::to_string(D.rows()) + " directions for " +
                                std::to_string(O.rows()) + " origins");
  const Eigen::Index n = O.rows();
  RowMatX3f Oc = O, Dc = D;  // contiguous
  RayHits r;
  r.distances.resize(n);
  r.triangles.resize(n);
  r.barycentrics.resize(n, 3);
  run_blocks(n, options.parallel, progress, [&](Eigen::Index b, Eigen::Index e) {
    ray_cast_packet(Oc.data() + 3 * b, Dc.data() + 3 * b, size_t(e - b), options.t_min, options.t_max,
                    r.distances.data() + b, r.triangles.data() + b, r.barycentrics.data() + 3 * b);
  });
  return r;
}

}  // namespace rq
