// The particles lab's Open config… / Save config as… on its GL-free model: a
// config opened sets exactly the values it spells (checked against the text written here), Save
// then Open gives back every parameter, a saved config runs with `cglab particles run --config`,
// and a bad config — a typo, a value outside the lab's range, too many obstacles — is refused at
// its FILE:LINE and changes nothing. Saving into the shipped assets is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "core/data_paths.h"
#include "core/error.h"
#include "labs/particles/model/particles_model.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

// Every parameter of the lab, as --set spells it.
std::map<std::string, std::string> values_of(const ParticlesModel& model) {
  std::map<std::string, std::string> out;
  for (const Parameter& p : model.controls().parameters()) out[p.key] = p.value();
  return out;
}

std::unique_ptr<ParticlesModel> fresh_model() {
  auto model = std::make_unique<ParticlesModel>(test_lab_context());
  model->controls().set("curve.animate=false");  // the curve would move the emitter and attractor
  return model;
}

constexpr const char* kConfig =
    "# every key, none at its default\n"
    "dt 0.013\nrestitution 0.45\nk1 12.5\nk2 0.7\nwind 0.1 -0.2 0.3\nattractor 1 2 -1\n"
    "emitter -1.5 0.25 0.5\ncount 1234\nnear 0.3\nfar 33\nvelocity 1 2 3\nstart_radius 0.5\n"
    "velocity_spread 0.9\nmass 1.7\nmass_spread 0.25\n\nlife_min 20\nlife_max 90\nturbulence 2.5\n"
    "turbulence_scale 1.3\npush_out true\n"
    "obstacle 0.5 0.5 0.5 0.3   # three obstacles replace the four\n"
    "obstacle -1 0 1 0.2\nobstacle 2 -1 0 1.5\n";

TEST(ParticlesConfigFile, OpenSetsTheValuesTheConfigSpells) {
  testing::ScratchFolder folder("particles-config");
  std::ofstream(folder.at("all.config")) << kConfig;
  auto model = fresh_model();
  model->controls().invoke("config.load:" + folder.at("all.config"));
  const auto v = values_of(*model);
  const std::map<std::string, std::string> expected = {
      {"dt", "0.013"},
      {"restitution", "0.45"},
      {"k1", "12.5"},
      {"k2", "0.7"},
      {"wind", "0.1,-0.2,0.3"},
      {"attractor", "1,2,-1"},
      {"emitter", "-1.5,0.25,0.5"},
      {"count", "1234"},
      {"near", "0.3"},
      {"far", "33"},
      {"velocity", "1,2,3"},
      {"start_radius", "0.5"},
      {"velocity_spread", "0.9"},
      {"mass", "1.7"},
      {"turbulence", "2.5"},
      {"turbulence_scale", "1.3"},
      {"push_out", "true"},
      {"obstacles", "3"},
      {"obstacle0.center", "0.5,0.5,0.5"},
      {"obstacle0.radius", "0.3"},
      {"obstacle1.center", "-1,0,1"},
      {"obstacle1.radius", "0.2"},
      {"obstacle2.center", "2,-1,0"},
      {"obstacle2.radius", "1.5"},
  };
  for (const auto& [key, value] : expected) EXPECT_EQ(v.at(key), value) << key;
  // The keys without a lab control reach the simulation.
  const auto& p = model->system().parameters();
  EXPECT_EQ(p.mass_spread, 0.25);
  EXPECT_EQ(p.life_min, 20);
  EXPECT_EQ(p.life_max, 90);
  model->update(1.0 / 60);  // emitted again with the new count
  EXPECT_EQ(model->system().state().size(), 1234u);
  EXPECT_EQ(model->system().parameters().obstacles.size(), 3u);
}

TEST(ParticlesConfigFile, SaveThenOpenGivesBackEveryParameter) {
  testing::ScratchFolder folder("particles-config");
  std::ofstream(folder.at("all.config")) << kConfig;
  auto saved = fresh_model();
  saved->controls().invoke("config.load:" + folder.at("all.config"));
  saved->controls().set("wind=0.1,0.2,0.30000000000000004");  // needs all 17 digits
  saved->controls().invoke("config.save:" + folder.at("saved.config"));
  EXPECT_FALSE(folder.any_temporary());

  auto opened = fresh_model();
  opened->controls().set("draw=points");  // the view's settings are not in a config: kept
  opened->controls().set("camera.distance=20");
  opened->controls().invoke("config.load:" + folder.at("saved.config"));
  auto expected = values_of(*saved);
  expected["draw"] = "points", expected["camera.distance"] = "20";
  EXPECT_EQ(values_of(*opened), expected);
  const auto& a = saved->system().parameters();
  const auto& b = opened->system().parameters();
  EXPECT_EQ(b.mass_spread, a.mass_spread);
  EXPECT_EQ(b.life_min, a.life_min);
  EXPECT_EQ(b.life_max, a.life_max);
}

TEST(ParticlesConfigFile, SavedConfigRunsOnTheCommandLine) {
  testing::ScratchFolder folder("particles-config");
  auto model = fresh_model();
  model->controls().set("count=321");
  model->controls().invoke("config.save:" + folder.at("lab.config"));
  const auto r =
      testing::run_cglab("particles run --config '" + folder.at("lab.config") + "' --steps 0", folder.at("run"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1 + 321);  // the header, then one particle a line
}

TEST(ParticlesConfigFile, BadConfigIsRefusedAtItsLineAndChangesNothing) {
  testing::ScratchFolder folder("particles-config");
  const std::string path = folder.at("bad.config");
  std::string seven_obstacles = "dt 0.01\n";
  for (int i = 0; i < 7; ++i) seven_obstacles += "obstacle " + std::to_string(i) + " 0 0 0.2\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"dt 0.01\ndtt 0.02\n", ":2: unknown key 'dtt' (did you mean 'dt'?)"},
      {"# a run of millions\ncount 2000000\n",
       ":2: parameter 'count': expected an integer from 0 to 1000000, found '2000000'"},
      {"k1 30\n\nfar 500\n", ":3: parameter 'far': expected a value from 1 to 100, found '500'"},
      {seven_obstacles, ":8: the lab holds at most 6 obstacles; this is obstacle 7"},
      {"obstacle 0 0 0 1\nobstacle 9 0 0 1\n",
       ":2: parameter 'obstacle1.center': expected a value from -6 to 6, found '9,0,0'"},
      {"life_max 10\nlife_min 20\n", ":2: life_min (20) must not exceed life_max (10)"},
      {"wind 1 2\n", ":1: wind: expected three numbers X Y Z, found 2 values"},
  };
  auto model = fresh_model();
  const auto before = values_of(*model);
  const double mass_spread = model->system().parameters().mass_spread;
  for (const auto& [text, message] : cases) {
    SCOPED_TRACE(text);
    std::ofstream(path) << text;
    try {
      model->controls().invoke("config.load:" + path);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + message, 0), 0u) << e.what();
    }
    EXPECT_EQ(values_of(*model), before);
    EXPECT_EQ(model->system().parameters().mass_spread, mass_spread);
  }
}

TEST(ParticlesConfigFile, SavingIntoTheShippedAssetsIsRefused) {
  const DataPaths& paths = data_paths();
  if (paths.asset_roots.empty() || !std::filesystem::exists(paths.asset_roots.front() / "particles"))
    GTEST_SKIP() << "no shipped assets here";
  const std::string shipped = (paths.asset_roots.front() / "particles" / "default.config").string();
  std::ifstream in(shipped);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto model = fresh_model();
  model->controls().set("dt=0.03");
  EXPECT_THROW(model->controls().invoke("config.save:" + shipped), Error);
  std::ifstream again(shipped);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>()), text);
  // The shipped default opens.
  model->controls().invoke("config.load:" + shipped);
  EXPECT_EQ(values_of(*model).at("dt"), "0.02");
}

}  // namespace
}  // namespace cglab
