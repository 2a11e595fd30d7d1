// Hostile inputs through the real binary ("Inputs" and "Messages"): a FIFO, a directory,
// a device or a missing file is refused at once with one line naming it and strerror's reason (no
// line 0); "-" reads standard input for scenes, curves and configs; echoed input is escaped; a
// velocity that would overflow is refused before any state is written.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace cglab {
namespace {

using testing::read_whole_file;
using testing::run_cglab;
using testing::write_whole_file;

class HostileCli : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return scratch_.at(name); }
  testing::CommandResult run(const std::string& arguments, const std::string& prefix = "") {
    return run_cglab(arguments, path("run"), prefix);
  }
  testing::ScratchFolder scratch_{"cglab-hostile-cli"};
};

TEST_F(HostileCli, NonRegularInputsAreRefusedAtOnceByKind) {
  const std::string fifo = path("in.fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  struct Case {
    std::string arguments, file, reason;
  };
  const Case cases[] = {
      {"raytrace render '" + fifo + "' -o '" + path("o.png") + "'", fifo, "not a regular file (a FIFO)"},
      {"curve sample '" + fifo + "' --steps 2", fifo, "not a regular file (a FIFO)"},
      {"particles run --config '" + fifo + "' --steps 1", fifo, "not a regular file (a FIFO)"},
      {"particles run --state-in '" + scratch_.path().string() + "' --steps 1", scratch_.path().string(),
       "not a regular file (a directory)"},
      {"curve sample /dev/urandom --steps 2", "/dev/urandom", "not a regular file (a character device)"},
      {"raytrace render '" + path("missing.scene") + "' -o '" + path("o.png") + "'", path("missing.scene"),
       "cannot open: No such file or directory"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.arguments);
    // `timeout`: the old reader blocked forever on the FIFO (status 124 then).
    const auto r = run(c.arguments, "timeout 20");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err, "cglab: " + c.file + ": " + c.reason + "\n");
  }
}

TEST_F(HostileCli, DashReadsStandardInputForScenesCurvesAndConfigs) {
  const std::string curve = path("c.curve");
  write_whole_file(curve, "0 0\n4 0\n4 4\n");
  const auto from_file = run("curve sample '" + curve + "' --steps 3");
  const auto from_stdin = run("curve sample - --steps 3 <'" + curve + "'");
  ASSERT_EQ(from_file.status, 0) << from_file.err;
  EXPECT_EQ(from_stdin.status, 0) << from_stdin.err;
  EXPECT_EQ(from_stdin.out, from_file.out);
  write_whole_file(path("bad.curve"), "1\n2 2\n3\n");
  const auto named = run("curve sample - --steps 3 <'" + path("bad.curve") + "'");
  EXPECT_EQ(named.status, 1);
  EXPECT_EQ(named.err.rfind("cglab: <stdin>:2: ", 0), 0u) << named.err;
  write_whole_file(path("p.config"), "dt 0.01\ncount 5\n");
  const auto config = run("particles run --config - --steps 2 <'" + path("p.config") + "'");
  EXPECT_EQ(config.status, 0) << config.err;
  EXPECT_EQ(std::count(config.out.begin(), config.out.end(), '\n'), 6) << config.out;  // header + 5 particles
  write_whole_file(path("s.scene"), "image 4 4\nfrustum -1 1 -1 1 1\n");
  const auto scene = run("raytrace render - -o '" + path("s.png") + "' <'" + path("s.scene") + "'");
  EXPECT_EQ(scene.status, 0) << scene.err;
  EXPECT_TRUE(std::filesystem::exists(path("s.png")));
}

TEST_F(HostileCli, EchoedInputIsEscaped) {
  const std::string scene = path("esc.scene");
  write_whole_file(scene, "image 4 4\n\x1b]0;owned\x07 1 2\n");
  const auto r = run("raytrace render '" + scene + "' -o '" + path("o.png") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(scene + ":2: unknown keyword '\\x1B]0;owned\\x07'"), std::string::npos) << r.err;
  const auto set = run("particles run --set \"$(printf 'dt=\\033[31m')\" --steps 1");
  EXPECT_NE(set.status, 0);  // a usage mistake (2)
  EXPECT_EQ(set.err.find('\x1b'), std::string::npos) << set.err;
}

TEST_F(HostileCli, ByteOrderMarkIsAccepted) {
  const std::string curve = path("bom.curve");
  write_whole_file(curve,
                   "\xEF\xBB\xBF"
                   "0 0\n4 0\n4 4\n");
  const auto r = run("curve sample '" + curve + "' --steps 1");
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(HostileCli, OverflowingVelocityIsRefusedBeforeAnyStateIsWritten) {
  const std::string out = path("state.csv");
  const auto r =
      run("particles run --set velocity=1e308,0,0 --set velocity_spread=1e308 --steps 1 --set count=10 --state-out '" +
          out + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "cglab: --set velocity_spread=1e308: velocity (1e+308) plus velocity_spread (1e+308) overflows: a particle "
            "would be "
            "emitted with an infinite velocity\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  // A constant curve of 1e308 is refused with its line instead of printing nan.
  write_whole_file(path("big.curve"), "1e308\n1e308\n1e308\n");
  const auto c = run("curve sample '" + path("big.curve") + "' --steps 2");
  EXPECT_EQ(c.status, 1);
  EXPECT_EQ(c.out.find("nan"), std::string::npos) << c.out;
  EXPECT_EQ(c.err.rfind("cglab: " + path("big.curve") + ":1: value 1e308 is too large", 0), 0u) << c.err;
}

}  // namespace
}  // namespace cglab
