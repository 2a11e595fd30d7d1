// The particles lab through a real (headless) GL context: the `particles` debug group wraps the
// particle drawing, a particle is drawn where the simulation put it (projected with the matrices
// read back from GL), and the lines mode draws the motion-blur segment from the position before
// the step to the one after, which the points mode does not.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/image.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "labs/particles/particles_lab.h"

namespace cglab {
namespace {

constexpr int kW = 320, kH = 240;

class particles_lab : public ::testing::Test {
 protected:
  particles_lab() : context_(kW, kH) {}
  gl::HeadlessContext context_;
};

// One particle flying along +x at constant velocity: no forces, no obstacles, no re-emission.
std::unique_ptr<Lab> single_particle_lab(const std::string& draw, double dt, double speed) {
  auto lab = make_particles_lab();
  lab->setup();
  for (const std::string& s : {std::string("curve.animate=false"), std::string("obstacles=0"), std::string("count=1"),
                               std::string("warmup=0"), std::string("k1=0"), std::string("k2=0"), std::string("velocity_spread=0"),
                               std::string("blend=false"), std::string("point_size=6"), std::string("emitter=-1,0.8,0"),
                               std::string("draw=") + draw, std::string("dt=") + std::to_string(dt),
                               std::string("velocity=") + std::to_string(speed) + ",0,0"})
    lab->controls().set(s);
  return lab;
}

struct Frame {
  Image image;
  Mat4d modelview, projection;
};

Frame run_frames(Lab& lab, int frames) {
  Frame f;
  for (int i = 0; i < frames; ++i) {
    lab.update(1.0 / 60.0);
    glViewport(0, 0, kW, kH);
    lab.draw(kW, kH);
  }
  glFinish();
  f.modelview = gl::current_modelview();
  f.projection = gl::current_projection();
  f.image = gl::read_pixels(kW, kH);
  return f;
}

// Pixel (x from the left, y from the bottom) of a world point.
std::pair<int, int> project(const Frame& f, const Vec3d& p) {
  const Vec4d clip = f.projection * (f.modelview * Vec4d{p, 1.0});
  return {static_cast<int>((clip.x / clip.w + 1) / 2 * kW), static_cast<int>((clip.y / clip.w + 1) / 2 * kH)};
}

int brightness(const Image& image, int x, int y) {
  const std::uint8_t* px = image.at(x, kH - 1 - y);
  return px[0] + px[1] + px[2];
}

// The brightest pixel within r of (x, y): robust to rasterisation's half-pixel rules.
int brightest_near(const Image& image, std::pair<int, int> at, int r) {
  int best = 0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) best = std::max(best, brightness(image, at.first + dx, at.second + dy));
  return best;
}

TEST_F(particles_lab, DrawsTheParticleWhereTheSimulationPutIt) {
  auto lab = single_particle_lab("points", 0.02, 3.0);
  const Frame f = run_frames(*lab, 30);
  // 30 explicit Euler steps at constant velocity: p = e + 30·dt·v.
  const Vec3d expected{-1 + 30 * 0.02 * 3.0, 0.8, 0};
  EXPECT_GT(brightest_near(f.image, project(f, expected), 2), 200);
  // Where it started (beside the emitter marker) and halfway there, nothing of it remains.
  EXPECT_LT(brightest_near(f.image, project(f, {-1 + 15 * 0.02 * 3.0, 0.8, 0}), 1), 100);
  lab->teardown();
}

TEST_F(particles_lab, LinesModeDrawsTheMotionBlurSegmentPointsModeDoesNot) {
  // dt·v = 1 unit per frame: the segment of the last step runs from x = 1 to x = 2.
  for (const std::string mode : {"lines", "points"}) {
    auto lab = single_particle_lab(mode, 0.05, 20.0);
    const Frame f = run_frames(*lab, 3);  // after 3 steps: x = -1 + 3 = 2
    const int middle = brightest_near(f.image, project(f, {1.5, 0.8, 0}), 1);
    EXPECT_GT(brightest_near(f.image, project(f, {2.0, 0.8, 0}), 2), 150) << mode;
    if (mode == "lines") EXPECT_GT(middle, 100);
    else EXPECT_LT(middle, 100);
    lab->teardown();
  }
}

std::vector<std::string> g_groups;
void GLAPIENTRY record_group(GLenum, GLenum type, GLuint, GLenum, GLsizei length, const GLchar* message, const void*) {
  if (type == GL_DEBUG_TYPE_PUSH_GROUP) g_groups.emplace_back(message, length >= 0 ? static_cast<std::size_t>(length) : std::string(message).size());
}

TEST_F(particles_lab, ParticlesDebugGroupWrapsTheParticles) {
  auto lab = make_particles_lab();
  lab->setup();
  lab->controls().set("count=100");
  lab->controls().set("warmup=0");
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(record_group, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  g_groups.clear();
  for (const std::string mode : {"lines", "points", "billboards"}) {
    lab->controls().set("draw=" + mode);
    run_frames(*lab, 1);
  }
  glDebugMessageCallback(nullptr, nullptr);
  glDisable(GL_DEBUG_OUTPUT);
  EXPECT_EQ(std::count(g_groups.begin(), g_groups.end(), "particles"), 3);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  lab->teardown();
}

TEST_F(particles_lab, DeclaresTheContractKeysAndTheActions) {
  auto lab = make_particles_lab();
  for (const char* key : {"dt", "restitution", "k1", "k2", "wind", "attractor", "emitter", "count", "near", "far"})
    EXPECT_NE(lab->controls().find_parameter(key), nullptr) << key;
  for (const char* action : {"pause", "step", "reset", "curve.toggle", "curve.switch"})
    EXPECT_NE(lab->controls().find_action(action), nullptr) << action;
}

}  // namespace
}  // namespace cglab
