// See particle_parameters.h.
#include "particles/particle_parameters.h"

namespace cglab::particles {

std::vector<Obstacle> default_obstacles() {
  return {
      {{0.0, 0.6, 0.0}, 0.7},
      {{1.0, -0.4, 0.9}, 0.45},
      {{-0.6, 2.2, -0.5}, 0.55},
      {{2.2, 0.0, -1.0}, 0.5},
  };
}

}  // namespace cglab::particles
