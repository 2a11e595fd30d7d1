// Command-line conventions: every usage error — unknown subcommand, option, lab,
// action or parameter, and a bad --set — exits 2 with one line that suggests the near name;
// --output is -o's long spelling.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <vector>

#include "support/registered_labs.h"
#include "support/run_command.h"

namespace cglab {
namespace {

struct Case {
  const char* arguments;
  const char* suggestion;  // expected inside the one-line error
};

TEST(Usage, MistypedNamesExitTwoWithASuggestion) {
  const std::string scratch = (std::filesystem::temp_directory_path() / "cglab-usage").string();
  const Case cases[] = {
      {"shto raster -o x.png", "did you mean 'shot'?"},
      {"shot raster --sizee 3x3 -o x.png", "did you mean '--size'?"},
      {"shot rastr -o x.png", "did you mean 'raster'?"},
      {"shot raster --set zom=3 -o x.png", "did you mean 'zoom'?"},
      {"shot raster --input randon -o x.png", "did you mean 'random'?"},
      {"shot raster --set zoom=abc -o x.png", "zoom"},
      {"particles run --set dt=abc", "dt"},
      {"particles run --set dtt=1", "unknown"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.arguments);
    const auto r = cglab::testing::run_cglab(c.arguments, scratch);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(c.suggestion), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST(Usage, OutputIsTheLongSpellingOfO) {
  const auto dir = std::filesystem::temp_directory_path() / ("cglab-usage-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "long.png").string();
  const auto r = cglab::testing::run_cglab("shot raster --size 64x48 --output '" + out + "'", (dir / "s").string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::is_regular_file(out));
  const auto help = cglab::testing::run_cglab("shot --help", (dir / "s").string());
  EXPECT_NE(help.out.find("-o, --output"), std::string::npos) << help.out;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// Every lab takes mouse input, so every lab tells its users what the mouse does (F1 and
// docs/controls.md are generated from these declarations).
TEST(Usage, EveryLabDeclaresItsMouseGestures) {
  const auto names =
      cglab::testing::registered_labs((std::filesystem::temp_directory_path() / "cglab-mouse-labs").string());
  ASSERT_GE(names.size(), 6u);
  for (const std::string& lab : names) {
    SCOPED_TRACE(lab);
    const auto r = cglab::testing::run_cglab("shot " + lab + " --describe-markdown",
                                             (std::filesystem::temp_directory_path() / "cglab-mouse").string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto table = r.out.find("| mouse | what it does |");
    ASSERT_NE(table, std::string::npos) << r.out;
    EXPECT_NE(r.out.find("drag", table), std::string::npos);
  }
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// A successful render says where it wrote, in one line on stderr; -q / --quiet says nothing.
TEST(Usage, RendersSayWhereTheyWroteUnlessQuiet) {
  const auto dir = std::filesystem::temp_directory_path() / ("cglab-usage-wrote-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "r.png").string(), scratch = (dir / "s").string();
  const std::string renders[] = {"shot raster --size 64x48", "raster render --tri 1,1,30,2,10,40",
                                 "raytrace render '" CGLAB_SOURCE_DIR "/scenes/spheres.scene'"};
  for (const std::string& render : renders) {
    SCOPED_TRACE(render);
    const auto said = cglab::testing::run_cglab(render + " -o '" + out + "'", scratch);
    ASSERT_EQ(said.status, 0) << said.err;
    EXPECT_EQ(said.err, "cglab: wrote " + out + "\n");
    for (const char* quiet : {"-q", "--quiet"}) {
      const auto silent = cglab::testing::run_cglab(render + " " + quiet + " -o '" + out + "'", scratch);
      EXPECT_EQ(silent.status, 0) << silent.err;
      EXPECT_EQ(silent.err, "");
    }
  }
  std::filesystem::remove_all(dir);
}

// No help text sends a reader to a file a clone of the repository lacks.
TEST(Usage, NoHelpCitesFilesACloneLacks) {
  const std::string scratch = (std::filesystem::temp_directory_path() / "cglab-usage-help").string();
  const auto top = cglab::testing::run_cglab("--help", scratch);
  std::vector<std::string> commands;
  std::istringstream lines(top.out);
  bool listing = false;
  for (std::string line; std::getline(lines, line);) {
    if (line == "subcommands:")
      listing = true;
    else if (listing && line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != '-' && line[2] != ' ')
      commands.push_back(line.substr(2, line.find(' ', 2) - 2));
  }
  ASSERT_GE(commands.size(), 8u) << top.out;
  for (const std::string& command : commands) {
    SCOPED_TRACE(command);
    const auto help = cglab::testing::run_cglab(command + " --help", scratch);
    for (const char* absent : {"CONTRACTS.md", "../shared", "/work/shared"})
      EXPECT_EQ(help.out.find(absent), std::string::npos) << help.out;
  }
}

// What cglab ships is never overwritten: a save into the shipped assets is refused, by name.
TEST(Usage, SavingIntoTheShippedAssetsIsRefused) {
  const std::string shipped = CGLAB_SOURCE_DIR "/assets/curves/particles_animation.curve";
  const std::string before = cglab::testing::read_whole_file(shipped);
  const auto dir = std::filesystem::temp_directory_path() / ("cglab-usage-shipped-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto r = cglab::testing::run_cglab(
      "shot particles --size 64x48 --input 'curve.save:" + shipped + "' -o '" + (dir / "p.png").string() + "'",
      (dir / "s").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("shipped data"), std::string::npos) << r.err;
  EXPECT_EQ(cglab::testing::read_whole_file(shipped), before);
  // The user's own folder is fine.
  const std::string mine = (dir / "mine.curve").string();
  const auto ok = cglab::testing::run_cglab(
      "shot particles --size 64x48 --input 'curve.save:" + mine + "' -o '" + (dir / "p.png").string() + "'",
      (dir / "s").string());
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(cglab::testing::read_whole_file(mine).empty(), false);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cglab
