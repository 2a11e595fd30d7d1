// The pixel inspector's explanation and its JSON (see ray_explanation.h).
#include "raytrace/ray_explanation.h"

#include <algorithm>

#include "core/error.h"
#include "core/json.h"
#include "raytrace/camera.h"
#include "raytrace/renderer.h"
#include "raytrace/tracer.h"

namespace cglab::raytrace {

const char* ray_kind_name(RayKind kind) {
  switch (kind) {
    case RayKind::eye:
      return "eye";
    case RayKind::reflect:
      return "reflect";
    case RayKind::refract:
      return "refract";
  }
  return "?";
}

PixelExplanation explain_pixel(const Scene& scene, const Accelerator& accel, int i, int j, int spp) {
  const Camera& c = scene.camera;
  if (i < 0 || i >= c.width || j < 0 || j >= c.height)
    throw Error("pixel (" + std::to_string(i) + ", " + std::to_string(j) + ") is outside the " +
                std::to_string(c.width) + "x" + std::to_string(c.height) + " image of " + scene.source);
  if (spp < 1) throw Error("--spp must be at least 1");
  // As render() sets up a render without SPD rules: the camera on the W × H grid, depth 5.
  const RenderOptions defaults;
  const RayCamera camera(c, c.width, c.height);
  const Tracer tracer(scene, accel, defaults.max_depth, false);
  PixelExplanation result;
  result.i = i;
  result.j = j;
  result.samples.resize(static_cast<std::size_t>(spp));
  // The same sum and mean as render_tile and Frame::color, in the same order.
  const std::size_t pixel_index =
      static_cast<std::size_t>(j) * static_cast<std::size_t>(c.width) + static_cast<std::size_t>(i);
  const std::uint64_t seed = pixel_seed(pixel_index, 0);
  Vec3d sum{};
  RayStats stats;
  for (int k = 0; k < spp; ++k) {
    const Vec2d o = pixel_sample_offset(seed, 0, k, spp);
    sum += tracer.explain_eye(camera.ray(i + o.x, j + o.y), result.samples[static_cast<std::size_t>(k)], stats);
  }
  result.color = (Vec3d{} + sum) / static_cast<double>(spp);
  result.value = {to_byte(result.color.x), to_byte(result.color.y), to_byte(result.color.z)};
  return result;
}

namespace {

void write_ray(JsonWriter& json, const Ray& ray) {
  json.begin_object().key("origin").value(ray.origin).key("direction").value(ray.direction).end_object();
}

void write_secondary(JsonWriter& json, const std::optional<SecondaryRay>& secondary, bool transmit) {
  if (!secondary) {
    json.null();
    return;
  }
  json.begin_object().key("weight").value(secondary->weight).key("ray");
  write_json(json, *secondary->ray);
  if (transmit) json.key("total_internal_reflection").value(secondary->total_internal_reflection);
  json.end_object();
}

}  // namespace

void write_json(JsonWriter& json, const RayNode& node) {
  json.begin_object()
      .key("kind")
      .value(ray_kind_name(node.kind))
      .key("depth")
      .value(node.depth)
      .key("origin")
      .value(node.ray.origin)
      .key("direction")
      .value(node.ray.direction)
      .key("hit");
  if (node.hit) {
    json.begin_object()
        .key("id")
        .value(static_cast<long long>(node.object))
        .key("t")
        .value(node.t)
        .key("point")
        .value(node.point)
        .key("normal")
        .value(node.normal)
        .end_object();
  } else {
    json.null();
  }
  json.key("ambient").value(node.ambient).key("lights").begin_array();
  for (const LightTerm& light : node.lights) {
    json.begin_object()
        .key("index")
        .value(light.index)
        .key("visible")
        .value(light.visible)
        .key("diffuse")
        .value(light.diffuse)
        .key("specular")
        .value(light.specular)
        .key("facing")
        .value(light.facing)
        .key("shadow_ray");
    if (light.facing)
      write_ray(json, light.shadow_ray);
    else
      json.null();
    json.end_object();
  }
  json.end_array().key("reflect");
  write_secondary(json, node.reflect, false);
  json.key("transmit");
  write_secondary(json, node.transmit, true);
  json.key("color").value(node.color).end_object();
}

void write_json(JsonWriter& json, const PixelExplanation& explanation) {
  const auto clamped = [](double c) { return std::clamp(c, 0.0, 1.0); };
  json.begin_object()
      .key("pixel")
      .begin_array()
      .value(explanation.i)
      .value(explanation.j)
      .end_array()
      .key("color")
      .value(Vec3d(clamped(explanation.color.x), clamped(explanation.color.y), clamped(explanation.color.z)))
      .key("value")
      .begin_array();
  for (const std::uint8_t v : explanation.value) json.value(static_cast<int>(v));
  json.end_array().key("spp").value(explanation.samples.size()).key("ray");
  write_json(json, explanation.samples.front());
  if (explanation.samples.size() > 1) {
    json.key("samples").begin_array();
    for (const RayNode& sample : explanation.samples) write_json(json, sample);
    json.end_array();
  }
  json.end_object();
}

}  // namespace cglab::raytrace
