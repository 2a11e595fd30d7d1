// Reader for the contract's scene files (CONTRACTS.md "Ray casting", documented in
// docs/raytrace-scenes.md): one statement a line, every mistake an InputError naming FILE:LINE.
#pragma once

#include <string>

#include "core/text_input.h"
#include "raytrace/scene.h"

namespace cglab::raytrace {

Scene parse_scene(TextInput& input);
Scene read_scene_file(const std::string& path);

// Reads a scene by its extension: `.nff` as NFF (nff_parser.h), anything else as a scene file.
Scene load_scene(const std::string& path);

// Checks shared by both readers (line-level errors for bad cameras).
void validate_lookat(const TextInput& input, int line, const Vec3d& eye, const Vec3d& center, const Vec3d& up);

}  // namespace cglab::raytrace
