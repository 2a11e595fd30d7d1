// The particles lab through a real (headless) GL context: the `particles` debug group wraps the
// particle drawing, a particle is drawn where the simulation put it (projected with the matrices
// read back from GL), and the lines mode draws the motion-blur segment from the position before
// the step to the one after, which the points mode does not.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "core/image.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "labs/particles/model/particles_model.h"
#include "labs/particles/particles_view.h"
#include "support/lab_under_test.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

constexpr int kW = 320, kH = 240;

// The lab's model and its view, set up in the test's GL context.
using Particles = testing::LabUnderTest<ParticlesModel, ParticlesView>;

class ParticlesLab : public ::testing::Test {
 protected:
  ParticlesLab() : context_(kW, kH) {}
  gl::HeadlessContext context_;
};

// One particle flying along +x at constant velocity from the emitter (start_radius=0): no forces,
// no obstacles, no re-emission.
std::unique_ptr<Particles> single_particle_lab(const std::string& draw, double dt, double speed) {
  auto lab = std::make_unique<Particles>(test_lab_context());
  for (const std::string& s :
       {std::string("curve.animate=false"), std::string("obstacles=0"), std::string("count=1"), std::string("warmup=0"),
        std::string("k1=0"), std::string("k2=0"), std::string("velocity_spread=0"), std::string("start_radius=0"),
        std::string("blend=false"), std::string("point_size=6"), std::string("emitter=-1,0.8,0"),
        std::string("draw=") + draw, std::string("dt=") + std::to_string(dt),
        std::string("velocity=") + std::to_string(speed) + ",0,0"})
    lab->model.controls().set(s);
  return lab;
}

struct Frame {
  Image image;
  Mat4d modelview, projection;
};

Frame run_frames(Particles& lab, int frames) {
  Frame f;
  for (int i = 0; i < frames; ++i) {
    lab.model.update(1.0 / 60.0);
    glViewport(0, 0, kW, kH);
    lab.view.draw(kW, kH);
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

TEST_F(ParticlesLab, DrawsTheParticleWhereTheSimulationPutIt) {
  auto lab = single_particle_lab("points", 0.02, 3.0);
  const Frame f = run_frames(*lab, 30);
  // 30 explicit Euler steps at constant velocity: p = e + 30·dt·v.
  const Vec3d expected{-1 + 30 * 0.02 * 3.0, 0.8, 0};
  EXPECT_GT(brightest_near(f.image, project(f, expected), 2), 200);
  // Where it started (beside the emitter marker) and halfway there, nothing of it remains.
  EXPECT_LT(brightest_near(f.image, project(f, {-1 + 15 * 0.02 * 3.0, 0.8, 0}), 1), 100);
}

TEST_F(ParticlesLab, LinesModeDrawsTheMotionBlurSegmentPointsModeDoesNot) {
  // dt·v = 1 unit per frame: the segment of the last step runs from x = 1 to x = 2.
  for (const std::string mode : {"lines", "points"}) {
    auto lab = single_particle_lab(mode, 0.05, 20.0);
    const Frame f = run_frames(*lab, 3);  // after 3 steps: x = -1 + 3 = 2
    const int middle = brightest_near(f.image, project(f, {1.5, 0.8, 0}), 1);
    EXPECT_GT(brightest_near(f.image, project(f, {2.0, 0.8, 0}), 2), 150) << mode;
    if (mode == "lines")
      EXPECT_GT(middle, 100);
    else
      EXPECT_LT(middle, 100);
  }
}

std::vector<std::string> g_groups;
void GLAPIENTRY record_group(GLenum, GLenum type, GLuint, GLenum, GLsizei length, const GLchar* message, const void*) {
  if (type == GL_DEBUG_TYPE_PUSH_GROUP)
    g_groups.emplace_back(message, length >= 0 ? static_cast<std::size_t>(length) : std::string(message).size());
}

TEST_F(ParticlesLab, ParticlesDebugGroupWrapsTheParticles) {
  auto lab = std::make_unique<Particles>(test_lab_context());
  lab->model.controls().set("count=100");
  lab->model.controls().set("warmup=0");
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(record_group, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  g_groups.clear();
  for (const std::string mode : {"lines", "points", "billboards"}) {
    lab->model.controls().set("draw=" + mode);
    run_frames(*lab, 1);
  }
  glDebugMessageCallback(nullptr, nullptr);
  glDisable(GL_DEBUG_OUTPUT);
  EXPECT_EQ(std::count(g_groups.begin(), g_groups.end(), "particles"), 3);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// The CPU splat layer (splat_layer.h) against the GL reference, per draw mode, on the same
// simulated frames. They cannot agree bit for bit — the layer rasterises a line's fragments at pixel
// centres where llvmpipe snaps vertices to its sub-pixel grid and applies its diamond-exit rule, so
// on short segments some fragments move to a neighbouring pixel and take a colour from another
// point of the alpha ramp (same fragment count on average, but lines come out a few per cent
// brighter: measured +6.4 % here, +2.7 % at 1280×720 and 100,000 particles); points and billboards
// agree to < 1 %. The additive sums commute, so the picture as a whole must agree: mean brightness
// within 10 %, and under 6 % of the pixels differing by more than 48 in any channel (measured:
// lines 4.1 %, points and billboards < 0.5 %). A frame one step later fails the second bound.
struct Comparison {
  double mean_a = 0, mean_b = 0, far_fraction = 0;
};
Comparison compare(const Image& a, const Image& b) {
  Comparison c;
  std::size_t far = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      int worst = 0;
      for (int k = 0; k < 3; ++k) {
        c.mean_a += a.at(x, y)[k], c.mean_b += b.at(x, y)[k];
        worst = std::max(worst, std::abs(a.at(x, y)[k] - b.at(x, y)[k]));
      }
      if (worst > 48) ++far;
    }
  c.mean_a /= 3.0 * kW * kH, c.mean_b /= 3.0 * kW * kH;
  c.far_fraction = static_cast<double>(far) / (kW * kH);
  return c;
}

Image render_with(const std::string& renderer, const std::string& mode, int frames) {
  auto lab = std::make_unique<Particles>(test_lab_context());
  for (const std::string& s : {std::string("count=20000"), std::string("warmup=100"), std::string("draw=") + mode,
                               std::string("renderer=") + renderer})
    lab->model.controls().set(s);
  Image image = run_frames(*lab, frames).image;
  return image;
}

TEST_F(ParticlesLab, SplatLayerMatchesTheGlReference) {
  for (const std::string mode : {"lines", "points", "billboards"}) {
    const Image gl = render_with("gl", mode, 4), cpu = render_with("cpu", mode, 4);
    const Comparison c = compare(gl, cpu);
    EXPECT_GT(c.mean_a, 12.0) << mode << ": the particles must show";  // background alone ≈ 6
    EXPECT_NEAR(c.mean_b / c.mean_a, 1.0, 0.10) << mode;
    EXPECT_LT(c.far_fraction, 0.06) << mode;
    // The same comparison tells frames one step apart from each other.
    const Comparison shifted = compare(gl, render_with("cpu", mode, 5));
    EXPECT_GT(shifted.far_fraction, 2 * c.far_fraction + 0.002) << mode;
  }
}

TEST_F(ParticlesLab, AutoRendererSplatsAboveTheThreshold) {
  auto lab = std::make_unique<Particles>(test_lab_context());
  lab->model.controls().set("warmup=0");
  lab->model.controls().set("count=" + std::to_string(ParticlesModel::kSplatAbove));
  run_frames(*lab, 1);
  EXPECT_NE(lab->model.status().find("gl primitives"), std::string::npos) << lab->model.status();
  lab->model.controls().set("count=" + std::to_string(ParticlesModel::kSplatAbove + 1));
  run_frames(*lab, 1);
  EXPECT_NE(lab->model.status().find("cpu splat"), std::string::npos) << lab->model.status();
  lab->model.controls().set("blend=false");  // the layer only adds: other blending goes to GL
  run_frames(*lab, 1);
  EXPECT_NE(lab->model.status().find("gl primitives"), std::string::npos) << lab->model.status();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// k1 is a live control while the curve animates it. The curve's 7th column scales the
// user's k1: after F frames the walker is at t = F/250 of segment 0 (curve.increment 0.004), where
// the contract's segment gives c(t) from the asset's first three k1 values (30, 15, 45), and the
// simulated k1 is k1 · c(t) / mean|c_i| (mean of 30 15 45 25 40 20). k1 = 0 and k1 = 80 then
// simulate, and draw, differently.
TEST_F(ParticlesLab, CurveScalesTheUsersK1SoTheControlStaysLive) {
  constexpr int kFrames = 30;
  const double t = kFrames / 250.0, s = 1 - t;
  const double m0 = (30 + 15) / 2.0, m1 = (15 + 45) / 2.0;
  const double c = s * s * s * m0 + 3 * s * s * t * (m0 / 3 + 2 * 15 / 3.0) + 3 * s * t * t * (m1 / 3 + 2 * 15 / 3.0) +
                   t * t * t * m1;
  const double mean = (30 + 15 + 45 + 25 + 40 + 20) / 6.0;
  std::vector<Image> images;
  for (const double k1 : {0.0, 80.0}) {
    auto lab = std::make_unique<Particles>(test_lab_context());
    for (const std::string& a :
         {std::string("count=3000"), std::string("warmup=50"), std::string("renderer=gl"), "k1=" + std::to_string(k1)})
      lab->model.controls().set(a);
    images.push_back(run_frames(*lab, kFrames).image);
    EXPECT_NEAR(lab->model.system().parameters().k1, k1 * c / mean, 1e-9) << "k1=" << k1;
    EXPECT_EQ(lab->model.controls().find_parameter("k1")->value(),
              format_number(k1));  // the control keeps the user's value
  }
  EXPECT_NE(images[0].pixels, images[1].pixels);
}

TEST_F(ParticlesLab, DeclaresTheContractKeysAndTheActions) {
  const ParticlesModel model(test_lab_context());
  for (const char* key : {"dt", "restitution", "k1", "k2", "wind", "attractor", "emitter", "count", "near", "far"})
    EXPECT_NE(model.controls().find_parameter(key), nullptr) << key;
  for (const char* action : {"pause", "step", "reset", "curve.toggle", "curve.switch"})
    EXPECT_NE(model.controls().find_action(action), nullptr) << action;
}

}  // namespace
}  // namespace cglab
