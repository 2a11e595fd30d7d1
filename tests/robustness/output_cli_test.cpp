// The output writer through the real binary: outputs are checked before any
// work, a two-output render writes both files or neither, the same file twice is refused, a
// symlink or FIFO given as -o is written through and kept, a signal leaves no temporary, and a
// failed write to standard output is an exit status 1 with one line, for every command that
// prints.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "support/run_command.h"
#include "support/scratch_folder.h"

extern char** environ;

namespace cglab {
namespace {

namespace fs = std::filesystem;
using testing::read_whole_file;
using testing::run_cglab;
using testing::write_whole_file;

class OutputCli : public ::testing::Test {
 protected:
  std::string at(const std::string& name) const { return folder_.at(name); }
  testing::CommandResult cglab(const std::string& arguments) const { return run_cglab(arguments, at("run")); }
  std::vector<std::string> names() const { return folder_.names(); }
  bool any_temporary() const { return folder_.any_temporary(); }
  static std::string scene(const std::string& name) {
    return std::string("'") + CGLAB_SOURCE_DIR + "/scenes/" + name + "'";
  }
  testing::ScratchFolder folder_{"cglab-output-cli"};
  const fs::path& dir_ = folder_.path();
};

TEST_F(OutputCli, AMissingFolderIsRefusedBeforeTheInputIsRead) {
  // The scene is broken: a command that read it first would report its line, not the folder.
  write_whole_file(at("broken.scene"), "image 4 4\nsphere nonsense\n");
  const auto result = cglab("raytrace render '" + at("broken.scene") + "' -o '" + at("nope/x.png") + "'");
  EXPECT_EQ(result.status, 1);
  EXPECT_EQ(result.err,
            "cglab: " + at("nope/x.png") + ": cannot write: the folder '" + at("nope") + "' does not exist\n");
  for (const std::string& arguments : {std::string("raster render --size 8x8 --tri 0,0,7,0,0,7 -o OUT"),
                                       "particles run --config '" + at("broken.scene") + "' --state-out OUT",
                                       "shot raster --replay '" + at("broken.scene") + "' -o OUT"}) {
    SCOPED_TRACE(arguments);
    std::string command = arguments;
    command.replace(command.find("OUT"), 3, "'" + at("nope/out") + "'");
    const auto r = cglab(command);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("cannot write: the folder"), std::string::npos) << r.err;
  }
}

TEST_F(OutputCli, AMissingFolderIsRefusedBeforeRendering) {
  // Many seconds of work at 256 rays a pixel through glass; refused at once.
  const auto start = std::chrono::steady_clock::now();
  const auto result =
      cglab("raytrace render " + scene("glass.scene") + " --spp 256 --threads 1 -o '" + at("nope/x.png") + "'");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.status, 1) << result.err;
  EXPECT_LT(seconds, 3.0);
  EXPECT_TRUE(names().empty());
}

TEST_F(OutputCli, IdsIntoAMissingFolderLeavesTheMainOutputUntouched) {
  write_whole_file(at("main.png"), "the previous image");
  const auto result = cglab("raytrace render " + scene("part1-ids.scene") + " -o '" + at("main.png") + "' --ids '" +
                            at("nope/ids.png") + "'");
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find(at("nope/ids.png") + ": cannot write"), std::string::npos) << result.err;
  EXPECT_EQ(read_whole_file(at("main.png")), "the previous image");
  EXPECT_EQ(names(), std::vector<std::string>{"main.png"});
}

TEST_F(OutputCli, TheSameFileTwiceIsRefused) {
  fs::create_symlink("x.png", at("alias.png"));
  for (const std::string& ids : {at("x.png"), dir_.string() + "/./x.png", at("alias.png")}) {
    SCOPED_TRACE(ids);
    const auto result =
        cglab("raytrace render " + scene("part1-ids.scene") + " -o '" + at("x.png") + "' --ids '" + ids + "'");
    EXPECT_EQ(result.status, 1);
    EXPECT_NE(result.err.find("it is the same file as the output " + at("x.png")), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(at("x.png")));
  }
}

TEST_F(OutputCli, BothOutputsAreWritten) {
  const auto result =
      cglab("raytrace render " + scene("part1-ids.scene") + " -o '" + at("x.png") + "' --ids '" + at("ids.png") + "'");
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(names(), (std::vector<std::string>{"ids.png", "x.png"}));
  EXPECT_EQ(read_whole_file(at("x.png")).substr(1, 3), "PNG");
  EXPECT_EQ(read_whole_file(at("ids.png")).substr(1, 3), "PNG");
}

TEST_F(OutputCli, ASymlinkIsKeptAndAPrivateFileStaysPrivate) {
  write_whole_file(at("real.png"), "old");
  ASSERT_EQ(::chmod(at("real.png").c_str(), 0600), 0);
  fs::create_symlink("real.png", at("link.png"));
  const auto result = cglab("raster render --size 8x8 --tri 0,0,7,0,0,7 -o '" + at("link.png") + "'");
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(fs::is_symlink(at("link.png")));
  EXPECT_EQ(read_whole_file(at("real.png")).substr(1, 3), "PNG");
  struct stat info {};
  ASSERT_EQ(::stat(at("real.png").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0600u);
}

// Starts cglab with `arguments` (no shell) and returns its process id.
pid_t spawn_cglab(const std::vector<std::string>& arguments) {
  std::vector<std::string> words = {CGLAB_BINARY};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  EXPECT_EQ(posix_spawn(&pid, CGLAB_BINARY, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

TEST_F(OutputCli, ASignalWhileWritingLeavesNoTemporary) {
  // -o is a FIFO nobody reads, so the command waits at the write with the id image's temporary
  // staged beside ids.png: the moment a Ctrl-C or a kill can catch it.
  ASSERT_EQ(::mkfifo(at("pipe").c_str(), 0644), 0);
  for (const int signal_number : {SIGTERM, SIGINT}) {
    SCOPED_TRACE(signal_number);
    const pid_t pid = spawn_cglab({"raytrace", "render", std::string(CGLAB_SOURCE_DIR) + "/scenes/part1-ids.scene",
                                   "-o", at("pipe"), "--ids", at("ids.png")});
    ASSERT_GT(pid, 0);
    bool staged = false;
    int status = 0;
    bool exited = false;
    for (int i = 0; i < 600 && !staged && !exited; ++i) {  // up to a minute on a loaded machine
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      staged = any_temporary();
      exited = ::waitpid(pid, &status, WNOHANG) == pid;
    }
    EXPECT_TRUE(staged) << "no temporary appeared while the command waited for the FIFO";
    if (!exited) {
      ::kill(pid, signal_number);
      ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    }
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << "status " << status;
    EXPECT_FALSE(any_temporary());
    EXPECT_FALSE(fs::exists(at("ids.png")));
    EXPECT_TRUE(fs::is_fifo(at("pipe")));
  }
}

TEST_F(OutputCli, AFifoOutputIsWrittenInPlace) {
  ASSERT_EQ(::mkfifo(at("pipe").c_str(), 0644), 0);
  // A non-blocking reader is there first, so the command's open() does not wait for one; an
  // 8x8 PNG fits the pipe's buffer.
  const int reader = ::open(at("pipe").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  const auto result = cglab("raster render --size 8x8 --tri 0,0,7,0,0,7 -o '" + at("pipe") + "'");
  char buffer[4096];
  const ssize_t n = ::read(reader, buffer, sizeof buffer);
  ::close(reader);
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(fs::is_fifo(at("pipe")));
  ASSERT_GT(n, 4);
  EXPECT_EQ(std::string(buffer + 1, 3), "PNG");
  EXPECT_EQ(names(), std::vector<std::string>{"pipe"});
}

TEST(OutputCliStdout, AFullStandardOutputIsAnErrorForEveryCommandThatPrints) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
  const std::string curve = std::string("'") + CGLAB_SOURCE_DIR + "/assets/curves/particles_animation.curve'";
  const std::string commands[] = {
      "homework",
      "homework --json",
      "--help",
      "--version",
      "raytrace render --help",
      "shot raster --list-actions",
      "shot particles --describe-markdown",
      "rotations dump --input '+X +Y'",
      "flight dump --input 'heli0.yaw+'",
      "curve sample " + curve + " --steps 10",
      "curve sample " + curve + " --steps 100000",  // streamed in chunks
      "particles run --steps 2",
      "raster trace --size 8x8 --tri 0,0,7,0,0,7",
      "raytrace explain '" + std::string(CGLAB_SOURCE_DIR) + "/scenes/glass.scene' --pixel 160,120",
      "spd tetra",
      "spd",
      "paths",
  };
  const std::string err = (fs::temp_directory_path() / ("cglab-full-" + std::to_string(::getpid()) + ".err")).string();
  for (const std::string& command : commands) {
    SCOPED_TRACE(command);
    const std::string line = "env -u DISPLAY -u WAYLAND_DISPLAY '" + std::string(CGLAB_BINARY) + "' " + command +
                             " >/dev/full 2>'" + err + "'";
    const int raw = std::system(line.c_str());
    ASSERT_TRUE(WIFEXITED(raw));
    EXPECT_EQ(WEXITSTATUS(raw), 1);
    EXPECT_EQ(read_whole_file(err), "cglab: cannot write to standard output: No space left on device\n");
  }
  std::remove(err.c_str());
}

TEST(OutputCliStdout, AClosedStandardOutputIsAnError) {
  const std::string err =
      (fs::temp_directory_path() / ("cglab-closed-" + std::to_string(::getpid()) + ".err")).string();
  const int raw = std::system(("'" + std::string(CGLAB_BINARY) + "' homework >&- 2>'" + err + "'").c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 1);
  EXPECT_EQ(read_whole_file(err), "cglab: cannot write to standard output: Bad file descriptor\n");
  std::remove(err.c_str());
}

}  // namespace
}  // namespace cglab
