// The ray-casting lab with a student's library (docs/exercises.md "Ray casting"): a correct
// student's functions trace the image cglab renders, pixel for pixel; a specular term without the
// shadow test departs first at the pixel (found here from `raytrace explain`'s trees: the first in
// scan order where a light is hidden and its specular term would not be 0) and names illuminate;
// a refraction with n2/n1 departs at the first pixel whose eye ray refracts into the glass; a
// library that crashes, hangs (past the 2 s budget of a row) or returns NaN is reported and the
// lab shows cglab's image.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "labs/raytrace/model/raytrace_model.h"
#include "raytrace/ray_explanation.h"
#include "raytrace/renderer.h"
#include "student_context.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;
using raytrace::RayNode;

// A shiny ball over a shiny floor, the light above and behind: the ball's shadow falls on the
// floor in view, where the floor's specular highlight would be.
constexpr const char* kShadowScene = R"(image 48 36
frustum -0.4 0.4 -0.3 0.3 1
lookat 0 2 6  0 0.5 0  0 1 0
background 0.1 0.1 0.2
ambient 0.2 0.2 0.2
light 0 6 -3  1 1 1
material ball   ka 0.2 0.1 0.1  kd 0.6 0.2 0.2  ks 0.5 0.5 0.5  shininess 20
material floor  ka 0.2 0.2 0.2  kd 0.5 0.5 0.5  ks 0.8 0.8 0.8  shininess 5
sphere 0 1 0  0.8 ball
plane 0 1 0 0 floor
)";

// A glass ball before a wall of two triangles, on a floor.
constexpr const char* kGlassScene = R"(image 40 30
frustum -0.4 0.4 -0.3 0.3 1
lookat 0 1 6  0 1 0  0 1 0
background 0.05 0.05 0.08
ambient 0.25 0.25 0.25
light 2 5 6  0.8 0.8 0.8
material glass  ka 0.02 0.02 0.02  ks 0.6 0.6 0.6  shininess 200  reflect 0.1  transmit 0.85 1.5
material wall   ka 0.5 0.1 0.1  kd 0.6 0.1 0.1
material floor  ka 0.3 0.3 0.25 kd 0.4 0.4 0.35
sphere 0 1 0  1 glass
triangle -4 0 -3   4 0 -3   4 4 -3  wall
triangle -4 0 -3   4 4 -3  -4 4 -3  wall
plane 0 1 0 0 floor
)";

std::string write_scene(const std::string& name, const char* text) {
  const fs::path dir = fs::temp_directory_path() / ("cglab_raytrace_student_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// The lab with `library` on `scene`, traced completely (as cglab shot does).
std::unique_ptr<RaytraceModel> traced(const std::string& library, const std::string& scene) {
  auto model = std::make_unique<RaytraceModel>(student_context(library));
  model->set_offline(true);
  model->controls().invoke("open-scene:" + scene);
  model->update(0);
  EXPECT_TRUE(model->student()->done());
  return model;
}

// Pixel (i, j) of a lab image (RGB8, rows bottom-up).
std::array<std::uint8_t, 3> pixel(const std::vector<std::uint8_t>& image, int width, int i, int j) {
  const std::size_t k = (std::size_t(j) * std::size_t(width) + std::size_t(i)) * 3;
  return {image[k], image[k + 1], image[k + 2]};
}

// Every few pixels of the model's image in `view` are `raytrace explain`'s values of that pixel.
void expect_explained_pixels(RaytraceModel& model, const char* view) {
  model.controls().set("view", view);
  const auto& image = model.image();
  const raytrace::Scene& s = *model.scene();
  for (int j = 0; j < s.camera.height; j += 5)
    for (int i = 0; i < s.camera.width; i += 3)
      ASSERT_EQ(pixel(image, s.camera.width, i, j), raytrace::explain_pixel(s, *model.accelerator(), i, j, 1).value)
          << view << " " << i << "," << j;
}

// Pixels in scan order: from the top row down, left to right.
template <typename Predicate> std::optional<std::pair<int, int>> first_pixel(const raytrace::Scene& scene,
                                                                             const raytrace::Accelerator& accel,
                                                                             Predicate predicate) {
  for (int j = scene.camera.height - 1; j >= 0; --j)
    for (int i = 0; i < scene.camera.width; ++i)
      if (predicate(raytrace::explain_pixel(scene, accel, i, j, 1).samples.front())) return std::pair{i, j};
  return std::nullopt;
}

TEST(RaytraceLabStudent, ACorrectStudentTracesCglabsImage) {
  for (const char* scene : {kShadowScene, kGlassScene}) {
    const auto model = traced("libstudent_raytrace_0.so", write_scene("correct.scene", scene));
    const RaytraceStudent& student = *model->student();
    EXPECT_FALSE(student.divergence()) << student.divergence()->message;
    EXPECT_EQ(student.differing_pixels(), 0u);
    for (const auto& note : student.notes()) EXPECT_NE(note.find(": yours"), std::string::npos) << note;
    // The student view shows the student's colours: those of `raytrace explain` for each pixel.
    expect_explained_pixels(*model, "student");
  }
}

TEST(RaytraceLabStudent, SpecularWithoutTheShadowTestIsMarkedAtTheFirstShadowWithAHighlight) {
  const auto model = traced("libstudent_raytrace_2.so", write_scene("shadow.scene", kShadowScene));
  const raytrace::Scene& scene = *model->scene();
  // Independently: the first pixel whose eye ray's point has a hidden light whose specular term
  // Il ks max(0, R.V)^n would count (beyond the grader's 1e-6).
  const auto expected = first_pixel(scene, *model->accelerator(), [&scene](const RayNode& r) {
    if (!r.hit) return false;
    const auto& m = scene.materials[r.object == 1 ? scene.spheres[0].material : scene.planes[0].material];
    for (const auto& l : r.lights) {
      if (!l.facing || l.visible) continue;
      const Vec3d to_light = normalize(scene.lights[std::size_t(l.index)].position - r.point);
      const Vec3d reflected = r.normal * (2 * dot(r.normal, to_light)) - to_light;
      const double rv = std::max(0.0, dot(reflected, -normalize(r.ray.direction)));
      if (m.ks.x * std::pow(rv, m.shininess) > 1e-6) return true;
    }
    return false;
  });
  ASSERT_TRUE(expected);
  const auto& d = model->student()->divergence();
  ASSERT_TRUE(d);
  EXPECT_EQ(d->i, expected->first);
  EXPECT_EQ(d->j, expected->second);
  EXPECT_NE(d->message.find("illuminate gives"), std::string::npos) << d->message;
  EXPECT_NE(d->message.find("is hidden (shadow)"), std::string::npos) << d->message;
  EXPECT_GT(model->student()->differing_pixels(), 0u);
  // Both trees are there for the view: the eye ray of that pixel, and cglab's shadow ray.
  EXPECT_FALSE(model->divergence_segments(true).empty());
  EXPECT_GT(model->divergence_segments(false).size(), model->divergence_segments(true).size());
  // The difference image marks it yellow (a colour difference), an agreeing pixel dim.
  model->controls().set("view", "difference");
  const auto& image = model->image();
  const auto marked = pixel(image, scene.camera.width, d->i, d->j);
  EXPECT_GT(marked[0], 95);
  EXPECT_EQ(marked[0], marked[1]);
  EXPECT_EQ(marked[2], 0);
}

TEST(RaytraceLabStudent, AWrongRefractionIsMarkedAtTheFirstPixelThatRefracts) {
  const auto model = traced("libstudent_raytrace_3.so", write_scene("glass.scene", kGlassScene));
  const raytrace::Scene& scene = *model->scene();
  // The first eye ray that enters the glass ball not head-on.
  const auto expected = first_pixel(scene, *model->accelerator(), [](const RayNode& r) {
    return r.hit && r.object == 1 && std::abs(dot(normalize(r.ray.direction), r.normal)) < 1 - 1e-9;
  });
  ASSERT_TRUE(expected);
  const auto& d = model->student()->divergence();
  ASSERT_TRUE(d);
  EXPECT_EQ(d->i, expected->first);
  EXPECT_EQ(d->j, expected->second);
  EXPECT_NE(d->message.find("refract"), std::string::npos) << d->message;
  EXPECT_NE(d->message.find("the eye ray at object 1"), std::string::npos) << d->message;
}

TEST(RaytraceLabStudent, ACrashingHangingOrNaNLibraryIsReportedAndTheLabShowsCglabsImage) {
  const std::pair<const char*, const char*> libraries[] = {{"libstudent_misbehaving_1.so", "crashed (signal"},
                                                           {"libstudent_misbehaving_2.so", "did not finish in time"},
                                                           {"libstudent_misbehaving_3.so", "returned NaN"}};
  for (const auto& [library, why] : libraries) {
    const auto model = traced(library, write_scene("crash.scene", kShadowScene));
    const RaytraceStudent& student = *model->student();
    ASSERT_EQ(student.notes().size(), 1u);
    EXPECT_NE(student.notes()[0].find(why), std::string::npos) << student.notes()[0];
    EXPECT_NE(student.notes()[0].find("the lab stays on its own"), std::string::npos);
    EXPECT_FALSE(student.divergence());
    EXPECT_EQ(student.differing_pixels(), 0u);
    for (const char* view : {"student", "reference"}) expect_explained_pixels(*model, view);
  }
}

}  // namespace
}  // namespace cglab
