// A panel click whose change fails — the next scene button reaching a scene that does not load —
// during a headless `shot --panel` replay: the run exits 1 naming the scene's FILE:LINE and writes
// no picture (its requested state was not reached), and ImGui's stacks stay balanced (before, the
// exception thrown out of the button aborted the process on ImGui's ID-stack assertion).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

#include "support/run_command.h"

namespace cglab {
namespace {

using testing::run_cglab;

TEST(PanelFailure, AClickThatLoadsABrokenSceneFailsTheShotWithoutACrash) {
  const std::string root = ::testing::TempDir() + "cglab-panel-failure-" + std::to_string(getpid());
  const std::string scenes = root + "-scenes";
  mkdir(scenes.c_str(), 0700);
  testing::write_whole_file(scenes + "/spheres.scene",
                            testing::read_whole_file(std::string(CGLAB_SOURCE_DIR) + "/scenes/spheres.scene"));
  testing::write_whole_file(scenes + "/spheres2.scene", "# next after spheres.scene\nsphere 0 0 0 -1 m\n");
  const std::string items = root + ".items", picture = root + ".png", replay = root + ".replay";
  const std::string common = "shot raytrace --scenes '" + scenes + "' --panel --size 800x600 ";
  ASSERT_EQ(
      run_cglab(common + "--panel-items '" + items + "' -o '" + picture + "'", root, "EGL_PLATFORM=surfaceless").status,
      0);
  unlink(picture.c_str());
  std::istringstream listing(testing::read_whole_file(items));
  std::string line, at;
  while (std::getline(listing, line))
    if (line.rfind("next-scene ", 0) == 0) at = line.substr(11);
  ASSERT_FALSE(at.empty()) << "the panel lists no next-scene button";
  testing::write_whole_file(replay,
                            "1 panel move " + at + "\n2 panel press " + at + "\n3 panel release " + at + "\n6 end\n");
  const auto result =
      run_cglab(common + "--replay '" + replay + "' -o '" + picture + "'", root, "EGL_PLATFORM=surfaceless");
  EXPECT_EQ(result.status, 1) << result.err;
  EXPECT_NE(result.err.find("spheres2.scene:2:"), std::string::npos) << result.err;
  EXPECT_NE(access(picture.c_str(), F_OK), 0) << "a picture was written";
}

}  // namespace
}  // namespace cglab
