// `cglab exercise init LAB DIR`: the starter builds as written with CMake against the build
// folder and against an installed prefix, its stubs grade 0 with "not implemented", and it
// holds nothing but stubs (docs/exercises.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "exercise/exercise_catalog.h"
#include "exercise/starter.h"
#include "support/json_reader.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace {

namespace fs = std::filesystem;
using cglab::testing::Json;
using cglab::testing::JsonParser;
using cglab::testing::read_whole_file;
using cglab::testing::run_cglab;
using cglab::testing::ScratchFolder;

int run_shell(const std::string& command) {
  const int raw = std::system(("(" + command + ") >/dev/null 2>&1").c_str());
  return (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
}

// Configures and builds the starter in `project` exactly as its README says, against `prefix`.
bool build_starter(const fs::path& project, const fs::path& prefix) {
  const std::string build = (project / "build").string();
  return run_shell("'" CGLAB_CMAKE_COMMAND "' -S '" + project.string() + "' -B '" + build + "' -DCMAKE_PREFIX_PATH='" +
                   prefix.string() + "' && '" CGLAB_CMAKE_COMMAND "' --build '" + build + "'") == 0;
}

void expect_stubs_grade_zero(const std::string& cglab, const std::string& lab, const fs::path& library,
                             const ScratchFolder& tmp) {
  const std::string json = tmp.at(lab + ".json");
  const std::string command = "'" + cglab + "' grade " + lab + " --student '" + library.string() + "' -q --json '" +
                              json + "' > '" + tmp.at(lab + ".out") + "'";
  const int raw = std::system(command.c_str());
  EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 1);
  const Json results = JsonParser::parse(read_whole_file(json));
  EXPECT_EQ(results["score"].number, 0);
  ASSERT_GT(results["tests"].size(), 0u);
  for (const auto& t : results["tests"].array)
    EXPECT_NE(t["output"].string.find("not implemented"), std::string::npos)
        << t["name"].string << ": " << t["output"].string;
}

class Starter : public ::testing::TestWithParam<const char*> {};

TEST_P(Starter, BuildsAgainstTheBuildFolderAndItsStubsGradeZero) {
  const ScratchFolder tmp("cglab-starter");
  const std::string lab = GetParam();
  const auto r = run_cglab("exercise init " + lab + " '" + tmp.at("project") + "'", tmp.at("run"));
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(build_starter(tmp.path() / "project", CGLAB_BUILD_DIR));
  const fs::path library = tmp.path() / "project" / "build" / ("lib" + lab + "_exercise.so");
  ASSERT_TRUE(fs::is_regular_file(library));
  expect_stubs_grade_zero(CGLAB_BINARY, lab, library, tmp);
}

INSTANTIATE_TEST_SUITE_P(EveryLab, Starter,
                         ::testing::Values("raster", "rotations", "flight", "raytrace", "particles"));

TEST(Starter, BuildsAgainstAnInstalledPrefix) {
  const ScratchFolder tmp("cglab-starter");
  const fs::path prefix = tmp.path() / "prefix";
  ASSERT_EQ(run_shell("'" CGLAB_CMAKE_COMMAND "' --install '" CGLAB_BUILD_DIR "' --prefix '" + prefix.string() + "'"),
            0);
  ASSERT_TRUE(fs::is_regular_file(prefix / "include" / "cglab" / "exercise.h"));
  ASSERT_TRUE(fs::is_regular_file(prefix / "share" / "cglab" / "sdk" / "include" / "cglab" / "exercise.h"));
  ASSERT_TRUE(fs::is_regular_file(prefix / "lib" / "cmake" / "cglab" / "cglabConfig.cmake"));
  const std::string installed = (prefix / "bin" / "cglab").string();
  ASSERT_EQ(run_shell("'" + installed + "' exercise init raster '" + tmp.at("project") + "'"), 0);
  ASSERT_TRUE(build_starter(tmp.path() / "project", prefix));
  expect_stubs_grade_zero(installed, "raster", tmp.path() / "project" / "build" / "libraster_exercise.so", tmp);
}

TEST(Starter, EveryFunctionIsAStubUnderItsTask) {
  for (const auto lab : cglab::exercise::all_labs()) {
    const auto files = cglab::exercise::starter_files(lab);
    ASSERT_EQ(files.size(), 3u);
    const std::string& source = files[1].contents;
    for (const auto& f : cglab::exercise::exercise_functions(lab)) {
      const auto at = source.find("static cglab_status " + std::string(f.name) + "(");
      ASSERT_NE(at, std::string::npos) << f.name;
      const std::string body = source.substr(at, source.find("\n}\n", at) - at);
      // Nothing but (void) casts of the parameters and the return: no algorithm.
      const std::regex stub_line(R"(  \(void\)[A-Za-z_]+;|  return "not implemented";)");
      std::size_t lines = 0, begin = body.find('\n') + 1;
      for (std::size_t end; begin < body.size(); begin = end + 1, ++lines) {
        end = std::min(body.find('\n', begin), body.size());
        EXPECT_TRUE(std::regex_match(body.substr(begin, end - begin), stub_line)) << body;
      }
      EXPECT_NE(body.find("return \"not implemented\";"), std::string::npos) << body;
      EXPECT_GE(lines, 2u);
      const std::string first_task_line = std::string(f.task).substr(0, std::string(f.task).find('\n'));
      EXPECT_NE(source.find(first_task_line), std::string::npos) << f.name;
    }
    EXPECT_NE(files[2].contents.find("cglab grade " + std::string(cglab::exercise::lab_name(lab))), std::string::npos);
  }
}

TEST(Starter, RefusesAFolderThatIsNotEmpty) {
  const ScratchFolder tmp("cglab-starter");
  cglab::testing::write_whole_file(tmp.at("keep.txt"), "mine\n");
  const auto r = run_cglab("exercise init raster '" + tmp.path().string() + "'", tmp.at("run"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("is not empty"), std::string::npos) << r.err;
  EXPECT_EQ(read_whole_file(tmp.at("keep.txt")), "mine\n");
  EXPECT_EQ(run_cglab("exercise init rastr '" + tmp.at("new") + "'", tmp.at("run")).status, 2);
}

}  // namespace
