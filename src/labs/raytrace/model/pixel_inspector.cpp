// See pixel_inspector.h.
#include "labs/raytrace/model/pixel_inspector.h"

namespace cglab {

using namespace raytrace;

namespace {

void add_segments(const RayNode& node, double miss_length, std::vector<RaySegment>& out) {
  RaySegment segment;
  segment.kind = node.kind == RayKind::eye       ? RaySegment::Kind::eye
                 : node.kind == RayKind::reflect ? RaySegment::Kind::reflect
                                                 : RaySegment::Kind::refract;
  segment.from = node.ray.origin;
  segment.hit = node.hit;
  segment.to = node.hit ? node.point : node.ray.origin + normalize(node.ray.direction) * miss_length;
  out.push_back(segment);
  for (const LightTerm& light : node.lights) {
    if (!light.facing) continue;  // no shadow ray is cast: the surface itself faces away
    out.push_back({light.visible ? RaySegment::Kind::shadow_lit : RaySegment::Kind::shadow_blocked,
                   light.shadow_ray.origin, light.shadow_ray.origin + light.shadow_ray.direction, false});
  }
  if (node.reflect) add_segments(*node.reflect->ray, miss_length, out);
  if (node.transmit && !(node.reflect && node.reflect->ray == node.transmit->ray))
    add_segments(*node.transmit->ray, miss_length, out);
}

}  // namespace

std::vector<RaySegment> ray_tree_segments(const RayNode& root, double miss_length) {
  std::vector<RaySegment> segments;
  add_segments(root, miss_length, segments);
  return segments;
}

void PixelInspector::pick(const Scene& scene, const Accelerator& accel, int i, int j) {
  explanation_ = explain_pixel(scene, accel, i, j, 1);
}

void PixelInspector::refresh(const Scene& scene, const Accelerator& accel) {
  if (!explanation_) return;
  const int i = explanation_->i, j = explanation_->j;
  if (i >= scene.camera.width || j >= scene.camera.height) {
    explanation_.reset();
    return;
  }
  pick(scene, accel, i, j);
}

}  // namespace cglab
