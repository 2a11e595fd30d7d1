// The tools, libraries and data cglab uses and did not write (the spec: "at the top of the code,
// credit every tool and existing code used"). `cglab --version` prints these lines; the
// header comment of app/main.cpp and the README's "Credits" section carry the same lines.
#pragma once

namespace cglab {

inline constexpr const char* kCredits[] = {
    "GLFW 3.3 (zlib license): the window, OpenGL context and input of the labs",
    "Dear ImGui 1.86 by Omar Cornut (MIT): the labs' panels and the launcher",
    "stb_image and stb_image_write by Sean Barrett (public domain / MIT): PNG reading and writing",
    "Mesa 3D (MIT), at run time: OpenGL through llvmpipe and EGL's surfaceless platform (headless shots)",
    "GoogleTest (BSD-3-Clause), development only: the tests",
    "Google Benchmark (Apache-2.0), development only: bench/math_bench (cglab bench times its own workloads)",
    "Embree 3 by Intel (Apache-2.0), only as a peer measured by cglab bench raytrace when installed",
    "Standard Procedural Databases by Eric Haines (CC0 / MIT): the SPD scenes and the generators of src/spd",
    "Utah teapot by Martin Newell (1975, public domain), bottom patches by Frank Crow: src/spd/teapot_patches.h",
    "Textures: none from outside; assets/textures/make_textures.py draws them",
};

}  // namespace cglab
