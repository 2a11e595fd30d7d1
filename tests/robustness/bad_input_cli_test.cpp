// The bad-input policy end to end (docs/hardening.md): every command that reads a file
// refuses a broken one with exactly one line `cglab: FILE:LINE: message` on stderr and an
// ordinary exit status 1 — not a signal — and leaves an existing output file untouched, with no
// temporary file behind. One broken input per reader: scene, NFF, curve, particle config, state
// CSV, replay, and a binary file where text belongs.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "support/run_command.h"

namespace cglab {
namespace {

using testing::read_whole_file;
using testing::run_cglab;
using testing::write_whole_file;

struct BadInput {
  const char* name;  // file name, its extension chosen for the reader
  std::string contents;
  int line;               // the line the message must name
  std::string arguments;  // cglab arguments; IN is the input's path, OUT the output's
};

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

TEST(RobustnessCli, EveryReaderRefusesBadInputWithFileLineAndLeavesOutputsAlone) {
  const std::string csv_header = "id,px,py,pz,vx,vy,vz,mass,life\n";
  const BadInput cases[] = {
      {"zero-radius.scene", "image 4 4\nfrustum -1 1 -1 1 1\nmaterial m kd 1 1 1\n\nsphere 0 0 -3 0 m\n", 5,
       "raytrace render IN -o OUT"},
      {"nan.scene", "image 4 4\n# the next line is wrong\nfrustum -1 1 -1 nan 1\n", 3, "raytrace render IN -o OUT"},
      {"huge.scene", "image 100000 100000\nfrustum -1 1 -1 1 1\n", 1, "raytrace render IN -o OUT"},
      {"binary.scene", std::string("image 4 4\n\x89PNG\r\n\x1a\n\0\0\0", 19), 2, "raytrace render IN -o OUT"},
      {"bad.nff",
       "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\nhither 1\nresolution 4 4\nf 1 0 0 1 0 1 0 1\ns 0 0 0 inf\n", 9,
       "raytrace render IN -o OUT"},
      {"bad.curve", "0 0\n1 1e999\n2 0\n", 2, "curve sample IN --steps 4"},
      {"ragged.curve", "0 0\n1 1\n2\n", 3, "curve sample IN --steps 4"},
      {"bad.config", "dt 0.01\nobstacle 0 0 0 -1\n", 2, "particles run --config IN --steps 1 --state-out OUT"},
      {"bad.csv", csv_header + "0,0,0,0,0,0,0,1,5\n1,0,0,0,0,0,0,0,5\n", 3,
       "particles run --state-in IN --steps 1 --state-out OUT"},
      {"bad.replay", "0 set x=1\nfive action y\n", 2, "shot raster --replay IN -o OUT"},
  };
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("cglab-robustness-cli-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  for (const BadInput& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string in = (dir / c.name).string(), out = (dir / (std::string(c.name) + ".out")).string();
    write_whole_file(in, c.contents);
    write_whole_file(out, "the previous output");
    const auto result = run_cglab(replace_all(replace_all(c.arguments, "IN", "'" + in + "'"), "OUT", "'" + out + "'"),
                                  (dir / "run").string());
    EXPECT_EQ(result.status, 1) << result.err;
    EXPECT_EQ(result.err.rfind("cglab: " + in + ":" + std::to_string(c.line) + ": ", 0), 0u) << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_EQ(read_whole_file(out), "the previous output");
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos)
        << "temporary file left: " << entry.path();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cglab
