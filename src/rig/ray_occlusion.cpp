#include "rig/ray_occlusion.h"

#include "rig/point_bounds.h"

#include <cmath>
#include <limits>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>

namespace rig {

namespace {

// One Embree device for the process: it owns Embree's thread pool, which is costly to start.
RTCDevice shared_device() {
  static RTCDevice device = rtcNewDevice(nullptr);
  return device;
}

}  // namespace

struct RayOcclusion::Impl {
  RTCScene scene = nullptr;
  // The front of each kept triangle scaled by the facing sign (zero vectors when every
  // triangle blocks), for the filter that lets paths through a triangle's back.
  std::vector<glm::vec3> fronts;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
  }
};

namespace {

// Embree's occlusion filter: a hit on a triangle whose front faces along the path is not a hit.
void facing_filter(const RTCFilterFunctionNArguments* args) {
  const auto* impl = static_cast<const RayOcclusion::Impl*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    const glm::vec3 dir(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                        RTCRayN_dir_z(args->ray, args->N, i));
    if (!(glm::dot(impl->fronts[prim], dir) < 0.0f)) args->valid[i] = 0;
  }
}

}  // namespace

RayOcclusion::RayOcclusion() = default;
RayOcclusion::~RayOcclusion() = default;

bool RayOcclusion::build(const glm::vec3* points, size_t point_count, const uint32_t* indices, size_t triangle_count,
                         int facing) {
  impl_.reset();
  error_ = "";
  RTCDevice device = shared_device();
  if (!device) {
    error_ = "the ray tracer (Embree) could not start";
    return false;
  }
  // A triangle Embree is given: corners in range and finite, some area.
  const auto usable = [&](const uint32_t* tri) {
    if (tri[0] >= point_count || tri[1] >= point_count || tri[2] >= point_count) return false;
    const glm::vec3 &a = points[tri[0]], &b = points[tri[1]], &c = points[tri[2]];
    return is_finite(a) && is_finite(b) && is_finite(c) && glm::length(glm::cross(b - a, c - a)) > 0.0f;
  };
  size_t kept = 0;
  for (size_t t = 0; t < triangle_count; ++t) kept += usable(indices + 3 * t) ? 1 : 0;
  auto impl = std::make_unique<Impl>();
  impl->scene = rtcNewScene(device);
  if (kept > 0) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), point_count));
    auto* triangles = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), kept));
    if (!vertices || !triangles) {
      rtcReleaseGeometry(geometry);
      error_ = "the ray tracer (Embree) could not allocate the mesh";
      return false;
    }
    for (size_t i = 0; i < point_count; ++i) {
      const glm::vec3 p = is_finite(points[i]) ? points[i] : glm::vec3(0.0f);
      vertices[3 * i] = p.x;
      vertices[3 * i + 1] = p.y;
      vertices[3 * i + 2] = p.z;
    }
    size_t k = 0;
    for (size_t t = 0; t < triangle_count; ++t) {
      const uint32_t* tri = indices + 3 * t;
      if (!usable(tri)) continue;
      const glm::vec3 &a = points[tri[0]], &b = points[tri[1]], &c = points[tri[2]];
      if (facing != 0) impl->fronts.push_back(static_cast<float>(facing) * glm::cross(b - a, c - a));
      triangles[3 * k] = tri[0];
      triangles[3 * k + 1] = tri[1];
      triangles[3 * k + 2] = tri[2];
      ++k;
    }
    if (facing != 0) {
      rtcSetGeometryUserData(geometry, impl.get());
      rtcSetGeometryOccludedFilterFunction(geometry, facing_filter);
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl->scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(impl->scene);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE) {
    error_ = "the ray tracer (Embree) failed to build the mesh's hierarchy";
    return false;
  }
  impl_ = std::move(impl);
  return true;
}

bool RayOcclusion::blocked(const glm::vec3& from, const glm::vec3& to, float margin) const {
  if (!impl_) return false;
  const glm::vec3 d = to - from;
  const float length = glm::length(d);
  if (!(length > 2.0f * margin) || !std::isfinite(length)) return false;
  const glm::vec3 dir = d / length;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = from.x;
  ray.org_y = from.y;
  ray.org_z = from.z;
  ray.dir_x = dir.x;
  ray.dir_y = dir.y;
  ray.dir_z = dir.z;
  ray.tnear = margin;
  ray.tfar = length - margin;
  ray.time = 0.0f;
  ray.mask = std::numeric_limits<unsigned>::max();
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(impl_->scene, &context, &ray);
  return ray.tfar == -std::numeric_limits<float>::infinity();
}

}  // namespace rig
