// ParticlesModel's controls: everything the user can change or do in the particles lab, declared
// once (core/controls.h) — the contract's parameters named as `cglab particles run --set` names
// them, the drawing, the curve, the camera, and the teaching views.
#include <algorithm>
#include <string>

#include "core/memory_budget.h"
#include "labs/particles/model/particles_model.h"
#include "particles/particle_parameters.h"

namespace cglab {

void ParticlesModel::declare_controls() {
  particles::ParticleParameters& p = system_->parameters();
  Appearance& a = appearance_;
  controls_.number("dt", &p.dt, 0.0005, 0.05, "time step of explicit Euler").with_log_scale();
  controls_.number("restitution", &p.restitution, 0, 1,
                   "bounce c: v <- v_t - c v_n when a particle moves into an obstacle");
  controls_.number("k1", &k1_, -40, 80,
                   "attractor strength (a = k1 d / r^2); with curve.animate the curve's 7th column scales it, "
                   "k1 x c(t) / mean abs(c): over a loop it averages this value, and 0 switches the attractor off");
  controls_.number("k2", &p.k2, 0, 5, "viscous drag toward the wind velocity");
  controls_.vector3("wind", &p.wind, -6, 6, "wind velocity");
  controls_.vector3("attractor", &p.attractor, -6, 6, "attractor position; animated by the curve's columns 4-6");
  controls_.vector3("emitter", &p.emitter, -6, 6, "emitter position; animated by the curve's columns 1-3");
  controls_.vector3("velocity", &p.velocity, -20, 20, "mean ejection velocity of new particles");
  controls_.number("start_radius", &p.start_radius, 0, 5,
                   "at reset the particles start uniformly in a ball of this radius around the emitter (re-emission: "
                   "at the emitter)");
  controls_.number("velocity_spread", &p.velocity_spread, 0, 5, "ejection velocity spread (radius of a uniform ball)");
  controls_.number("mass", &p.mass, 0.05, 10, "mean mass of new particles (heavier ones feel less drag)")
      .with_log_scale();
  // The slider reaches what the memory budget allows (core/memory_budget.h), at most 10^6.
  const auto most =
      std::min<std::uint64_t>(1000000, memory_budget_count(particles::kParticleBytes + particles::kParticleCsvBytes));
  controls_.integer("count", &count_, 0, static_cast<int>(most), "number of particles");
  controls_.number("near", &p.near, 0, 2, "re-emit particles closer than this to the attractor");
  controls_.number("far", &p.far, 1, 100, "re-emit particles farther than this from the origin");
  controls_.boolean("push_out", &p.push_out, "also move a bouncing particle onto the obstacle's surface");
  controls_.number("turbulence", &p.turbulence, 0, 10,
                   "graduate feature: strength of the swirling ABC-flow wind field (0 = off)");
  controls_.number("turbulence_scale", &p.turbulence_scale, 0.1, 5, "size of the turbulent eddies").with_log_scale();
  controls_.integer("obstacles", &obstacle_count_, 0, kMaxObstacles,
                    "number of spherical obstacles (shift-drag one to move it)");
  for (int i = 0; i < kMaxObstacles; ++i) {
    const std::string name = "obstacle" + std::to_string(i);
    const auto in_use = [this, i] { return i < obstacle_count_; };
    controls_
        .vector3(name + ".center", &obstacles_[static_cast<std::size_t>(i)].center, -kObstacleRange, kObstacleRange,
                 "centre of obstacle " + std::to_string(i))
        .shown_when(in_use);
    controls_
        .number(name + ".radius", &obstacles_[static_cast<std::size_t>(i)].radius, 0.05, 3,
                "radius of obstacle " + std::to_string(i))
        .shown_when(in_use);
  }
  controls_.integer("steps_per_frame", &steps_per_frame_, 1, 20, "simulation steps per drawn frame");
  controls_.integer("threads", &threads_, 0, 64,
                    "worker threads of the update and of the drawing: colours, CPU splat (0 = all cores)");
  controls_.integer("warmup", &warmup_steps_, 0, 5000, "steps run at reset so the stream starts in its steady state");
  controls_.choice(
      "draw", &a.draw_mode, {"lines", "points", "billboards"},
      "lines: motion blur from the position before the step to the one after; points; view-aligned billboards");
  controls_.choice("color", &a.color_by, {"speed", "age"}, "color by speed (legend at the left) or by remaining life");
  controls_.boolean("blend", &a.blending, "additive blending (glowing dense regions)");
  controls_.number("point_size", &a.point_size, 1, 8, "point and line width in pixels");
  controls_.number("billboard_size", &a.billboard_size, 0.005, 0.3, "billboard side in world units").with_log_scale();
  controls_.number("speed_scale", &a.speed_scale, 0.5, 40, "speed at the top of the color legend").with_log_scale();
  controls_.boolean("show_obstacles", &a.show_obstacles, "draw the obstacles");
  controls_.choice("renderer", &a.renderer, {"auto", "gl", "cpu"},
                   "who draws the particles: gl primitives (the reference), the cpu splat layer (fast on software GL), "
                   "or auto: cpu above 16384 particles; cpu needs blend on");
  controls_.boolean("curve.animate", &animate_curve_,
                    "move emitter and attractor along the Bezier curve, and scale k1 by it");
  controls_.boolean("curve.show", &show_curve_,
                    "draw the curve's input points, each segment's four control points and the curve");
  controls_.number("curve.increment", &t_increment_, 0.0005, 0.2, "t-increment per frame along each segment")
      .with_log_scale();
  controls_.choice("curve.method", &curve_method_, {"direct", "forward"},
                   "direct: T*M_B*G_B; forward: forward differences (11.2.9)");
  controls_.boolean("curve.construction", &show_construction_,
                    "teaching view: de Casteljau's construction at the current t drawn on the segment, and in a window "
                    "T*M_B*G_B and the forward-differences table beside direct evaluation");
  controls_
      .integer("inspect.particle", &inspected_, -1, 1000000,
               "teaching view: the particle whose forces, last bounce and trail are shown (-1 none)")
      .changed([this] { inspector_.follow(inspected_); });
  controls_.integer("inspect.trail", &inspector_.trail_length, 2, 2000, "steps of the inspected particle's trail");
  controls_.number("camera.azimuth", &camera_.azimuth_deg, -180, 180, "orbit angle (drag to change)");
  controls_.number("camera.elevation", &camera_.elevation_deg, -89, 89, "orbit height angle (drag to change)");
  controls_.number("camera.distance", &camera_.distance, 2, 60, "camera distance (scroll to change)").with_log_scale();

  controls_.action("pause", "Space", "pause or resume the simulation", [this] { paused_ = !paused_; });
  controls_.action("step", ".", "advance exactly one frame's steps (also while paused)",
                   [this] { single_step_ = true; });
  controls_.action("reset", "r", "re-emit every particle (same seed) and restart the curve", [this] { reset(); });
  controls_.mouse("left-drag", "orbit the camera");
  controls_.mouse("wheel", "move the camera closer or farther");
  controls_.mouse("shift + left-drag on an obstacle", "move the obstacle in the plane facing the camera");
  controls_.mouse("right-click on a particle", "inspect it: forces, velocity split at its last bounce, trail");
  controls_.action("mode", "m", "cycle lines / points / billboards",
                   [this] { appearance_.draw_mode = (appearance_.draw_mode + 1) % 3; });
  controls_.action("colors", "c", "switch coloring by speed / age",
                   [this] { appearance_.color_by = 1 - appearance_.color_by; });
  controls_.action("curve.toggle", "b", "show or hide the curve's inputs and control points",
                   [this] { show_curve_ = !show_curve_; });
  controls_.action("curve.switch", "f", "switch direct evaluation / forward differences",
                   [this] { curve_method_ = 1 - curve_method_; });
  controls_.action("curve.faster", "+", "double the t-increment",
                   [this] { t_increment_ = std::min(0.2, t_increment_ * 2); });
  controls_.action("curve.slower", "-", "halve the t-increment",
                   [this] { t_increment_ = std::max(0.0005, t_increment_ / 2); });
  controls_.action("curve.explain", "e", "show or hide the curve's construction at the current t (teaching view)",
                   [this] { show_construction_ = !show_construction_; });
  controls_.action("inspect.pick", "i", "inspect the first particle about to bounce off an obstacle (teaching view)",
                   [this] {
                     // Before the first frame the particles are not where the warm-up will put them: pick then.
                     if (needs_warmup_)
                       pick_bouncing_ = true;
                     else
                       pick_bouncing();
                   });
  controls_.action("inspect.clear", "I", "stop inspecting a particle", [this] { inspector_.follow(inspected_ = -1); });
  controls_.action("turbulence", "t", "graduate feature on/off: swirling ABC-flow wind field", [this] {
    auto& q = system_->parameters();
    q.turbulence = q.turbulence > 0 ? 0.0 : 6.0;
  });
  controls_
      .action_with_argument("curve.load", "PATH", "read a curve file (one set of values a line, n >= 3)",
                            [this](std::string_view path) { load_curve(std::string(path)); })
      .reads_file()
      .file_chooser({".curve", ".txt"})
      .labelled("Open curve...");
  controls_
      .action_with_argument("curve.save", "PATH", "write the (edited) curve to a file",
                            [this](std::string_view path) { save_curve(std::string(path)); })
      .writes_file()
      .file_chooser({".curve", ".txt"})
      .labelled("Save curve as...");
  controls_
      .action_with_argument("config.load", "PATH",
                            "read a particle config (KEY VALUE... and obstacle CX CY CZ R lines, as particles run "
                            "--config) over the simulation's parameters, and emit the particles again",
                            [this](std::string_view path) { load_config(std::string(path)); })
      .reads_file()
      .file_chooser({".config"})
      .labelled("Open config...");
  controls_
      .action_with_argument("config.save", "PATH",
                            "write the simulation's parameters and obstacles as a particle config",
                            [this](std::string_view path) { save_config(std::string(path)); })
      .writes_file()
      .file_chooser({".config"})
      .labelled("Save config as...");
}

}  // namespace cglab
