// The ray-tracing lab's Open scene… on its GL-free model: an opened file joins
// the scene list and is what gets rendered (compared with the scene read by the parser alone); a
// file already listed is selected, not listed twice; one whose name is taken is listed by its path;
// a file that does not parse is reported as `cglab: FILE:LINE: message` and changes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>

#include "core/error.h"
#include "core/memory_budget.h"
#include "labs/raytrace/model/raytrace_model.h"
#include "raytrace/scene_parser.h"
#include "support/scratch_folder.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

constexpr const char* kTwoSpheres =
    "image 24 16\nfrustum -1 1 -0.7 0.7 1\nlookat 0 0 4  0 0 0  0 1 0\nlight 2 2 2 1 1 1\n"
    "material red kd 1 0 0\nmaterial blue kd 0 0 1\nsphere -1 0 0 0.8 red\nsphere 1 0 0 0.8 blue\n";

const std::vector<std::string>& scene_list(const RaytraceModel& model) {
  return model.controls().find_parameter("scene")->options;
}

TEST(RaytraceOpenScene, OpenedFileJoinsTheListAndIsRendered) {
  testing::ScratchFolder folder("raytrace-open");
  const std::string path = folder.at("two.scene");
  std::ofstream(path) << kTwoSpheres;
  RaytraceModel model(test_lab_context());
  model.set_offline(true);
  model.update(1.0 / 60);
  const std::size_t listed = scene_list(model).size();
  model.controls().invoke("open-scene:" + path);
  EXPECT_TRUE(model.error().empty()) << model.error();
  ASSERT_EQ(scene_list(model).size(), listed + 1);
  EXPECT_EQ(scene_list(model).back(), "two.scene");
  EXPECT_EQ(model.controls().find_parameter("scene")->value(), "two.scene");
  // The scene is the file's, as the parser reads it; the render starts again at its first pass.
  const raytrace::Scene expected = raytrace::load_scene(path);
  ASSERT_NE(model.scene(), nullptr);
  EXPECT_EQ(model.scene()->object_count, expected.object_count);
  EXPECT_EQ(model.scene()->camera.width, 24);
  EXPECT_EQ(model.scene()->camera.height, 16);
  EXPECT_TRUE(model.animating());  // the new image is not rendered yet
  model.update(1.0 / 60);
  EXPECT_EQ(model.frame().width, 24);
  EXPECT_NE(model.status().find("two.scene: 2 objects, 24x16, pass 1/1 (done)"), std::string::npos) << model.status();

  // Opened again: selected, not listed twice — also after choosing another scene.
  model.controls().set("scene", "spheres.scene");
  model.controls().invoke("open-scene:" + folder.at("./two.scene"));
  EXPECT_EQ(scene_list(model).size(), listed + 1);
  EXPECT_EQ(model.controls().find_parameter("scene")->value(), "two.scene");
  EXPECT_EQ(model.scene()->object_count, 2u);
  // One object is counted in the singular.
  const std::string one = folder.at("one.scene");
  std::ofstream(one) << "image 8 8\nfrustum -1 1 -1 1 1\nmaterial m kd 1 1 1\nsphere 0 0 -3 1 m\n";
  model.controls().invoke("open-scene:" + one);
  model.update(1.0 / 60);
  EXPECT_EQ(model.status().rfind("one.scene: 1 object, 8x8,", 0), 0u) << model.status();
}

TEST(RaytraceOpenScene, FileNamedLikeAListedOneIsListedByItsPath) {
  testing::ScratchFolder folder("raytrace-open");
  const std::string path = folder.at("spheres.scene");  // as the shipped one
  std::ofstream(path) << kTwoSpheres;
  RaytraceModel model(test_lab_context());
  ASSERT_EQ(std::count(scene_list(model).begin(), scene_list(model).end(), "spheres.scene"), 1);
  model.controls().invoke("open-scene:" + path);
  EXPECT_EQ(scene_list(model).back(), std::filesystem::weakly_canonical(path).string());
  EXPECT_EQ(model.scene()->camera.width, 24);  // the opened file, not the shipped spheres
  // A choice by that name reloads exactly that file.
  model.controls().set("scene", "glass.scene");
  model.controls().set("scene", scene_list(model).back());
  EXPECT_EQ(model.scene()->camera.width, 24);
}

TEST(RaytraceOpenScene, FileThatDoesNotParseChangesNothingAndSaysWhere) {
  testing::ScratchFolder folder("raytrace-open");
  const std::string path = folder.at("broken.scene");
  std::ofstream(path) << "image 24 16\n# fine so far\nfrustum -1 1 -0.7 0.7 1\nsphere 0 0 0 1 nothing\n";
  RaytraceModel model(test_lab_context());
  model.controls().set("scene", "glass.scene");
  model.set_offline(true);
  model.update(1.0 / 60);
  const raytrace::Scene* before = model.scene();
  ASSERT_NE(before, nullptr);
  const unsigned objects = before->object_count;
  const std::vector<std::string> list = scene_list(model);
  const std::vector<std::uint8_t> image = model.image();
  try {
    model.controls().invoke("open-scene:" + path);
    FAIL() << "a broken scene was opened";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 4);
  }
  EXPECT_EQ(model.error().rfind("cglab: " + path + ":4: ", 0), 0u) << model.error();
  EXPECT_NE(model.status().find(model.error()), std::string::npos);  // the status line shows it too
  EXPECT_EQ(model.scene(), before);
  EXPECT_EQ(model.scene()->object_count, objects);
  EXPECT_EQ(scene_list(model), list);
  EXPECT_EQ(model.controls().find_parameter("scene")->value(), "glass.scene");
  EXPECT_FALSE(model.animating());  // not restarted: the finished picture stays
  EXPECT_EQ(model.image(), image);
  // A missing file too; then a good one clears the message.
  EXPECT_THROW(model.controls().invoke("open-scene:" + folder.at("missing.scene")), Error);
  EXPECT_NE(model.error().find("missing.scene"), std::string::npos);
  std::ofstream(folder.at("good.scene")) << kTwoSpheres;
  model.controls().invoke("open-scene:" + folder.at("good.scene"));
  EXPECT_TRUE(model.error().empty());
}

// The key: `choose-scene` (o) asks the panel for the Open scene chooser, once; it is listed with
// the Open scene action's help.
TEST(RaytraceOpenScene, KeyAsksThePanelForTheChooser) {
  RaytraceModel model(test_lab_context());
  const Action* key = model.controls().find_action_by_key("o");
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(key->name, "choose-scene");
  EXPECT_EQ(model.controls().find_chooser_of("open-scene"), key);
  EXPECT_EQ(model.controls().take_chooser_request(), "");
  model.controls().invoke("choose-scene");
  EXPECT_EQ(model.controls().take_chooser_request(), "open-scene");
  EXPECT_EQ(model.controls().take_chooser_request(), "");
  const Action* open = model.controls().find_action("open-scene");
  ASSERT_NE(open, nullptr);
  EXPECT_TRUE(open->file_input);
  EXPECT_FALSE(open->file_output);
  EXPECT_EQ(open->extensions, (std::vector<std::string>{".scene", ".nff"}));
}

// Choosing a listed scene that does not load (--set scene=, the panel, a replay) leaves the scene
// shown *and selected*: the `scene` parameter, the status and the dump never claim the broken one,
// and the error is rethrown so that a headless run fails (docs/hardening.md). Before, the old scene
// stayed but the selection moved to the broken one and nothing was thrown.
TEST(RaytraceOpenScene, ABrokenSceneChosenFromTheListKeepsTheLastGoodOneSelected) {
  testing::ScratchFolder folder("raytrace-open");
  std::ofstream(folder.at("a.scene")) << kTwoSpheres;
  std::ofstream(folder.at("b.scene")) << "image 8 8\nfrustum -1 1 -1 1 1\nmaterial m kd 1 1 1\nsphere 0 0 0 -1 m\n";
  LabContext context = test_lab_context();
  context.paths.scene_dirs.insert(context.paths.scene_dirs.begin(), folder.path());
  RaytraceModel model(context);
  model.set_offline(true);
  model.controls().set("scene", "a.scene");
  ASSERT_TRUE(model.error().empty()) << model.error();
  try {
    model.controls().set("scene", "b.scene");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), folder.at("b.scene"));
    EXPECT_EQ(e.line(), 4);
  }
  EXPECT_EQ(model.controls().find_parameter("scene")->value(), "a.scene");
  EXPECT_EQ(model.scene()->object_count, 2u);
  EXPECT_NE(model.error().find("b.scene:4:"), std::string::npos) << model.error();
  model.update(1.0 / 60);
  EXPECT_EQ(model.status().rfind("a.scene: 2 objects", 0), 0u) << model.status();
  EXPECT_NE(inspected_json(model).find("\"scene\":\"a.scene\""), std::string::npos) << inspected_json(model);
  // n (next-scene) reaches it the same way; a good scene then clears the error.
  EXPECT_THROW(model.controls().invoke("next-scene"), InputError);
  EXPECT_EQ(model.controls().find_parameter("scene")->value(), "a.scene");
  std::ofstream(folder.at("b.scene")) << kTwoSpheres;
  model.controls().set("scene", "b.scene");
  EXPECT_TRUE(model.error().empty()) << model.error();
  EXPECT_EQ(model.controls().find_parameter("scene")->value(), "b.scene");
}

// A render larger than the memory budget (core/memory_budget.h): refused offline, with the
// estimate and the flag; in a window the scale is lowered until it fits.
TEST(RaytraceOpenScene, TheRenderSizeFollowsTheMemoryBudget) {
  testing::ScratchFolder folder("raytrace-open");
  std::ofstream(folder.at("wide.scene")) << "image 600 600\nfrustum -1 1 -1 1 1\n";
  const std::uint64_t saved_budget = memory_budget();
  set_memory_budget(std::uint64_t(64) << 20);  // 600x600 at 64 bytes a pixel is 22 MiB; at 200 % 88 MiB
  {
    RaytraceModel model(test_lab_context());
    model.set_offline(true);
    model.controls().invoke("open-scene:" + folder.at("wide.scene"));
    try {
      model.controls().set("scale", "200");
      ADD_FAILURE() << "expected a MemoryBudgetError";
    } catch (const MemoryBudgetError& e) {
      EXPECT_NE(std::string(e.what()).find("a 1200x1200 render needs about 88 MiB, over the memory budget of 64 MiB "
                                           "(raise it with --max-memory SIZE or CGLAB_MAX_MEMORY)"),
                std::string::npos)
          << e.what();
    }
  }
  {
    RaytraceModel model(test_lab_context());
    model.controls().invoke("open-scene:" + folder.at("wide.scene"));
    model.controls().set("scale", "200");
    // The largest scale s with (6 s)^2 · 64 bytes within 64 MiB: 6 s <= 1024, s = 170.
    EXPECT_EQ(model.controls().find_parameter("scale")->value(), "170");
    EXPECT_EQ(model.scene()->camera.width, 1020);
    EXPECT_NE(model.status().find("scale 200% lowered to 170% by the memory budget"), std::string::npos)
        << model.status();
  }
  set_memory_budget(saved_budget);
}

}  // namespace
}  // namespace cglab
