// Particle state, structure of arrays (Assignment 5 Part I "Storing particle state", Part II
// lifetimes): per particle an id, position p, velocity v, mass m and an integer life. One array per
// component so the update loop reads and writes contiguous doubles and vectorises.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/math/vec.h"

namespace cglab::particles {

struct ParticleState {
  std::vector<std::int64_t> id;
  std::vector<double> px, py, pz;
  std::vector<double> vx, vy, vz;
  std::vector<double> mass;
  std::vector<std::int32_t> life;

  std::size_t size() const { return px.size(); }
  void resize(std::size_t n);
  Vec3d position(std::size_t i) const { return {px[i], py[i], pz[i]}; }
  Vec3d velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
  void set_position(std::size_t i, const Vec3d& p) { px[i] = p.x, py[i] = p.y, pz[i] = p.z; }
  void set_velocity(std::size_t i, const Vec3d& v) { vx[i] = v.x, vy[i] = v.y, vz[i] = v.z; }
};

// Bytes the update reads and writes per particle-step (7 doubles and the life read, 6 doubles and
// the life written): the numerator of the bandwidth bound in `cglab bench particles`.
inline constexpr std::size_t kBytesPerParticleStep = (7 + 6) * sizeof(double) + 2 * sizeof(std::int32_t);

struct ParticleStatistics {
  std::size_t count = 0;
  double mean_speed = 0;
  double kinetic_energy = 0;  // Σ ½ m |v|²
};

ParticleStatistics compute_statistics(const ParticleState& state);

}  // namespace cglab::particles
