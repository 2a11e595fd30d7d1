// Assignment 5's exercise on both sides of the child process (docs/exercises.md): the packed
// arguments of euler_step and bounce (include/cglab/exercise.h: the parameters, then the particle),
// and where a student's result departs from particles/particle_step_reference.h, naming the term
// (`the drag … is computed without the wind`) or each obstacle's n, v_n and v_t. The grader
// reports it (grade_particles.cpp, where these are defined); the particles lab marks the particle.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "particles/particle_step_reference.h"

namespace cglab::exercise {

std::vector<double> particle_step_arguments(const particles::ParticleParameters& q,
                                            const particles::ReferenceParticle& s);

// `out` is the student's p, v and mass. euler_step: q without obstacles; bounce: q with dt = 0.
std::optional<std::string> euler_step_departure(const particles::ParticleParameters& q,
                                                const particles::ReferenceParticle& s, const std::vector<double>& out);
std::optional<std::string> bounce_departure(const particles::ParticleParameters& q,
                                            const particles::ReferenceParticle& s, const std::vector<double>& out);

}  // namespace cglab::exercise
