// Assignment 5's exercise on both sides of the child process (docs/exercises.md): the packed
// arguments of euler_step and bounce (include/cglab/exercise.h: the parameters, then the particle),
// and where a student's result departs from particles/particle_step_reference.h, naming the term
// (`the drag … is computed without the wind`) or each obstacle's n, v_n and v_t, and where the
// student's Bézier samples depart from forward differences. The grader reports it
// (grade_particles.cpp, where these are defined); the particles lab marks the particle or sample.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "curves/bezier_curve.h"
#include "particles/particle_step_reference.h"

namespace cglab::exercise {

std::vector<double> particle_step_arguments(const particles::ParticleParameters& q,
                                            const particles::ReferenceParticle& s);

// `out` is the student's p, v and mass. euler_step: q without obstacles; bounce: q with dt = 0.
std::optional<std::string> euler_step_departure(const particles::ParticleParameters& q,
                                                const particles::ReferenceParticle& s, const std::vector<double>& out);
std::optional<std::string> bounce_departure(const particles::ParticleParameters& q,
                                            const particles::ReferenceParticle& s, const std::vector<double>& out);

// bezier_samples' arguments for one segment (dimension, steps, the geometry rows P1 … P4).
std::vector<double> bezier_arguments(const curves::FourRows& geometry, int steps);
// The rule's steps + 1 samples of the segment by forward differences, one row after the other.
std::vector<double> bezier_reference_samples(const curves::FourRows& geometry, int steps);
// The first sample of the student's `samples` (steps + 1 rows) farther than 1e-7 of the control
// points' size from the rule's: its index j and why ("sample j = 3 (t = 0.3), value 1 is …").
struct BezierDeparture {
  int sample = 0;
  std::string message;
};
std::optional<BezierDeparture> bezier_departure(const curves::FourRows& geometry, int steps,
                                                const std::vector<double>& samples);

}  // namespace cglab::exercise
