// The particle system: state + parameters + the seeded generator + the worker threads. step() runs
// the contract's step (particle_step.h) over fixed chunks of particles in parallel, then re-emits
// the particles that died in index order from the one generator — so a run is reproducible byte
// for byte for a seed, whatever the thread count.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/rng.h"
#include "core/thread_pool.h"
#include "particles/particle_parameters.h"
#include "particles/particle_state.h"

namespace cglab::particles {

class ParticleSystem {
 public:
  // Starts with parameters.count freshly emitted particles. threads: 1 = inline, 0 = all cores.
  // The steps run on `pool` (the caller's, lent for the system's life and grown to `threads`);
  // without one they run on the calling thread alone (threads() is then 1). The system keeps no
  // threads of its own.
  ParticleSystem(const ParticleParameters& parameters, std::uint64_t seed, int threads = 1, ThreadPool* pool = nullptr);

  ParticleParameters& parameters() { return parameters_; }
  const ParticleParameters& parameters() const { return parameters_; }
  const ParticleState& state() const { return state_; }
  ParticleState& state() { return state_; }

  // Replaces the state (e.g. from --state-in); the generator keeps its position.
  void set_state(ParticleState state) { state_ = std::move(state); }
  // Reseeds and emits `count` new particles (ids 0 … count-1).
  void reset(std::uint64_t seed, std::size_t count);
  // Changes the particle count keeping the existing particles; new ones are emitted now.
  void resize(std::size_t count);

  void step();
  // Indices re-emitted by the last step, ascending (the lab starts their motion blur afresh).
  std::span<const std::uint32_t> last_emitted() const { return emitted_; }

  void set_threads(int threads);
  int threads() const { return threads_; }
  // The workers the step runs on, lent to the lab for its per-particle drawing work (colours, the
  // splat layer's bands) between steps: one set of threads for the whole lab. Null: none lent.
  ThreadPool* pool() const { return pool_; }

 private:
  ParticleParameters parameters_;
  ParticleState state_;
  Rng rng_;
  ThreadPool* pool_ = nullptr;  // lent by the caller; null: the calling thread alone
  int threads_ = 1;             // a step's threads, the caller's included (the pool may hold more)
  std::vector<std::vector<std::uint32_t>> chunk_emits_;
  std::vector<std::uint32_t> emitted_;
};

// Particles per parallel task: a fixed size (not count/threads) so that how the work is split
// never changes the result.
inline constexpr std::size_t kChunkParticles = 16384;

}  // namespace cglab::particles
