// See particle_system.h.
#include "particles/particle_system.h"

#include <algorithm>

#include "particles/emission.h"
#include "particles/particle_step.h"

namespace cglab::particles {

ParticleSystem::ParticleSystem(const ParticleParameters& parameters, std::uint64_t seed, int threads, ThreadPool* pool)
    : parameters_(parameters), rng_(seed), pool_(pool) {
  set_threads(threads);
  state_ = emit_initial(parameters_, rng_, static_cast<std::size_t>(parameters_.count));
}

void ParticleSystem::reset(std::uint64_t seed, std::size_t count) {
  rng_.reseed(seed);
  state_ = emit_initial(parameters_, rng_, count);
  emitted_.clear();
}

void ParticleSystem::resize(std::size_t count) {
  const std::size_t old = state_.size();
  std::int64_t next_id = 0;
  for (std::size_t i = 0; i < old; ++i) next_id = std::max(next_id, state_.id[i] + 1);
  state_.resize(count);
  for (std::size_t i = old; i < count; ++i) {
    state_.id[i] = next_id++;
    emit_particle(parameters_, rng_, state_, i, 1);
  }
}

void ParticleSystem::set_threads(int threads) {
  if (pool_ == nullptr) {
    threads_ = 1;
    return;
  }
  threads_ = threads <= 0 ? hardware_threads() : threads;
  pool_->grow(threads_);
}

void ParticleSystem::step() {
  const std::size_t n = state_.size();
  const std::size_t chunks = (n + kChunkParticles - 1) / kChunkParticles;
  if (chunk_emits_.size() < chunks) chunk_emits_.resize(chunks);
  const auto step_chunk = [&](int task, int) {
    const auto c = static_cast<std::size_t>(task);
    chunk_emits_[c].clear();
    step_range(parameters_, state_, c * kChunkParticles, std::min(n, (c + 1) * kChunkParticles), chunk_emits_[c]);
  };
  if (pool_ != nullptr)
    pool_->for_each(static_cast<int>(chunks), step_chunk, {}, threads_);
  else
    for (int task = 0; task < static_cast<int>(chunks); ++task) step_chunk(task, 0);
  emitted_.clear();
  for (std::size_t c = 0; c < chunks; ++c)
    for (const std::uint32_t i : chunk_emits_[c]) {
      emit_particle(parameters_, rng_, state_, i, parameters_.life_min);
      emitted_.push_back(i);
    }
}

}  // namespace cglab::particles
