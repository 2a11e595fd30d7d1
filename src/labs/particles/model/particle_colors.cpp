// See particle_colors.h.
#include "labs/particles/model/particle_colors.h"

#include <algorithm>
#include <cmath>

namespace cglab {

int ParticleColors::index(double f) {
  // NaN and beyond the top → the top, as the ramp clamps.
  return f >= 0 ? (f < kSteps ? static_cast<int>(f + 0.5) : kSteps) : (f < 0 ? 0 : kSteps);
}

void ParticleColors::fill(const particles::ParticleState& s, ColorBy by, double speed_scale, int life_max,
                          ThreadPool* pool, int threads, std::vector<std::uint8_t>& out) {
  const std::size_t n = s.size();
  out.resize(8 * n);
  const bool by_speed = by == ColorBy::Speed;
  if (table_.size() != kSteps + 1 || table_for_ != static_cast<int>(by)) {
    table_.resize(kSteps + 1);
    for (int k = 0; k <= kSteps; ++k) {
      const double f = static_cast<double>(k) / kSteps;
      table_[static_cast<std::size_t>(k)] = by_speed ? speed_color(f) : age_color(f);
    }
    table_for_ = static_cast<int>(by);
  }
  const double longest = std::max(1, life_max);
  const double speed_to_index = kSteps / speed_scale;
  constexpr std::size_t kChunk = 16384;
  const auto chunk = [&](std::size_t c) {
    for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
      const double f = by_speed ? std::sqrt(s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]) * speed_to_index
                                : (1.0 - s.life[i] / longest) * kSteps;
      const Rgba c = table_[static_cast<std::size_t>(index(f))];
      std::uint8_t* o = &out[8 * i];
      // The tail of a motion-blur segment fades out; the head is the particle itself.
      o[0] = c.r, o[1] = c.g, o[2] = c.b, o[3] = static_cast<std::uint8_t>(c.a / 4);
      o[4] = c.r, o[5] = c.g, o[6] = c.b, o[7] = c.a;
    }
  };
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  if (pool != nullptr)
    pool->run(chunks, chunk, threads);
  else
    for (std::size_t c = 0; c < chunks; ++c) chunk(c);
}

}  // namespace cglab
