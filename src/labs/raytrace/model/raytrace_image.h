// The lab's picture of a frame (Assignment 4 in a window): the RGB8 pixels glDrawPixels shows for
// the chosen view — color (the contract's one clamp, no gamma), object ids, normals or depth —
// with a checkerboard where no sample has landed yet. GL-free.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "raytrace/renderer.h"

namespace cglab {

enum class RaytraceImageView { color = 0, ids, normals, depth };

// A distinct, stable color per object id (black for 0, the background).
std::array<std::uint8_t, 3> object_id_color(std::uint32_t id);

// The depth view's gray (0..1) of a hit `distance` from the eye, the hits in view lying between
// `nearest` and `farthest`: the nearest white (1), the farthest 0.15 (apart from the background's
// black), evenly in 1/distance between — as a depth buffer spaces depth — so that a floor running
// to the horizon (spheres.scene's, thousands of units at its last rows) does not wash everything
// near out to white, as a scale of distance over 0..farthest did. One hit distance: all white.
double depth_shade(double distance, double nearest, double farthest);

// width × height × 3 bytes, rows bottom-up like the frame (glDrawPixels' order).
std::vector<std::uint8_t> raytrace_image(const raytrace::Frame& frame, RaytraceImageView view);

}  // namespace cglab
