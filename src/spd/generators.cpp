// The list of SPD generators with SPD's default size factors (those of the files in SPD's
// distribution and of SPD-Readme.txt's statistics; teapot at 12, as in the table) and the sizes
// we accept: from 1 to where a scene reaches roughly 10^5–10^6 primitives (mount: 7, the
// largest its grid hash allows).
#include "spd/generators.h"

namespace cglab::spd {

std::span<const Generator> generators() {
  static const Generator list[] = {
      {"balls", 4, 1, 6, "sphereflake: (9^(N+1)-1)/8 mirrored spheres on spheres, a floor, 3 lights", write_balls},
      {"gears", 4, 1, 6, "N^3 meshed gears (every fifth glass) above a square: 1+146*N^3 polygons, 5 lights",
       write_gears},
      {"mount", 6, 1, 7, "fractal mountain, 2*4^N triangles, with 4 glass spheres, 1 light", write_mount},
      {"rings", 7, 1, 15, "pyramid of rings: 5N(N+1)(2N+1) spheres and as many cylinders, a wall, 3 lights",
       write_rings},
      {"teapot", 12, 1, 40, "the Utah teapot: 32 Bezier patches as smooth triangles on an NxN checkerboard, 2 lights",
       write_teapot},
      {"tetra", 6, 1, 8, "recursive tetrahedra (Sierpinski pyramid), 4^N triangles, 1 light", write_tetra},
      {"tree", 11, 1, 16, "Aono-Kunii tree: 2^(N+1)-1 cones and spheres, a field, 7 lights", write_tree},
  };
  return list;
}

const Generator* find_generator(std::string_view name) {
  for (const Generator& g : generators())
    if (g.name == name) return &g;
  return nullptr;
}

}  // namespace cglab::spd
