// How one sample of the particles lab's Bézier animation sets the simulated parameters (Assignment
// 5 Part II, "three animated elements"): columns 0-2 move the emitter, 3-5 the attractor,
// and column 6 *scales* the user's k1 (Part I's control) instead of replacing it:
//   k1 = user_k1 · c(t) / mean |c_i|   (c_i: column 6 of the curve's input sets).
// Why a scale and not an offset: k1 = 0 then really switches the attractor off, the sign the user
// picks (attract or repel) is kept, and since a closed curve of these segments averages its input
// values over one loop, the animated k1 averages exactly the user's k1 when the column keeps one
// sign (the lab's curve: 15 … 45, so k1 swings between about 0.5 and 1.5 times the user's).
// No GL, no curve types: the lab (and any command replaying the animation) passes plain values.
#pragma once

#include <span>
#include <vector>

#include "particles/particle_parameters.h"

namespace cglab::particles {

// The lab's default t-increment per frame along each segment (`curve.increment`), which
// `cglab particles run --curve` uses per step too.
inline constexpr double kDefaultCurveIncrement = 0.004;

// Three consecutive columns of a sample (or input set) as a point: the emitter's (0), the attractor's (3).
Vec3d column_vector(std::span<const double> values, std::size_t first);

// The k1 column's reference mean |c_i| over the input sets (one vector of values each); 1 when the
// sets have no 7th column, and when it is all zero (then the factor c(t)/1 is 0: the attractor off).
double k1_curve_reference(const std::vector<std::vector<double>>& input_sets);

// The simulated k1 for one curve sample: user_k1 · sample[6] / k1_reference, or user_k1 without a
// 7th column.
double animated_k1(std::span<const double> sample, double k1_reference, double user_k1);

// Sets `parameters`' emitter (and the attractor and k1 where the sample has those columns) from one
// curve sample; k1 = user_k1 without a 7th column.
void apply_curve_sample(std::span<const double> sample, double k1_reference, double user_k1,
                        ParticleParameters& parameters);

}  // namespace cglab::particles
