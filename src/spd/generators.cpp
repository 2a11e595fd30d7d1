// The list of SPD generators (PLACEHOLDER sizes: the spd engineer fixes them).
#include "spd/generators.h"

namespace cglab::spd {

std::span<const Generator> generators() {
  static const Generator list[] = {
      {"balls", 4, 1, 6, "sphereflake: spheres on spheres", write_balls},
      {"gears", 4, 1, 6, "interlocking gears", write_gears},
      {"mount", 6, 1, 8, "fractal mountain with glass spheres", write_mount},
      {"rings", 7, 1, 10, "rings of spheres and cylinders", write_rings},
      {"teapot", 12, 1, 40, "the Utah teapot as polygonal patches", write_teapot},
      {"tetra", 6, 1, 8, "recursive tetrahedra", write_tetra},
      {"tree", 12, 1, 14, "a branching tree of cones and spheres", write_tree},
  };
  return list;
}

const Generator* find_generator(std::string_view name) {
  for (const Generator& g : generators())
    if (g.name == name) return &g;
  return nullptr;
}

}  // namespace cglab::spd
