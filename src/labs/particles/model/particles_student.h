// The particles lab with a student's library (docs/exercises.md "Particles"): every frame's step
// also runs the student's euler_step and then bounce on the whole particle array (two batched
// calls in the child process, exercise/student_library.h), checks each particle against cglab's
// step as the grader does (exercise/particles_exercise.h), and — in the student and difference
// views — the simulation goes on from the student's p and v. Lifetimes and re-emission stay
// cglab's (the exercise has no lifetimes). A crash, a hang or a NaN leaves the lab on cglab's step
// for the rest of the session, and the notes say so. GL-free.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "exercise/student_library.h"
#include "particles/particle_parameters.h"
#include "particles/particle_state.h"

namespace cglab {

class ParticlesStudent {
 public:
  ParticlesStudent(const std::string& library, const std::string& runner);

  // The first particle (by index) whose step departs from cglab's, in the last step checked.
  struct Divergence {
    std::size_t particle = 0;
    std::string function;  // "euler_step" or "bounce"
    std::string message;   // the grader's words: the particle, the term that differs
  };

  // After cglab stepped `before` into `after` with `q`: the student's step of every particle that
  // was not re-emitted (`emitted`, ascending) replaces cglab's p and v in `after`.
  void step(const particles::ParticleParameters& q, const particles::ParticleState& before,
            particles::ParticleState& after, std::span<const std::uint32_t> emitted);

  // Per function, whose the simulation uses and why ("euler_step: yours", "bounce: cglab's …").
  const std::vector<std::string>& notes() const { return notes_; }
  const std::optional<Divergence>& divergence() const { return divergence_; }
  // Whether the last step used the student's p and v.
  bool used() const { return used_; }

 private:
  // The student's results of `function` for every particle (7 values each), or nullopt with the
  // note saying why cglab's step is used.
  std::optional<std::vector<double>> call(int function, const std::vector<double>& arguments, std::size_t count);

  std::unique_ptr<exercise::StudentLibrary> library_;
  std::vector<std::string> notes_;
  std::string broken_;  // non-empty once the student's code crashed, hung or gave NaN: why
  std::optional<Divergence> divergence_;
  bool used_ = false;
};

}  // namespace cglab
