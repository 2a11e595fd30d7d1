// The particles battery (Assignment 5): one Euler step (attraction and drag with wind from the
// old state, then p and v) and the obstacle bounces, against particles/particle_step_reference.h
// (to 1e-9 relative; the bounce alone is the reference step with dt = 0); Bézier samples by
// forward differences against curves/forward_differences.h, to 1e-7 relative (the tolerance
// forward differences keep against direct evaluation at 1000 steps). The report names the
// particle's term that differs.
#include <any>
#include <cmath>
#include <string>
#include <vector>

#include "curves/bezier_curve.h"
#include "curves/forward_differences.h"
#include "exercise/grader.h"
#include "exercise/particles_exercise.h"
#include "particles/particle_step_reference.h"

namespace cglab::exercise {
namespace {

using particles::ParticleParameters;
using particles::ReferenceParticle;

constexpr double kStateTolerance = 1e-9;
constexpr double kCurveTolerance = 1e-7;

void put(std::vector<double>& out, const Vec3d& v) { out.insert(out.end(), {v.x, v.y, v.z}); }
Vec3d get3(const std::vector<double>& v, std::size_t at) { return {v[at], v[at + 1], v[at + 2]}; }
bool close3(const Vec3d& a, const Vec3d& b, double tolerance) {
  return close_enough(a.x, b.x, tolerance) && close_enough(a.y, b.y, tolerance) && close_enough(a.z, b.z, tolerance);
}

ParticleParameters parameters(double dt, double k1, double k2, double restitution, Vec3d wind, Vec3d attractor,
                              std::vector<particles::Obstacle> obstacles) {
  ParticleParameters q;
  q.dt = dt, q.k1 = k1, q.k2 = k2, q.restitution = restitution, q.wind = wind, q.attractor = attractor;
  q.turbulence = 0;
  q.obstacles = std::move(obstacles);
  return q;
}

}  // namespace

std::vector<double> particle_step_arguments(const ParticleParameters& q, const ReferenceParticle& s) {
  std::vector<double> a = {q.dt, q.k1, q.k2, q.restitution};
  put(a, q.wind);
  put(a, q.attractor);
  a.push_back(double(q.obstacles.size()));
  for (const auto& o : q.obstacles) put(a, o.center), a.push_back(o.radius);
  put(a, s.p);
  put(a, s.v);
  a.push_back(s.mass);
  return a;
}

namespace {

std::string particle_text(const ReferenceParticle& s) {
  return "the particle at p = " + vec_text(s.p) + " with v = " + vec_text(s.v) + ", m = " + number_text(s.mass);
}

}  // namespace

std::optional<std::string> euler_step_departure(const ParticleParameters& q, const ReferenceParticle& s,
                                                const std::vector<double>& out) {
  const Vec3d p = get3(out, 0), v = get3(out, 3);
  const particles::StepExplanation e = particles::explain_step(q, s);
  const Vec3d attraction = e.attraction / s.mass, drag = e.drag / s.mass;
  if (!close3(p, e.after.p, kStateTolerance))
    return particle_text(s) + ": p after the step is " + vec_text(p) +
           ", the rule gives p + dt v = " + vec_text(e.after.p) + " (the old v)";
  if (!close3(v, e.after.v, kStateTolerance)) {
    const Vec3d a = (v - s.v) / q.dt;  // the acceleration the student's v implies
    const double r = e.r, k2m = q.k2 / s.mass;
    // The usual mistakes, each a term computed another way; the first that explains a names it.
    const struct {
      Vec3d a;
      std::string term;
    } mistakes[] = {
        {attraction - s.v * k2m, "the drag -(k2/m)(v - v_wind) = " + vec_text(drag) +
                                     " is computed without the wind (v_wind = " + vec_text(e.wind) + ")"},
        {attraction - (s.v + e.wind) * k2m,
         "the drag -(k2/m)(v - v_wind) = " + vec_text(drag) + " has the wind's sign turned"},
        {attraction + e.drag, "the drag -(k2/m)(v - v_wind) = " + vec_text(drag) + " is not divided by the mass"},
        {(r > 0 ? e.to_attractor * (q.k1 / (r * r)) : Vec3d{}) + drag,
         "the attraction k1 d/r^2 = " + vec_text(attraction) + " uses d = attractor - p, not the unit vector"},
        {e.attraction + drag, "the attraction k1 d/r^2 = " + vec_text(attraction) + " is multiplied by the mass"},
    };
    std::string term = "a = k1 d/r^2 - (k2/m)(v - v_wind) = " + vec_text(attraction) + " + " + vec_text(drag) +
                       ", the student's a = " + vec_text(a);
    for (const auto& m : mistakes)
      if (close3(a, m.a, 1e-6)) {
        term = m.term;
        break;
      }
    return particle_text(s) + ": v after the step is " + vec_text(v) + ", the rule gives " + vec_text(e.after.v) +
           ": " + term;
  }
  if (!close_enough(out[6], s.mass, 0)) return particle_text(s) + ": the step changed the mass";
  return std::nullopt;
}

std::optional<std::string> bounce_departure(const ParticleParameters& q, const ReferenceParticle& s,
                                            const std::vector<double>& out) {
  const Vec3d p = get3(out, 0), v = get3(out, 3);
  const particles::StepExplanation e = particles::explain_step(q, s);
  std::string why;
  for (const auto& b : e.bounces)
    why += (why.empty() ? "" : "; ") + std::string("obstacle ") + std::to_string(b.obstacle) +
           ": n = " + vec_text(b.normal) + ", v_n = " + vec_text(b.v_n) + ", v_t = " + vec_text(b.v_t) +
           ", v_t - c v_n = " + vec_text(b.v_out);
  if (why.empty()) why = "no obstacle applies (|p - c| >= R or v . n >= 0)";
  if (!close3(p, e.after.p, kStateTolerance))
    return particle_text(s) + ": bounce moved p to " + vec_text(p) + ", the rule leaves it: " + why;
  if (!close3(v, e.after.v, kStateTolerance))
    return particle_text(s) + ": v after the obstacles is " + vec_text(v) + ", the rule gives " + vec_text(e.after.v) +
           ": " + why;
  return std::nullopt;
}

std::vector<double> bezier_arguments(const curves::FourRows& geometry, int steps) {
  std::vector<double> arguments = {double(geometry[0].size()), double(steps)};
  for (const auto& row : geometry) arguments.insert(arguments.end(), row.begin(), row.end());
  return arguments;
}

std::vector<double> bezier_reference_samples(const curves::FourRows& geometry, int steps) {
  const std::size_t dimension = geometry[0].size();
  curves::FourRows coefficients;
  for (std::size_t r = 0; r < 4; ++r) {
    coefficients[r].assign(dimension, 0.0);
    for (std::size_t k = 0; k < 4; ++k)
      for (std::size_t d = 0; d < dimension; ++d) coefficients[r][d] += curves::kBezierBasis[r][k] * geometry[k][d];
  }
  curves::ForwardDifferences differences;
  differences.start(coefficients, steps);
  std::vector<double> samples;
  for (int j = 0; j <= steps; ++j) {
    const auto value = differences.value();
    samples.insert(samples.end(), value.begin(), value.end());
    if (j < steps) differences.advance();
  }
  return samples;
}

std::optional<BezierDeparture> bezier_departure(const curves::FourRows& geometry, int steps,
                                                const std::vector<double>& out) {
  const std::size_t dimension = geometry[0].size();
  double scale = 1;
  for (const auto& row : geometry)
    for (double v : row) scale = std::max(scale, std::abs(v));
  const std::vector<double> want = bezier_reference_samples(geometry, steps);
  for (int j = 0; j <= steps; ++j)
    for (std::size_t d = 0; d < dimension; ++d) {
      const std::size_t k = std::size_t(j) * dimension + d;
      const double got = out[k];
      if (!(std::abs(got - want[k]) <= kCurveTolerance * scale))
        return BezierDeparture{j, "sample j = " + std::to_string(j) + " (t = " + number_text(double(j) / steps) +
                                      "), value " + std::to_string(d) + " is " + number_text(got) +
                                      ", the rule gives Q(t) = " + number_text(want[k]) +
                                      (j == 0 ? " (f0 = d = P1)" : "")};
    }
  return std::nullopt;
}

namespace {

void check_step(StudentCalls& student, ParticleParameters q, const ReferenceParticle& s) {
  q.obstacles.clear();  // the step alone; bounce is its own function
  const auto out = student.call("euler_step", particle_step_arguments(q, s));
  if (auto departure = euler_step_departure(q, s, out)) throw CaseFailure{*departure};
}

void check_bounce(StudentCalls& student, ParticleParameters q, const ReferenceParticle& s) {
  q.dt = 0;  // the reference step with no motion: only the obstacles act
  const auto out = student.call("bounce", particle_step_arguments(q, s));
  if (auto departure = bounce_departure(q, s, out)) throw CaseFailure{*departure};
}

void check_bezier(StudentCalls& student, const curves::FourRows& geometry, int steps) {
  const auto out = student.call("bezier_samples", bezier_arguments(geometry, steps));
  if (auto departure = bezier_departure(geometry, steps, out)) throw CaseFailure{departure->message};
}

void add_step(std::vector<GradeCase>& cases, std::string name, ParticleParameters q, ReferenceParticle s) {
  cases.push_back({std::move(name), 1, [q, s](StudentCalls& c) { check_step(c, q, s); }});
}
void add_bounce(std::vector<GradeCase>& cases, std::string name, ParticleParameters q, ReferenceParticle s) {
  cases.push_back({std::move(name), 1, [q, s](StudentCalls& c) { check_bounce(c, q, s); }});
}
void add_bezier(std::vector<GradeCase>& cases, std::string name, curves::FourRows g, int steps) {
  cases.push_back({std::move(name), 1, [g, steps](StudentCalls& c) { check_bezier(c, g, steps); }});
}

ReferenceParticle particle(Vec3d p, Vec3d v, double mass) { return {p, v, mass, 100}; }

void spec_cases(std::vector<GradeCase>& cases) {
  const Vec3d attractor{2, 1.5, 0};
  const auto calm = parameters(0.02, 30, 0.3, 0.6, {0, 0, 0}, attractor, {});
  const auto windy = parameters(0.02, 30, 0.3, 0.6, {0.5, 0, 0}, attractor, {});
  add_step(cases, "step 1 (the lab's defaults, no wind)", calm, particle({-2, 0, 0}, {2.5, 3, 0}, 1));
  add_step(cases, "step 2 (wind along x)", windy, particle({-2, 0, 0}, {2.5, 3, 0}, 1));
  add_step(cases, "step 3 (a heavy particle near the attractor, wind along -z)",
           parameters(0.05, 30, 0.8, 0.6, {0, 0, -1}, attractor, {}), particle({1.6, 1.2, 0.3}, {0, -1, 0.5}, 3));
  add_step(cases, "step 4 (drag only: k1 = 0)", parameters(0.1, 0, 0.5, 0.6, {1, 0.5, 0}, attractor, {}),
           particle({0, 0, 0}, {0, 0, 0}, 0.5));
  const std::vector<particles::Obstacle> ball = {{{0, 0, 0}, 1}};
  const auto bouncy = parameters(0.02, 30, 0.3, 0.6, {0, 0, 0}, attractor, ball);
  add_bounce(cases, "bounce 1 (inside, moving in)", bouncy, particle({0.6, 0.5, 0}, {-1, -0.2, 0.3}, 1));
  add_bounce(cases, "bounce 2 (inside, moving out: no bounce)", bouncy, particle({0.6, 0.5, 0}, {1, 0.2, 0}, 1));
  add_bounce(cases, "bounce 3 (outside: no bounce)", bouncy, particle({1.5, 0, 0}, {-1, 0, 0}, 1));
  add_bounce(cases, "bounce 4 (two obstacles, in order)",
             parameters(0.02, 30, 0.3, 0.5, {0, 0, 0}, attractor, {{{0, 0, 0}, 1}, {{1, 0, 0}, 1}}),
             particle({0.5, 0.3, 0}, {-0.2, -1, 0}, 1));
  add_bounce(cases, "bounce 5 (restitution 1)", parameters(0.02, 30, 0.3, 1, {0, 0, 0}, attractor, ball),
             particle({0, -0.9, 0.1}, {0.3, 2, 0}, 1));
  add_bezier(cases, "bezier 1 (3 values, 10 steps)", {{{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, 1}}}, 10);
  add_bezier(cases, "bezier 2 (one value, one step)", {{{1}, {5}, {-2}, {3}}}, 1);
  add_bezier(cases, "bezier 3 (2 values, 1000 steps)", {{{-1, 2}, {0.5, 3}, {2, -1}, {3, 0.5}}}, 1000);
}

Vec3d random_vec(Rng& rng, double size) {
  return {rng.uniform(-size, size), rng.uniform(-size, size), rng.uniform(-size, size)};
}

void random_cases(std::vector<GradeCase>& cases, Rng& rng) {
  for (int i = 1; i <= 6; ++i) {
    const auto q = parameters(rng.uniform(0.005, 0.05), rng.uniform(0, 50), rng.uniform(0, 1), 0.6,
                              i % 3 == 0 ? Vec3d{} : random_vec(rng, 1), random_vec(rng, 3), {});
    add_step(cases, "random step " + std::to_string(i), q,
             particle(q.attractor + random_vec(rng, 2) + Vec3d{0.5, 0, 0}, random_vec(rng, 3), rng.uniform(0.5, 2)));
  }
  for (int i = 1; i <= 4; ++i) {
    const particles::Obstacle o{random_vec(rng, 2), rng.uniform(0.5, 1.5)};
    const Vec3d inside = o.center + random_vec(rng, 0.5) * o.radius;
    add_bounce(cases, "random bounce " + std::to_string(i),
               parameters(0.02, 30, 0.3, rng.uniform(0, 1), {}, {2, 1.5, 0}, {o}),
               particle(inside, random_vec(rng, 3), 1));
  }
  for (int i = 1; i <= 2; ++i) {
    curves::FourRows g;
    for (auto& row : g) row = {rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5)};
    add_bezier(cases, "random bezier " + std::to_string(i), g, int(rng.integer(2, 200)));
  }
}

// What the earlier lines of a case file set: the parameters and obstacles for the next lines.
struct FileParameters {
  ParticleParameters q = parameters(0.02, 30, 0.3, 0.6, {0, 0, 0}, {2, 1.5, 0}, {});
};

Vec3d line_vec(const CaseLine& line, std::size_t at) {
  return {line.number(at), line.number(at + 1), line.number(at + 2)};
}

bool file_case(std::vector<GradeCase>& cases, const CaseLine& line) {
  if (!std::any_cast<FileParameters>(&line.file_state)) line.file_state = FileParameters{};
  ParticleParameters& q = std::any_cast<FileParameters>(&line.file_state)->q;
  const std::string k(line.keyword());
  if (k == "set") {
    if (line.count < 3) line.expect(3, "set KEY VALUE...");
    const std::string key(line.line.tokens[1]);
    if (key == "wind" || key == "attractor") {
      line.expect(5, "set wind|attractor X Y Z");
      (key == "wind" ? q.wind : q.attractor) = line_vec(line, 2);
    } else if (key == "dt" || key == "k1" || key == "k2" || key == "restitution") {
      line.expect(3, "set dt|k1|k2|restitution VALUE");
      const double v = line.number(2);
      if (v < 0 || (key == "dt" && v == 0)) line.input.fail(line.line.number, key + " must be > 0");
      (key == "dt" ? q.dt : key == "k1" ? q.k1 : key == "k2" ? q.k2 : q.restitution) = v;
    } else {
      line.input.fail(line.line.number,
                      "unknown parameter " + quote_token(key) + " (expected: dt k1 k2 restitution wind attractor)");
    }
    return true;
  }
  if (k == "obstacle") {
    line.expect(5, "obstacle CX CY CZ R");
    if (!(line.number(4) > 0)) line.input.fail(line.line.number, "the radius must be > 0");
    q.obstacles.push_back({line_vec(line, 1), line.number(4)});
    return true;
  }
  if (k == "clear-obstacles") return line.expect(1, "clear-obstacles"), q.obstacles.clear(), true;
  if (k == "step" || k == "bounce") {
    line.expect(8, "step|bounce PX PY PZ VX VY VZ MASS");
    if (!(line.number(7) > 0)) line.input.fail(line.line.number, "the mass must be > 0");
    const auto s = particle(line_vec(line, 1), line_vec(line, 4), line.number(7));
    if (k == "step")
      add_step(cases, line.where() + " step", q, s);
    else
      add_bounce(cases, line.where() + " bounce", q, s);
    return true;
  }
  if (k == "bezier") {
    if (line.count < 3) line.expect(3, "bezier STEPS DIMENSION P1 P2 P3 P4");
    const int steps = int(line.integer(1, 1, 100000)), dimension = int(line.integer(2, 1, 16));
    line.expect(3 + 4 * std::size_t(dimension), "bezier STEPS DIMENSION P1 P2 P3 P4 (each DIMENSION values)");
    curves::FourRows g;
    for (std::size_t r = 0; r < 4; ++r)
      for (std::size_t d = 0; d < std::size_t(dimension); ++d)
        g[r].push_back(line.number(3 + r * std::size_t(dimension) + d));
    add_bezier(cases, line.where() + " bezier", g, steps);
    return true;
  }
  return false;
}

}  // namespace

const LabBattery& particles_battery() {
  static const LabBattery battery{spec_cases, random_cases, file_case,
                                  "set obstacle clear-obstacles step bounce bezier"};
  return battery;
}

}  // namespace cglab::exercise
