// Test helpers shared by the ray-casting tests and the robustness sweeps: a scene from text, a
// single-threaded render of it, random points and the bench's dense sphere clouds.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "core/rng.h"

#include "raytrace/accelerator.h"
#include "raytrace/renderer.h"
#include "raytrace/scene_parser.h"

namespace cglab::raytrace::testing {

inline Scene parse(const std::string& text, const std::string& name = "t.scene") {
  TextInput in = TextInput::from_string(name, text);
  return parse_scene(in);
}

inline RenderResult render_scene(const Scene& scene) {
  const Accelerator accel(scene);
  RenderOptions options;
  options.threads = 1;
  return render(scene, accel, options);
}

// A point uniform in the cube [−extent, extent]³.
inline Vec3d random_point(Rng& rng, double extent) {
  return {rng.uniform(-extent, extent), rng.uniform(-extent, extent), rng.uniform(-extent, extent)};
}

// The bench's dense clouds: many spheres of varied radii, packed so that most rays hit.
inline Scene dense_spheres(std::uint64_t seed, int count) {
  Rng rng(seed);
  Scene s;
  s.materials.push_back({});
  const double scale = std::cbrt(1e4 / count);
  for (int i = 0; i < count; ++i)
    s.spheres.push_back({random_point(rng, 10), rng.uniform(0.05, 0.4) * scale, ++s.object_count, 0});
  return s;
}

}  // namespace cglab::raytrace::testing
