// `cglab spd` run as a separate process (CGLAB_BINARY), as docs/reference.md, "SPD scenes" specifies it:
// the scene on stdout or atomically in -o FILE, --size range-checked, unknown names and failed
// writes reported with a non-zero exit, and the list of generators without NAME.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "spd/generators.h"
#include "spd/nff_statements.h"
#include "support/run_command.h"

using cglab::testing::generate_spd;
using cglab::testing::read_whole_file;
using cglab::testing::run_cglab;

namespace {

std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("cglab_spd_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace

TEST(SpdCli, WritesTheSceneToStdoutAndToAFile) {
  const auto r = run_cglab("spd balls --size 2", scratch("stdout"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, generate_spd("balls", 2));
  EXPECT_EQ(cglab::testing::read_statements(r.out).count("s"), 91);  // 1 + 9 + 81

  const std::string file = scratch("tree.nff");
  const auto w = run_cglab("spd tree -o '" + file + "'", scratch("file"));
  ASSERT_EQ(w.status, 0) << w.err;
  EXPECT_TRUE(w.out.empty());
  EXPECT_EQ(read_whole_file(file), generate_spd("tree", 11));  // the default size is SPD's
}

TEST(SpdCli, WithoutNameListsTheSevenAndTheirSizes) {
  const auto r = run_cglab("spd", scratch("list"));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& g : cglab::spd::generators()) {
    EXPECT_NE(r.out.find(std::string(g.name)), std::string::npos) << g.name;
    EXPECT_NE(r.out.find(std::to_string(g.min_size) + ".." + std::to_string(g.max_size)), std::string::npos) << g.name;
  }
  const auto help = run_cglab("spd --help", scratch("help"));
  ASSERT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--size"), std::string::npos);
  EXPECT_NE(help.out.find("balls 4 (1..6)"), std::string::npos) << help.out;
}

TEST(SpdCli, BadInputIsReportedNotCrashed) {
  const auto unknown = run_cglab("spd sphereflake", scratch("unknown"));
  EXPECT_EQ(unknown.status, 2);
  for (const auto& g : cglab::spd::generators())
    EXPECT_NE(unknown.err.find(std::string(g.name)), std::string::npos) << g.name;
  const auto typo = run_cglab("spd bals", scratch("typo"));
  EXPECT_EQ(typo.status, 2);
  EXPECT_NE(typo.err.find("did you mean 'balls'?"), std::string::npos) << typo.err;

  for (const char* size : {"0", "7", "-1", "x", "4.5"}) {
    const auto r = run_cglab(std::string("spd balls --size ") + size, scratch("size"));
    EXPECT_EQ(r.status, 2) << size;
    EXPECT_NE(r.err.find("--size expects an integer from 1 to 6"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << size;
  }

  // A full device: the write fails, and so must the command (no silent truncated scene).
  if (std::filesystem::exists("/dev/full")) {
    // (run_cglab sends stdout to its capture file, so this one is run by hand)
    const std::string err = scratch("full.err");
    const int raw = std::system(("'" + std::string(CGLAB_BINARY) + "' spd tetra >/dev/full 2>'" + err + "'").c_str());
    ASSERT_TRUE(WIFEXITED(raw));
    EXPECT_EQ(WEXITSTATUS(raw), 1);
    EXPECT_NE(read_whole_file(err).find("standard output"), std::string::npos) << read_whole_file(err);
  }
  const auto no_dir = run_cglab("spd tetra -o /nonexistent-dir/x.nff", scratch("nodir"));
  EXPECT_EQ(no_dir.status, 1);
  EXPECT_NE(no_dir.err.find("/nonexistent-dir/x.nff"), std::string::npos) << no_dir.err;
}
