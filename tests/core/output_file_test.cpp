// The output writer (core/output_file.h), checked on the file system itself:
// the file a symlink names is replaced and the link kept; a FIFO or device is written in place,
// never replaced; an existing file's mode is kept; a missing folder, a directory and the same file
// twice are refused before anything is written; a set is written whole or not at all; and a
// termination signal leaves no temporary behind.
#include "core/output_file.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;
using testing::read_whole_file;
using testing::write_whole_file;

class OutputFile : public ::testing::Test {
 protected:
  std::string at(const std::string& name) const { return folder_.at(name); }
  int entries() const { return static_cast<int>(folder_.names().size()); }
  bool any_temporary() const { return folder_.any_temporary(); }
  static mode_t mode_of(const std::string& path) {
    struct stat info {};
    EXPECT_EQ(::stat(path.c_str(), &info), 0) << path;
    return info.st_mode & 07777;
  }
  testing::ScratchFolder folder_{"cglab-output-file"};
  const fs::path& dir_ = folder_.path();
};

TEST_F(OutputFile, ReplacesWholeAndLeavesNoTemporaries) {
  write_output_file(at("out.txt"), "first");
  write_output_file(at("out.txt"), "second version");
  EXPECT_EQ(read_whole_file(at("out.txt")), "second version");
  EXPECT_EQ(entries(), 1);
}

TEST_F(OutputFile, WritesThroughASymlinkAndKeepsTheLink) {
  write_whole_file(at("real.txt"), "old");
  fs::create_symlink("real.txt", at("link.txt"));  // relative, as `ln -s` makes them
  write_output_file(at("link.txt"), "new contents");
  EXPECT_TRUE(fs::is_symlink(at("link.txt")));
  EXPECT_EQ(fs::read_symlink(at("link.txt")), "real.txt");
  EXPECT_EQ(read_whole_file(at("real.txt")), "new contents");
  EXPECT_FALSE(any_temporary());
}

TEST_F(OutputFile, ADanglingSymlinkCreatesTheFileItNames) {
  fs::create_directories(at("sub"));
  fs::create_symlink("sub/made.txt", at("link.txt"));
  write_output_file(at("link.txt"), "made through the link");
  EXPECT_TRUE(fs::is_symlink(at("link.txt")));
  EXPECT_EQ(read_whole_file(at("sub/made.txt")), "made through the link");
}

TEST_F(OutputFile, KeepsAnExistingFilesMode) {
  const mode_t old_mask = ::umask(022);
  write_whole_file(at("secret.txt"), "old");
  ASSERT_EQ(::chmod(at("secret.txt").c_str(), 0600), 0);
  write_output_file(at("secret.txt"), "still private");
  EXPECT_EQ(mode_of(at("secret.txt")), 0600u);
  ASSERT_EQ(::chmod(at("secret.txt").c_str(), 0640), 0);
  write_output_file(at("secret.txt"), "group may read");
  EXPECT_EQ(mode_of(at("secret.txt")), 0640u);
  ::umask(old_mask);
}

TEST_F(OutputFile, ANewFileGetsTheUmaskDefault) {
  const mode_t old_mask = ::umask(027);
  write_output_file(at("new.txt"), "x");
  EXPECT_EQ(mode_of(at("new.txt")), 0640u);
  ::umask(old_mask);
}

TEST_F(OutputFile, WritesAFifoInPlace) {
  ASSERT_EQ(::mkfifo(at("pipe").c_str(), 0644), 0);
  // A non-blocking reader is there first, so the writer's open() does not wait for one.
  const int reader = ::open(at("pipe").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  write_output_file(at("pipe"), "through the pipe");
  char buffer[64] = {};
  const ssize_t n = ::read(reader, buffer, sizeof buffer);
  ::close(reader);
  EXPECT_EQ(std::string(buffer, n > 0 ? static_cast<std::size_t>(n) : 0), "through the pipe");
  EXPECT_TRUE(fs::is_fifo(at("pipe")));
  EXPECT_EQ(entries(), 1);
}

TEST_F(OutputFile, WritesADeviceInPlaceThroughALink) {
  // A link to /dev/null rather than /dev/null itself: a writer that replaced its target would
  // replace only this link, not the system's /dev/null.
  fs::create_symlink("/dev/null", at("null"));
  write_output_file(at("null"), "discarded");
  EXPECT_TRUE(fs::is_symlink(at("null")));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(entries(), 1);
}

TEST_F(OutputFile, RefusesAMissingFolderOrADirectoryBeforeWriting) {
  try {
    check_output_path(at("nope/x.png"));
    ADD_FAILURE() << "a missing folder was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("folder '" + at("nope") + "' does not exist"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OutputFiles().add(at("nope/x.png")), Error);
  EXPECT_THROW(check_output_path(dir_.string()), Error);
  EXPECT_THROW(write_output_file(at("nope/x.png"), "x"), Error);
  EXPECT_EQ(entries(), 0);
}

TEST_F(OutputFile, RefusesTheSameFileTwiceInOneSet) {
  write_whole_file(at("a.png"), "a");
  fs::create_symlink("a.png", at("alias.png"));
  fs::create_hard_link(at("a.png"), at("hard.png"));
  OutputFiles outputs;
  outputs.add(at("a.png"));
  EXPECT_THROW(outputs.add(at("a.png")), Error);
  EXPECT_THROW(outputs.add(dir_.string() + "/./a.png"), Error);
  EXPECT_THROW(outputs.add(at("alias.png")), Error);
  EXPECT_THROW(outputs.add(at("hard.png")), Error);
  outputs.add(at("b.png"));
  EXPECT_THROW(outputs.add(at("b.png")), Error);  // not there yet: the same name is still the same file
}

TEST_F(OutputFile, ASetIsWrittenWholeOrNotAtAll) {
  write_whole_file(at("a.txt"), "old a");
  write_whole_file(at("b.txt"), "old b");
  {
    OutputFiles outputs;
    const auto a = outputs.add(at("a.txt"));
    outputs.add(at("b.txt"));
    outputs.stage(a, "new a");
    EXPECT_EQ(read_whole_file(at("a.txt")), "old a");  // staged, not yet in place
    // b is never produced (the command failed): the set goes out of scope uncommitted.
  }
  EXPECT_EQ(read_whole_file(at("a.txt")), "old a");
  EXPECT_EQ(read_whole_file(at("b.txt")), "old b");
  EXPECT_FALSE(any_temporary());
  OutputFiles outputs;
  const auto a = outputs.add(at("a.txt"));
  const auto b = outputs.add(at("b.txt"));
  outputs.stage(a, "new a");
  outputs.stage(b, "new b");
  outputs.commit();
  EXPECT_EQ(read_whole_file(at("a.txt")), "new a");
  EXPECT_EQ(read_whole_file(at("b.txt")), "new b");
  EXPECT_EQ(entries(), 2);
}

TEST_F(OutputFile, ATerminationSignalRemovesTheTemporaries) {
  for (const int signal_number : {SIGTERM, SIGINT}) {
    SCOPED_TRACE(signal_number);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      OutputFiles outputs;
      outputs.stage(outputs.add(at("big.bin")), std::string(1 << 20, 'x'));
      ::raise(signal_number);  // between staging and commit, as a Ctrl-C during a render would
      ::_exit(3);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << "status " << status;
    EXPECT_FALSE(any_temporary());
    EXPECT_EQ(entries(), 0);
  }
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// A recording (AppendingOutput) is its run's alone: a second one into the same file — another
// run, or a link to it — is refused before it truncates anything, and the first one's lines stay
// whole; once the first is closed the file may be recorded into again.
TEST(AppendingOutputLock, ASecondRecorderIntoTheSameFileIsRefusedAndTheFirstKeepsItsLines) {
  testing::ScratchFolder folder("cglab-appending-lock");
  const std::string path = folder.at("session.replay"), link = folder.at("link.replay");
  fs::create_symlink(path, link);
  {
    AppendingOutput first(path);
    first.append("0 action a\n");
    for (const std::string& other : {path, link}) {
      try {
        AppendingOutput second(other);
        ADD_FAILURE() << "a second recorder into " << other << " was not refused";
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("another cglab run is recording into it"), std::string::npos) << e.what();
      }
    }
    first.append("1 action b\n");
    first.sync();
    EXPECT_EQ(read_whole_file(path), "0 action a\n1 action b\n");
  }
  AppendingOutput again(path);
  again.append("0 action c\n");
  EXPECT_EQ(read_whole_file(path), "0 action c\n");
}

// Two names of one file: the same path spelled two ways, a symlink, a hard link; a missing file by
// the name it would get.
TEST(SameFile, TellsOneFileByAnyOfItsNames) {
  testing::ScratchFolder folder("cglab-same-file");
  const std::string a = folder.at("a.txt");
  write_whole_file(a, "x");
  fs::create_symlink(a, folder.at("sym.txt"));
  fs::create_hard_link(a, folder.at("hard.txt"));
  EXPECT_TRUE(same_file(a, folder.path().string() + "/./a.txt"));
  EXPECT_TRUE(same_file(a, folder.at("sym.txt")));
  EXPECT_TRUE(same_file(a, folder.at("hard.txt")));
  EXPECT_TRUE(same_file(folder.at("new.txt"), folder.path().string() + "/sub/../new.txt"));
  EXPECT_FALSE(same_file(a, folder.at("new.txt")));
}

}  // namespace
}  // namespace cglab
