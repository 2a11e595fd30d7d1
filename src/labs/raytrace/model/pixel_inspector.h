// The ray-tracing lab's pixel inspector: the picked pixel's explanation — the
// very code of `cglab raytrace explain` (raytrace/ray_explanation.h), on the lab's current scene
// and orbited camera — and its ray tree as 3D line segments for the view to draw over the image
// with the same camera. GL-free.
#pragma once

#include <optional>
#include <vector>

#include "core/math/vec.h"
#include "raytrace/accelerator.h"
#include "raytrace/ray_explanation.h"
#include "raytrace/scene.h"

namespace cglab {

struct RaySegment {
  enum class Kind { eye, reflect, refract, shadow_lit, shadow_blocked };
  Kind kind = Kind::eye;
  Vec3d from{}, to{};
  bool hit = false;  // `to` is a hit point (else a miss, drawn `miss_length` long; or a light)
};

// The segments of a ray tree: each ray from its origin to its hit (or miss_length along its
// direction), and each cast shadow ray from its point to the light. Under total internal
// reflection the mirror ray (both secondaries) appears once.
std::vector<RaySegment> ray_tree_segments(const raytrace::RayNode& root, double miss_length);

class PixelInspector {
 public:
  // Explains pixel (i, j) of the scene's image (i from the left, j from the bottom); throws
  // cglab::Error when it is outside the image (and keeps the previous pick).
  void pick(const raytrace::Scene& scene, const raytrace::Accelerator& accel, int i, int j);
  // The scene, its camera or a material changed: explains the same pixel again (dropping the pick
  // when the image no longer holds it).
  void refresh(const raytrace::Scene& scene, const raytrace::Accelerator& accel);
  void clear() { explanation_.reset(); }
  const std::optional<raytrace::PixelExplanation>& explanation() const { return explanation_; }

 private:
  std::optional<raytrace::PixelExplanation> explanation_;
};

}  // namespace cglab
