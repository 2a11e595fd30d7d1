// The scenes a user can pick in the ray-casting lab: every .scene and .nff file in the
// scene folders (in search order, each folder sorted by name), then the seven SPD generators,
// generated into the cache on first use. A file and a generator of the same name are one entry:
// the file wins (e.g. --scenes pointed at SPD's own files).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "spd/generators.h"

namespace cglab::spd {

struct SceneEntry {
  std::string name;                      // e.g. "spheres.scene", "balls.nff"
  std::filesystem::path file;            // the file, or empty for a generator not yet cached
  const Generator* generator = nullptr;  // the SPD generator behind a generated entry
};

std::vector<SceneEntry> scene_catalog(const std::vector<std::filesystem::path>& scene_dirs);

}  // namespace cglab::spd
