// Embree BVH over the points (user geometry of zero-size boxes) with point-query callbacks.
#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "detail/point_search.h"

namespace rq::detail {

namespace {

struct KnnQuery {
  const float* points;
  const float* q;
  int k;
  int count;
  uint32_t* indices;
  float* d2;
};

struct RadiusQuery {
  const float* points;
  const float* q;
  float r2;
  std::vector<std::pair<uint32_t, float>>* out;
};

inline float squared_distance(const float* a, const float* b) {
  const float dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

// Keeps the k best in a sorted array (insertion: k is small); shrinks the query ball when full.
bool knn_callback(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<KnnQuery*>(args->userPtr);
  const uint32_t id = args->primID;
  const float d = squared_distance(s->points + 3 * std::size_t(id), s->q);
  if (s->count == s->k && d >= s->d2[s->k - 1]) return false;
  int i = s->count < s->k ? s->count++ : s->k - 1;
  for (; i > 0 && s->d2[i - 1] > d; --i) {
    s->d2[i] = s->d2[i - 1];
    s->indices[i] = s->indices[i - 1];
  }
  s->d2[i] = d;
  s->indices[i] = id;
  if (s->count == s->k) {
    args->query->radius = std::sqrt(s->d2[s->k - 1]);
    return true;
  }
  return false;
}

bool radius_callback(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<RadiusQuery*>(args->userPtr);
  const float d = squared_distance(s->points + 3 * std::size_t(args->primID), s->q);
  if (d <= s->r2) s->out->emplace_back(args->primID, d);
  return false;
}

void bounds_callback(const RTCBoundsFunctionArguments* args) {
  const float* p = static_cast<const float*>(args->geometryUserPtr) + 3 * std::size_t(args->primID);
  RTCBounds* b = args->bounds_o;
  b->lower_x = b->upper_x = p[0];
  b->lower_y = b->upper_y = p[1];
  b->lower_z = b->upper_z = p[2];
}

class EmbreeSearch final : public PointSearch {
 public:
  EmbreeSearch(const float* points, std::size_t n) : points_(points), n_(n) {
    if (n > std::numeric_limits<unsigned>::max() - 1) throw std::invalid_argument("embree index: too many points");
    device_ = rtcNewDevice("threads=0");
    if (!device_) throw std::runtime_error("embree: cannot create device (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
    scene_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
    if (n) {
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
      rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(n));
      rtcSetGeometryUserData(g, const_cast<float*>(points));
      rtcSetGeometryBoundsFunction(g, bounds_callback, nullptr);
      rtcCommitGeometry(g);
      rtcAttachGeometry(scene_, g);
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene_);
    if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) throw std::runtime_error("embree: scene build failed");
  }
  ~EmbreeSearch() override {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }

  int knn(const float* q, int k, uint32_t* indices, float* d2) const override {
    if (n_ == 0) return 0;
    KnnQuery s{points_, q, k, 0, indices, d2};
    RTCPointQuery query;
    query.x = q[0];
    query.y = q[1];
    query.z = q[2];
    query.time = 0.f;
    query.radius = std::numeric_limits<float>::infinity();
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(scene_, &query, &context, knn_callback, &s);
    return s.count;
  }

  void radius(const float* q, float r2, std::vector<std::pair<uint32_t, float>>& out) const override {
    out.clear();
    if (n_ == 0) return;
    RadiusQuery s{points_, q, r2, &out};
    RTCPointQuery query;
    query.x = q[0];
    query.y = q[1];
    query.z = q[2];
    query.time = 0.f;
    query.radius = std::nextafter(std::sqrt(r2), INFINITY);
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(scene_, &query, &context, radius_callback, &s);
  }

 private:
  const float* points_;
  std::size_t n_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

}  // namespace

std::unique_ptr<PointSearch> make_embree_search(const float* points, std::size_t n) {
  return std::make_unique<EmbreeSearch>(points, n);
}

}  // namespace rq::detail
