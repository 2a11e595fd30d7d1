// The particles lab with a student's library (docs/exercises.md "Particles"): every frame's step
// also runs the student's euler_step and then bounce on the whole particle array (two batched
// calls in the child process, exercise/student_library.h), checks each particle against cglab's
// step as the grader does (exercise/particles_exercise.h), and — in the student and difference
// views — the simulation goes on from the student's p and v. Lifetimes and re-emission stay
// cglab's (the exercise has no lifetimes). The animated curve's samples come from the student's
// bezier_samples (every segment at the walker's steps in one batched call, again when the curve or
// the t-increment changes), checked against forward differences as the grader checks them. A
// crash, a hang or a NaN leaves the lab on cglab's step (or curve) for the rest of the session, and
// the notes say so. GL-free.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "curves/bezier_curve.h"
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

  // The student's samples of every segment of `curve` at `steps` per segment (t = j / steps),
  // made again only when the curve or `steps` changed.
  void sample_curve(const curves::BezierCurve& curve, int steps);
  // The student's sample j of `segment` (the walker's place), or empty: cglab's walker's value.
  std::span<const double> curve_value(std::size_t segment, int step) const;
  // The first segment and sample index whose value departs from the rule's.
  struct CurveDivergence {
    std::size_t segment = 0;
    int sample = 0;
    std::string message;                  // "segment 2, bezier_samples: sample j = 3 (t = 0.03), value 1 is …"
    std::vector<double> mine, reference;  // that sample's values, the student's and the rule's
  };
  const std::optional<CurveDivergence>& curve_divergence() const { return curve_divergence_; }
  // Whose samples the curve uses: "bezier_samples: yours", or cglab's and why.
  const std::string& curve_note() const { return curve_note_; }

 private:
  // The student's results of `function` for `count` calls (`size` values each: a particle's 7), or nullopt with the
  // note saying why cglab's step is used.
  std::optional<std::vector<double>> call(int function, const std::vector<double>& arguments, std::size_t count,
                                          std::size_t size = 7);

  std::unique_ptr<exercise::StudentLibrary> library_;
  std::vector<std::string> notes_;
  std::string broken_;  // non-empty once the student's code crashed, hung or gave NaN: why
  std::optional<Divergence> divergence_;
  bool used_ = false;
  curves::ValueSets sampled_points_;  // the curve the samples are of
  int sampled_steps_ = 0;
  std::vector<double> samples_;  // segment after segment, steps + 1 rows of `dimension` each
  std::size_t sample_dimension_ = 0;
  std::optional<CurveDivergence> curve_divergence_;
  std::string curve_note_;
};

}  // namespace cglab
