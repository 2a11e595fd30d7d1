// The pieces of the second hardening round on their own (docs/hardening.md): window.conf keeps the
// user's lines and never waits on a FIFO; a multi-output commit is not split by a signal; the
// memory budget's sizes; the progress lines of long jobs; echoed text that could reorder a line is
// escaped.
#include <gtest/gtest.h>

#include <pwd.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "app/window_settings.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "core/output_file.h"
#include "core/progress.h"
#include "core/user_folders.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;
using testing::read_whole_file;
using testing::write_whole_file;

// Runs `work` in a child process; true when it exits within `seconds` (a child that hangs is killed).
bool finishes_within(double seconds, const std::function<void()>& work) {
  const pid_t child = ::fork();
  if (child == 0) {
    work();
    ::_exit(0);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(child, &status, WNOHANG) == child) return WIFEXITED(status) && WEXITSTATUS(status) == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(child, SIGKILL);
  ::waitpid(child, &status, 0);
  return false;
}

TEST(WindowConf, UnknownLinesAndCommentsAreKeptAndTheRestIsUsed) {
  const testing::ScratchFolder folder("cglab-window-conf");
  const std::string conf = folder.at("cglab/window.conf");
  fs::create_directories(folder.path() / "cglab");
  write_whole_file(conf,
                   "# my settings\n"
                   "width 1000   # wide enough\n"
                   "theme dark\n"
                   "height 700\n"
                   "panel_width lots\n"
                   "\n"
                   "open:raster/Parameters 1\n");
  // Before, the unknown `theme` made the whole file ignored (width 1280) and the save lost it.
  const WindowSettings read = load_window_settings(conf);
  EXPECT_EQ(read.width, 1000);
  EXPECT_EQ(read.height, 700);
  EXPECT_EQ(read.panel_width, 360);  // its line was bad: the default
  EXPECT_TRUE(read.open_sections.at("raster/Parameters"));
  WindowSettings changed = read;
  changed.width = 1100;
  changed.panel_shown = false;
  save_window_settings(conf, changed);
  EXPECT_EQ(read_whole_file(conf),
            "# my settings\n"
            "width 1100  # wide enough\n"
            "theme dark\n"
            "height 700\n"
            "panel_width 360\n"
            "\n"
            "open:raster/Parameters 1\n"
            "panel_shown 0\n");
}

TEST(WindowConf, AFifoIsNeverWaitedOn) {
  const testing::ScratchFolder folder("cglab-window-conf");
  const std::string conf = folder.at("window.conf");
  ASSERT_EQ(::mkfifo(conf.c_str(), 0600), 0);
  // Before, the save opened the FIFO for writing and waited for a reader: the window froze on quit.
  EXPECT_TRUE(finishes_within(10, [&] {
    const WindowSettings settings = load_window_settings(conf);
    save_window_settings(conf, settings);
  }));
  struct stat info {};
  ASSERT_EQ(::lstat(conf.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));  // refused, not replaced
}

TEST(WindowConf, TheSizeIsClampedToTheWindowLimitAndTheMemoryBudget) {
  const testing::ScratchFolder folder("cglab-window-conf");
  const std::string conf = folder.at("window.conf");
  write_whole_file(conf, "width 16384\nheight 16384\n");  // `gui --size` stops at 8192; this opened 16384²
  WindowSettings read = load_window_settings(conf);
  EXPECT_EQ(read.width, kMaxWindowSide);
  EXPECT_EQ(read.height, kMaxWindowSide);
  const std::uint64_t saved = memory_budget();
  set_memory_budget(std::uint64_t(16) << 20);  // 16 MiB at 16 bytes a pixel: 1024², so 1024x1024 at most
  write_whole_file(conf, "width 4096\nheight 2048\n");
  read = load_window_settings(conf);
  EXPECT_LE(std::uint64_t(read.width) * std::uint64_t(read.height) * kFrameBytesPerPixel, std::uint64_t(16) << 20);
  EXPECT_NEAR(static_cast<double>(read.width) / read.height, 2.0, 0.01);
  EXPECT_GE(read.width, 1440);
  set_memory_budget(saved);
}

// Sets environment variables for the life of the object (nullptr: unset), then puts them back.
class ScopedEnvironment {
 public:
  ScopedEnvironment(std::initializer_list<std::pair<const char*, const char*>> values) {
    for (const auto& [name, value] : values) {
      const char* old = std::getenv(name);
      saved_.emplace_back(name, old ? std::optional<std::string>(old) : std::nullopt);
      if (value)
        ::setenv(name, value, 1);
      else
        ::unsetenv(name);
    }
  }
  ~ScopedEnvironment() {
    for (const auto& [name, value] : saved_)
      if (value)
        ::setenv(name.c_str(), value->c_str(), 1);
      else
        ::unsetenv(name.c_str());
  }

 private:
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

// With HOME unset, the user's folders are those of the password database's home (before: ./cglab/
// for saved images and ./cglab/window.conf, in whatever folder the program was started from).
TEST(UserFolders, WithoutHomeThePasswordDatabasesHomeIsUsed) {
  const passwd* entry = ::getpwuid(::getuid());
  ASSERT_NE(entry, nullptr);
  const std::string home = entry->pw_dir;
  const ScopedEnvironment environment{{"HOME", nullptr}, {"XDG_CONFIG_HOME", nullptr}, {"XDG_PICTURES_DIR", nullptr}};
  EXPECT_EQ(settings_folder(), fs::path(home) / ".config" / "cglab");
  EXPECT_EQ(default_window_settings_path(), home + "/.config/cglab/window.conf");
  EXPECT_EQ(pictures_folder(), fs::path(home) / "cglab");
  EXPECT_EQ(user_files_folder(), fs::path(home) / "cglab");
}

// A commit of two outputs killed at random moments: both files are always of one generation.
// Before, a SIGTERM between the two renames left a new first file beside an old second one.
TEST(OutputCommit, ASignalNeverSplitsASet) {
  const testing::ScratchFolder folder(fs::exists("/dev/shm") ? "/dev/shm/cglab-commit" : "cglab-commit");
  const std::string a = folder.at("a"), b = folder.at("b");
  std::mt19937 random(7);
  for (int round = 0; round < 60; ++round) {
    write_whole_file(a, "0");
    write_whole_file(b, "0");
    const pid_t child = ::fork();
    if (child == 0) {
      for (long long generation = 1;; ++generation) {
        OutputFiles set;
        const auto first = set.add(a), second = set.add(b);
        set.stage(first, std::to_string(generation));
        set.stage(second, std::to_string(generation));
        set.commit();
      }
    }
    std::this_thread::sleep_for(std::chrono::microseconds(2000 + random() % 20000));
    ::kill(child, SIGTERM);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
    ASSERT_EQ(read_whole_file(a), read_whole_file(b)) << "round " << round;
  }
}

TEST(MemoryBudget, SizesAreReadAndPrintedInBinaryUnits) {
  EXPECT_EQ(parse_memory_size("512M"), std::uint64_t(512) << 20);
  EXPECT_EQ(parse_memory_size("4G"), std::uint64_t(4) << 30);
  EXPECT_EQ(parse_memory_size("1.5GiB"), std::uint64_t(3) << 29);
  EXPECT_EQ(parse_memory_size("64k"), std::uint64_t(64) << 10);
  EXPECT_EQ(parse_memory_size("100000"), 100000u);
  EXPECT_EQ(parse_memory_size("2TB"), std::uint64_t(2) << 40);
  for (const char* bad : {"", "G", "-1G", "0", "4X", "1e3", "nan", "9999999999T", "4 G"})
    EXPECT_FALSE(parse_memory_size(bad)) << bad;
  EXPECT_EQ(format_memory_size(512), "512 bytes");
  EXPECT_EQ(format_memory_size(std::uint64_t(3) << 29), "1.5 GiB");
  EXPECT_EQ(format_memory_size(std::uint64_t(88) << 20), "88 MiB");
  EXPECT_EQ(memory_product(std::uint64_t(1) << 40, std::uint64_t(1) << 40), ~std::uint64_t(0));  // saturates
  const std::uint64_t saved = memory_budget();
  set_memory_budget(1000);
  EXPECT_NO_THROW(check_memory(1000, "x"));
  try {
    check_memory(1001, "a 2x2 frame");
    ADD_FAILURE() << "expected a MemoryBudgetError";
  } catch (const MemoryBudgetError& e) {
    EXPECT_STREQ(e.what(),
                 "a 2x2 frame needs about 1001 bytes, over the memory budget of 1000 bytes (raise it with "
                 "--max-memory SIZE or CGLAB_MAX_MEMORY)");
  }
  set_memory_budget(saved);
}

// A clock the test moves, and what Progress printed.
struct ProgressRun {
  double now = 100;
  std::string printed;
  void run(bool terminal, const std::function<void(Progress&, double&)>& steps) {
    char* buffer = nullptr;
    std::size_t size = 0;
    std::FILE* out = ::open_memstream(&buffer, &size);
    {
      Progress progress(
          "particles run", "steps", 1000, [this] { return now; }, out, terminal);
      steps(progress, now);
    }
    std::fclose(out);
    printed.assign(buffer, size);
    std::free(buffer);
  }
};

TEST(Progress, SilentForTwoSecondsThenALineEveryFiveWithTheTimeLeft) {
  // 1000 steps of 1/128 s (exact in binary): 7.8 s in all.
  const auto steps = [](double seconds_each) {
    return [seconds_each](Progress& p, double& now) {
      const double start = now;
      for (int step = 0; step < 1000; ++step) {
        now = start + step * seconds_each;
        p.update(static_cast<std::uint64_t>(step));
      }
    };
  };
  ProgressRun log;
  log.run(false, steps(1.0 / 128));
  // Lines at 2 s (step 256: 25.6 %, so 2 · 0.744 / 0.256 = 5.8 s left) and 7 s (step 896).
  EXPECT_EQ(log.printed,
            "cglab: particles run: 25% (256 of 1000 steps), 2 s, about 6 s left\n"
            "cglab: particles run: 89% (896 of 1000 steps), 7 s, about 1 s left\n");
  ProgressRun quick;
  quick.run(false, steps(1.0 / 1024));
  EXPECT_EQ(quick.printed, "");  // under a second: nothing
  ProgressRun terminal;
  terminal.run(true, steps(1.0 / 128));
  // Rewritten in place every quarter second (2, 2.25, …, 7.75 s: 24 times), then ended with a newline.
  EXPECT_EQ(terminal.printed.rfind("\rcglab: particles run: 25% (256 of 1000 steps), 2 s, about 6 s left\033[K", 0),
            0u);
  EXPECT_EQ(std::count(terminal.printed.begin(), terminal.printed.end(), '\r'), 24);
  EXPECT_EQ(terminal.printed.back(), '\n');
  EXPECT_EQ(std::count(terminal.printed.begin(), terminal.printed.end(), '\n'), 1);
}

TEST(Messages, CharactersThatReorderOrBreakALineAreEscaped) {
  // U+202E right-to-left override, U+2067 right-to-left isolate, U+200F mark, U+2028 line
  // separator, U+0085 next line (C1): escaped byte by byte. é and → are shown as they are.
  EXPECT_EQ(escape_for_message("a\u202Eb\u2067c\u200Fd\u2028e\u0085f"),
            "a\\xE2\\x80\\xAEb\\xE2\\x81\\xA7c\\xE2\\x80\\x8Fd\\xE2\\x80\\xA8e\\xC2\\x85f");
  EXPECT_EQ(escape_for_message("caf\u00E9 \u2192 ok"), "caf\u00E9 \u2192 ok");
  // Cut at 40 bytes, never inside a character: 39 'x' then é (2 bytes) is cut before the é.
  EXPECT_EQ(quote_token(std::string(39, 'x') + "\u00E9" + std::string(10, 'y')),
            "'" + std::string(39, 'x') + "\u2026' (51 bytes)");
  EXPECT_EQ(quote_token("\u202E"), "'\\xE2\\x80\\xAE'");
}

}  // namespace
}  // namespace cglab
