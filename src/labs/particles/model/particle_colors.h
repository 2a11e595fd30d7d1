// The particles' colours (Assignment 5 Part II, "Do something interesting with color"): each
// particle's speed or age quantised onto the colour scale (color_scale.h), as the RGBA bytes the
// view's vertex arrays and the CPU splat layer take — 8 per particle, the faded tail of its
// motion-blur segment and the head. GL-free, so the colours are tested without a window.
#pragma once

#include <cstdint>
#include <vector>

#include "core/thread_pool.h"
#include "labs/particles/model/color_scale.h"
#include "particles/particle_state.h"

namespace cglab {

enum class ColorBy { Speed = 0, Age = 1 };

class ParticleColors {
 public:
  // The scale sampled at kSteps + 1 points (|error| < 1/kSteps of the ramp, under one colour unit):
  // a table look-up per particle instead of the ramp's search and rounding.
  static constexpr int kSteps = 1024;

  // out[8i … 8i+7]: tail RGBA (alpha / 4), head RGBA. speed_scale: the speed at the top of the
  // scale; life_max: the longest life (age = 1 − life/life_max). Chunks run on `pool` if given, on
  // at most `threads` of its threads (0: all).
  void fill(const particles::ParticleState& state, ColorBy by, double speed_scale, int life_max, ThreadPool* pool,
            int threads, std::vector<std::uint8_t>& out);
  // The table entry a value f ∈ [0, 1] of the scale maps to (NaN and beyond the top: the top).
  static int index(double f_times_steps);

 private:
  std::vector<Rgba> table_;
  int table_for_ = -1;
};

}  // namespace cglab
