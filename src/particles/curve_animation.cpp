// See curve_animation.h.
#include "particles/curve_animation.h"

#include <cmath>

namespace cglab::particles {

namespace {
constexpr std::size_t kK1Column = 6;
}  // namespace

Vec3d column_vector(std::span<const double> values, std::size_t first) {
  return {values[first], values[first + 1], values[first + 2]};
}

double k1_curve_reference(const std::vector<std::vector<double>>& input_sets) {
  double sum = 0;
  std::size_t count = 0;
  for (const auto& set : input_sets)
    if (set.size() > kK1Column) sum += std::abs(set[kK1Column]), ++count;
  return count > 0 && sum > 0 ? sum / static_cast<double>(count) : 1.0;
}

void apply_curve_sample(std::span<const double> sample, double k1_reference, double user_k1,
                        ParticleParameters& parameters) {
  if (sample.size() >= 3) parameters.emitter = column_vector(sample, 0);
  if (sample.size() >= 6) parameters.attractor = column_vector(sample, 3);
  parameters.k1 = animated_k1(sample, k1_reference, user_k1);
}

double animated_k1(std::span<const double> sample, double k1_reference, double user_k1) {
  return sample.size() > kK1Column ? user_k1 * sample[kK1Column] / k1_reference : user_k1;
}

}  // namespace cglab::particles
