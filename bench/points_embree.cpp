#include "points_embree.hpp"

#include <atomic>
#include <chrono>
#include <limits>

#include <embree3/rtcore.h>

namespace celldda::bench {

struct EmbreeSpheres::State {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::atomic<std::int64_t> bytes{0};
};

namespace {

// Embree reports every allocation and release to this monitor: the device's bytes in use.
bool count_bytes(void* user, ssize_t bytes, bool /*post*/) {
  static_cast<std::atomic<std::int64_t>*>(user)->fetch_add(bytes);
  return true;
}

void set_ray(RTCRay& r, const Ray<double>& ray) {
  r.org_x = static_cast<float>(ray.origin[0]);
  r.org_y = static_cast<float>(ray.origin[1]);
  r.org_z = static_cast<float>(ray.origin[2]);
  r.dir_x = static_cast<float>(ray.direction[0]);
  r.dir_y = static_cast<float>(ray.direction[1]);
  r.dir_z = static_cast<float>(ray.direction[2]);
  r.tnear = static_cast<float>(ray.t0);
  r.tfar = static_cast<float>(ray.t1);
  r.time = 0;
  r.mask = 0xffffffffu;
  r.id = 0;
  r.flags = 0;
}

}  // namespace

EmbreeSpheres::EmbreeSpheres(const std::vector<std::array<double, 3>>& centers, const std::vector<double>& radii)
    : state_(std::make_unique<State>()) {
  state_->device = rtcNewDevice("threads=1");
  rtcSetDeviceMemoryMonitorFunction(state_->device, count_bytes, &state_->bytes);
  const auto start = std::chrono::steady_clock::now();
  state_->scene = rtcNewScene(state_->device);
  RTCGeometry geometry = rtcNewGeometry(state_->device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), centers.size()));
  for (std::size_t n = 0; n < centers.size(); ++n) {
    for (int a = 0; a < 3; ++a) vertices[4 * n + a] = static_cast<float>(centers[n][a]);
    vertices[4 * n + 3] = static_cast<float>(radii[n]);
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(state_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(state_->scene);
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bytes_ = state_->bytes.load();
}

EmbreeSpheres::~EmbreeSpheres() {
  rtcReleaseScene(state_->scene);
  rtcReleaseDevice(state_->device);
}

std::int64_t EmbreeSpheres::first_hit(const Ray<double>& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit hit;
  set_ray(hit.ray, ray);
  hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  hit.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(state_->scene, &context, &hit);
  return hit.hit.geomID == RTC_INVALID_GEOMETRY_ID ? -1 : static_cast<std::int64_t>(hit.hit.primID);
}

bool EmbreeSpheres::any_hit(const Ray<double>& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r;
  set_ray(r, ray);
  rtcOccluded1(state_->scene, &context, &r);
  return r.tfar == -std::numeric_limits<float>::infinity();
}

}  // namespace celldda::bench
