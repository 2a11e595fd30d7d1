// Reader for the contract's scene files (docs/reference.md, "Ray casting", documented in
// docs/raytrace-scenes.md): one statement a line, every mistake an InputError naming FILE:LINE.
#pragma once

#include <string>

#include "core/text_input.h"
#include "raytrace/scene.h"

namespace cglab::raytrace {

Scene parse_scene(TextInput& input);
// With InputFile::Stdin::allowed (the command line's choice, never a lab's or a replay's), "-"
// reads a scene file from standard input.
Scene read_scene_file(const std::string& path, InputFile::Stdin stdin_mode = InputFile::Stdin::refused);

// Reads a scene by its extension: `.nff` as NFF (nff_parser.h), anything else as a scene file.
Scene load_scene(const std::string& path, InputFile::Stdin stdin_mode = InputFile::Stdin::refused);

// Checks shared by both readers (line-level errors for bad cameras).
void validate_lookat(const TextInput& input, int line, const Vec3d& eye, const Vec3d& center, const Vec3d& up);

}  // namespace cglab::raytrace
