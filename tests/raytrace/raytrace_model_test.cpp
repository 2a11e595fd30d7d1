// The ray-tracing lab's GL-free model (labs/raytrace/model), without EGL: scenes
// come from the context's scene folders, the drag follows the one orbit rule (0.4°/px), offline it
// renders the picture of `raytrace render`, and the pixel inspector explains a
// pixel exactly as `cglab raytrace explain` prints it (run as a separate process), its value is the
// rendered pixel and the sum of its terms, and its ray tree starts at the eye through that pixel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "core/error.h"
#include "core/json.h"
#include "core/thread_pool.h"
#include "labs/raytrace/model/raytrace_model.h"
#include "raytrace/renderer.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

using raytrace::RayNode;

// Recomputes a node's color from its own terms (the contract's formula), then checks the children.
Vec3d sum_of_terms(const RayNode& node) {
  if (!node.hit) return node.color;
  Vec3d sum = node.ambient;
  for (const auto& light : node.lights) {
    if (!light.visible) {
      EXPECT_EQ(length_squared(light.diffuse) + length_squared(light.specular), 0.0)
          << "a shadowed light gives nothing";
    }
    sum += light.diffuse + light.specular;
  }
  if (node.reflect) sum += node.reflect->weight * sum_of_terms(*node.reflect->ray);
  if (node.transmit) sum += node.transmit->weight * sum_of_terms(*node.transmit->ray);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c], node.color[c], 1e-12) << "depth " << node.depth;
  return node.color;
}

std::string explanation_json(const raytrace::PixelExplanation& explanation) {
  JsonWriter json;
  raytrace::write_json(json, explanation);
  return json.str();
}

TEST(RaytraceModel, ScenesComeFromTheContextsFolders) {
  testing::ScratchFolder folder("raytrace-model");
  std::ofstream(folder.path() / "aaa-own.scene")
      << "image 20 10\nfrustum -1 1 -0.5 0.5 1\nlookat 0 0 3  0 0 0  0 1 0\nmaterial m kd 1 0 0\nsphere 0 0 0 1 m\n";
  LabContext context = test_lab_context();
  context.paths.scene_dirs = {folder.path()};
  RaytraceModel model(context);
  const Parameter* scene = model.controls().find_parameter("scene");
  ASSERT_NE(scene, nullptr);
  ASSERT_FALSE(scene->options.empty());
  EXPECT_EQ(scene->options.front(), "aaa-own.scene");  // the context's folder, not the process's
  EXPECT_EQ(std::count(scene->options.begin(), scene->options.end(), "spheres.scene"), 0);
  model.controls().set("scene", "aaa-own.scene");
  ASSERT_NE(model.scene(), nullptr) << model.error();
  EXPECT_EQ(model.scene()->camera.width, 20);
}

TEST(RaytraceModel, DragOrbitsAtPointFourDegreesPerPixel) {
  RaytraceModel model(test_lab_context());
  model.controls().set("scene", "spheres.scene");
  ASSERT_NE(model.scene(), nullptr);
  const raytrace::Camera file = model.scene()->camera;
  model.orbit_by_drag(25, 0);  // right: the scene turns right, the eye swings left by 10°
  EXPECT_DOUBLE_EQ(std::stod(model.controls().find_parameter("camera.azimuth")->value()), -10.0);
  const raytrace::Camera& turned = model.scene()->camera;
  const Vec3d up = normalize(file.up);
  const Vec3d a = file.eye - file.center, b = turned.eye - turned.center;
  EXPECT_NEAR(length(b), length(a), 1e-9);    // orbits, keeps the distance
  EXPECT_NEAR(dot(b, up), dot(a, up), 1e-9);  // about the up axis: same height
  const Vec3d fa = a - up * dot(a, up), fb = b - up * dot(b, up);
  EXPECT_NEAR(std::acos(dot(fa, fb) / (length(fa) * length(fb))) * 180 / M_PI, 10.0, 1e-9);
  EXPECT_LT(dot(cross(fa, fb), up), 0.0);  // clockwise seen from above: azimuth −10°
  model.orbit_by_drag(0, -1000);           // far down: clamped at the elevation limit
  EXPECT_DOUBLE_EQ(std::stod(model.controls().find_parameter("camera.elevation")->value()), 85.0);
}

TEST(RaytraceModel, OfflineUpdateRendersTheOneSamplePicture) {
  RaytraceModel model(test_lab_context());
  model.controls().set("scene", "glass.scene");
  model.set_offline(true);
  ASSERT_TRUE(model.animating());
  model.update(1.0 / 60);
  EXPECT_FALSE(model.animating());
  EXPECT_NE(model.status().find("pass 1/1 (done)"), std::string::npos) << model.status();
  raytrace::RenderOptions options;
  options.threads = 1;
  const raytrace::RenderResult reference = raytrace::render(*model.scene(), *model.accelerator(), options);
  const std::vector<std::uint8_t>& image = model.image();
  int mismatches = 0;
  for (int j = 0; j < reference.frame.height; ++j)
    for (int i = 0; i < reference.frame.width; ++i) {
      const Vec3d c = reference.frame.color(i, j);
      const std::size_t k = reference.frame.index(i, j) * 3;
      mismatches += image[k] != raytrace::to_byte(c.x) || image[k + 1] != raytrace::to_byte(c.y) ||
                    image[k + 2] != raytrace::to_byte(c.z);
    }
  EXPECT_EQ(mismatches, 0);
}

// The lab's tiles run on the pool its context lends (LabContext::pool), not on the program's: the
// lent pool grows to the lab's render threads, and the picture is the one-sample render's.
TEST(RaytraceModel, TilesRunOnTheContextsPool) {
  ThreadPool pool(1);
  RaytraceModel model(test_lab_context(&pool));
  model.controls().set("scene", "spheres.scene");
  model.controls().set("threads", "3");
  model.set_offline(true);
  model.update(1.0 / 60);
  EXPECT_EQ(pool.size(), 3);
  raytrace::RenderOptions options;
  options.threads = 1;
  const raytrace::RenderResult reference = raytrace::render(*model.scene(), *model.accelerator(), options);
  const std::size_t k = reference.frame.index(reference.frame.width / 2, reference.frame.height / 2);
  const Vec3d c = reference.frame.color(reference.frame.width / 2, reference.frame.height / 2);
  EXPECT_EQ(model.image()[k * 3], raytrace::to_byte(c.x));
}

TEST(RaytraceModel, InspectedPixelIsTheCommandLinesExplanationAndTheRenderedPixel) {
  RaytraceModel model(test_lab_context());
  model.controls().set("scene", "glass.scene");
  model.set_offline(true);
  model.update(1.0 / 60);
  const std::string file = std::string(CGLAB_SOURCE_DIR) + "/scenes/glass.scene";
  // Through the glass sphere (refraction, reflection), the dense sphere, the wall, floor, sky.
  for (const auto& [i, j] : std::vector<std::pair<int, int>>{
           {160, 120}, {160, 150}, {235, 95}, {250, 90}, {40, 130}, {300, 20}, {10, 230}}) {
    model.controls().invoke("inspect:" + std::to_string(i) + "," + std::to_string(j));
    ASSERT_TRUE(model.inspected());
    EXPECT_TRUE(model.inspector_on());
    const auto& explanation = *model.inspected();
    const auto cli =
        testing::run_cglab("raytrace explain '" + file + "' --pixel " + std::to_string(i) + "," + std::to_string(j),
                           (std::filesystem::temp_directory_path() / "cglab_raytrace_model_explain").string());
    ASSERT_EQ(cli.status, 0) << cli.err;
    EXPECT_EQ(explanation_json(explanation) + "\n", cli.out) << "pixel " << i << "," << j;
    const std::size_t k = model.frame().index(i, j) * 3;
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(model.image()[k + static_cast<std::size_t>(c)], explanation.value[static_cast<std::size_t>(c)]);
    const Vec3d rendered = model.frame().color(i, j);
    const Vec3d terms = sum_of_terms(explanation.samples.front());
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(terms[c], rendered[c], 1e-12) << "pixel " << i << "," << j;
  }
}

TEST(RaytraceModel, RayTreeStartsAtTheEyeThroughThePickedPixelOfTheOrbitedCamera) {
  RaytraceModel model(test_lab_context());
  model.controls().set("scene", "glass.scene");
  model.controls().set("camera.azimuth", "30");
  model.controls().set("scale", "50");
  model.set_offline(true);
  model.update(1.0 / 60);
  const int i = 70, j = 55;
  model.inspect_pixel(i, j);
  const auto segments = model.inspected_segments();
  ASSERT_FALSE(segments.empty());
  const raytrace::Camera& c = model.scene()->camera;
  ASSERT_EQ(c.width, 160);
  EXPECT_EQ(segments[0].kind, RaySegment::Kind::eye);
  EXPECT_NEAR(length(segments[0].from - c.eye), 0.0, 1e-12);
  // Project the first hit with the camera's own basis (docs/reference.md's pixel mapping, inverted).
  const Vec3d f = normalize(c.center - c.eye), s = normalize(cross(f, c.up)), u = cross(s, f);
  const Vec3d d = segments[0].to - c.eye;
  const double x = dot(d, s) * c.near / dot(d, f), y = dot(d, u) * c.near / dot(d, f);
  EXPECT_NEAR((x - c.left) * (c.width - 1) / (c.right - c.left), i, 1e-6);
  EXPECT_NEAR((y - c.bottom) * (c.height - 1) / (c.top - c.bottom), j, 1e-6);
  // Every shadow segment ends at a light; every other one starts where an earlier one ended.
  for (std::size_t n = 1; n < segments.size(); ++n) {
    if (segments[n].kind == RaySegment::Kind::shadow_lit || segments[n].kind == RaySegment::Kind::shadow_blocked) {
      EXPECT_NEAR(length(segments[n].to - model.scene()->lights[0].position), 0.0, 1e-9);
      continue;
    }
    double nearest = INFINITY;
    for (std::size_t m = 0; m < n; ++m) nearest = std::min(nearest, length(segments[n].from - segments[m].to));
    EXPECT_LT(nearest, 1e-6) << "segment " << n;
  }
  // The explained pixel is the orbited render's.
  const Vec3d rendered = model.frame().color(i, j);
  EXPECT_EQ(model.inspected()->color.x, rendered.x);
  EXPECT_EQ(model.inspected()->color.z, rendered.z);
}

TEST(RaytraceModel, InspectRejectsBadPixels) {
  RaytraceModel model(test_lab_context());
  model.controls().set("scene", "spheres.scene");
  EXPECT_THROW(model.controls().invoke("inspect:3"), Error);
  EXPECT_THROW(model.controls().invoke("inspect:a,b"), Error);
  EXPECT_THROW(model.controls().invoke("inspect:320,0"), Error);  // the image is 320 × 240
  EXPECT_FALSE(model.inspected());
  model.controls().invoke("inspect:319,239");
  EXPECT_TRUE(model.inspected());
  model.controls().set("scale", "50");  // the pick is outside the smaller image: dropped
  EXPECT_FALSE(model.inspected());
  model.controls().invoke("inspect:10,10");
  model.controls().invoke("toggle-inspector");
  EXPECT_FALSE(model.inspector_on());
  EXPECT_FALSE(model.inspected());
}

// The panel's "cast a ray" (Assignment 4 Part I (1)): ray.origin and ray.direction are the
// lab's parameters and cast-ray its action, so they record and replay like any other; the cast
// ray's equations are those of the textbook, worked here for the green sphere of spheres.scene
// (centre (0, 1, −1), R = 1), and exactly what `cglab raytrace ray` prints for the same ray.
TEST(RaytraceModel, CastRayGivesTheTextbookRootsAndTheCommandsOutput) {
  RaytraceModel model(test_lab_context());
  model.controls().set("scene=spheres.scene");
  EXPECT_NE(model.controls().find_parameter("ray.origin"), nullptr);
  EXPECT_NE(model.controls().find_parameter("ray.direction"), nullptr);
  EXPECT_EQ(inspected_json(model).find("user_ray"), std::string::npos) << "nothing cast yet";
  model.controls().set("ray.origin=0,1,6");
  model.controls().set("ray.direction=0,0,-2");
  model.controls().invoke("cast-ray");
  ASSERT_TRUE(model.user_ray());
  // o − c = (0, 0, 7): A = d·d = 4, B = 2 d·(o − c) = −28, C = 49 − 1 = 48; B² − 4AC = 16;
  // t = (28 ∓ 4) / 8 = 3, 4.
  const auto& objects = model.user_ray()->objects;
  ASSERT_EQ(objects.size(), 4u);
  EXPECT_EQ(objects[1].kind, "sphere");
  EXPECT_DOUBLE_EQ(*objects[1].discriminant, 16);
  ASSERT_EQ(objects[1].roots.size(), 2u);
  EXPECT_DOUBLE_EQ(objects[1].roots[0], 3);
  EXPECT_DOUBLE_EQ(objects[1].roots[1], 4);
  ASSERT_TRUE(model.user_ray()->hit);
  EXPECT_EQ(model.user_ray()->hit->id, 2u);
  EXPECT_DOUBLE_EQ(model.user_ray()->hit->t, 3);
  EXPECT_NEAR(distance(model.user_ray()->hit->normal, Vec3d{0, 0, 1}), 0, 1e-12);

  const std::string scenes = std::string(CGLAB_SOURCE_DIR) + "/scenes/spheres.scene";
  const auto cli = testing::run_cglab("raytrace ray '" + scenes + "' --origin 0,1,6 --direction 0,0,-2 --json",
                                      (std::filesystem::temp_directory_path() / "cglab_raytrace_model_ray").string());
  ASSERT_EQ(cli.status, 0) << cli.err;
  JsonWriter json;
  raytrace::write_json(json, *model.user_ray());
  EXPECT_EQ(json.str() + "\n", cli.out);
  EXPECT_NE(inspected_json(model).find("\"user_ray\":" + json.str()), std::string::npos);

  // A changed origin casts again; a zero direction is refused by cast-ray; clear-ray takes it away.
  model.controls().set("ray.origin=0,1,4");
  EXPECT_DOUBLE_EQ(model.user_ray()->hit->t, 2);
  model.controls().invoke("clear-ray");
  EXPECT_FALSE(model.user_ray());
  model.controls().set("ray.direction=0,0,0");
  EXPECT_THROW(model.controls().invoke("cast-ray"), Error);
  EXPECT_FALSE(model.user_ray());
}

}  // namespace
}  // namespace cglab
