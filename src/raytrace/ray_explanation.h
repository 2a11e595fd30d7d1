// Why a pixel has its value: the ray tree of its eye ray with every term of the illumination
// equation — what `cglab raytrace explain` prints (docs/reference.md, "Ray casting")
// and what the lab's pixel inspector draws.
//
// The tree is recorded by the tracer itself while it computes the color (Tracer::explain_eye, an
// instantiation of the same code the renderer runs, with the recording compiled out of the
// render), so an explanation cannot disagree with the render: each node's color is the value the
// tracer returned for that ray, and the pixel's value the renderer's at --spp 1.
//
// A node's color = ambient + Σ lights (diffuse + specular) + reflect weight · reflect color
// + transmit weight · transmit color. Total internal reflection sends the transmitted share along
// the mirror ray: the transmit entry then holds that same mirror ray (kind "reflect"), traced once.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/math/vec.h"
#include "raytrace/accelerator.h"
#include "raytrace/ray.h"
#include "raytrace/scene.h"

namespace cglab {
class JsonWriter;
}

namespace cglab::raytrace {

enum class RayKind { eye, reflect, refract };
const char* ray_kind_name(RayKind kind);

struct LightTerm {
  int index = 0;                // 0-based, in file order
  bool facing = false;          // N·L > 0: only then is a shadow ray cast (else the surface itself occludes)
  bool visible = false;         // facing and no object between the point and the light
  Ray shadow_ray{};             // when facing: from the offset point, the light at t = 1
  Vec3d diffuse{}, specular{};  // Il·kd·max(0, N·L) and Il·ks·max(0, R·V)^shininess; 0 unless visible
};

struct RayNode;

struct SecondaryRay {
  Vec3d weight{};                          // the material's reflect or transmit coefficient, per channel
  std::shared_ptr<const RayNode> ray;      // shared: under total internal reflection both entries hold the mirror ray
  bool total_internal_reflection = false;  // transmit only
};

struct RayNode {
  RayKind kind = RayKind::eye;
  int depth = 1;  // the eye ray is 1
  Ray ray{};
  bool hit = false;          // false: a miss, colored by the background
  std::uint32_t object = 0;  // the --ids id (1-based, file order)
  double t = 0;              // along ray.direction (not normalized)
  Vec3d point{}, normal{};   // the normal unit and facing the ray
  Vec3d ambient{};           // ka·Ia
  std::vector<LightTerm> lights;
  std::optional<SecondaryRay> reflect, transmit;
  Vec3d color{};  // unclamped
};

struct PixelExplanation {
  int i = 0, j = 0;
  Vec3d color{};                        // the pixel's color: the mean of its samples, unclamped
  std::array<std::uint8_t, 3> value{};  // as stored: round(255·clamp(color, 0, 1))
  std::vector<RayNode> samples;         // one ray tree per eye ray (--spp)
};

// Explains pixel (i, j), i from the left and j from the bottom, exactly as `raytrace render`
// computes it with `spp` samples (renderer.h; maximum depth 5, no SPD rules). Throws cglab::Error
// when the pixel is outside the image.
PixelExplanation explain_pixel(const Scene& scene, const Accelerator& accel, int i, int j, int spp = 1);

// The contract's JSON: {"pixel","color" (clamped),"value","ray":NODE}, plus "spp" and, for more
// than one sample, "samples" (every sample's tree; "ray" is the first).
void write_json(JsonWriter& json, const PixelExplanation& explanation);
void write_json(JsonWriter& json, const RayNode& node);

}  // namespace cglab::raytrace
