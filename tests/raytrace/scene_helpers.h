// Test helpers shared by the ray-casting tests and the robustness sweeps: a scene from text, and a
// single-threaded render of it.
#pragma once

#include <string>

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

}  // namespace cglab::raytrace::testing
