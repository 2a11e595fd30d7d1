// Assignment 3 Part II's point light (attached to the world, moved along world x, y, z, with
// ambient, diffuse and specular switched separately) and the ground quad that receives the
// helicopters' planar projected shadows.
#pragma once

#include "core/math/mat.h"

namespace cglab::flight {

struct LightState {
  Vec3d position{1, 7.5, 3.5};  // world coordinates: above both helicopters, in the default view
  bool ambient = true, diffuse = true, specular = true;
  Vec3f ambient_color{0.35f, 0.35f, 0.38f};
  Vec3f diffuse_color{0.9f, 0.88f, 0.82f};
  Vec3f specular_color{1.f, 1.f, 1.f};
  static constexpr double kStep = 0.5;  // one light.x+ … move
  // The intensities GL gets: a switched-off term is black.
  Vec4f ambient_rgba() const;
  Vec4f diffuse_rgba() const;
  Vec4f specular_rgba() const;
};

// A horizontal square at height y, centred on the world origin.
struct Ground {
  double y = 0;
  double half_size = 16;
  int grid = 48;                        // quads per side: fixed-function lighting is per vertex
  double texture_repeats = 8;           // image repeats per side
  bool contains(const Vec3d& p) const;  // p's (x, z) within the square
};

// Projects from the light onto the ground plane (y = ground.y): the matrix the shadow pass puts
// on the modelview after the viewing transform.
Mat4d shadow_matrix(const LightState& light, const Ground& ground);

}  // namespace cglab::flight
