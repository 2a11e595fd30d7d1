// Command-line conventions (issue 16 item 7): every usage error — unknown subcommand, option, lab,
// action or parameter, and a bad --set — exits 2 with one line that suggests the near name;
// --output is -o's long spelling.
#include <gtest/gtest.h>

#include <filesystem>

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
