// The SPD scenes as files, generated on first use: the ray-casting lab lists the seven
// generators beside the scene files and reads a generated scene from the cache folder, so a bare
// clone shows them with nothing beside it.
#pragma once

#include <filesystem>

#include "spd/generators.h"

namespace cglab::spd {

// cache_dir/rREVISION/NAME.nff at the generator's default size, written (atomically) when it is missing.
// Throws cglab::Error when the folder cannot be created or written.
std::filesystem::path cached_scene(const Generator& generator, const std::filesystem::path& cache_dir);

}  // namespace cglab::spd
