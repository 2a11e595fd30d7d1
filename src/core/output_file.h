// The one output writer: every file cglab writes — PNG, 16-bit id PNG, state
// CSV, curve files, replay recordings — goes through here.
//
// - Checked before any work: a command adds its outputs while it reads its arguments, and a
//   target whose folder is missing or unwritable, or that is a directory, is refused then.
// - Atomic for regular files: the bytes go to a temporary beside the target, are fsynced, and the
//   temporary is renamed over the target. A symlink is followed to the file it names; that file is
//   replaced and the link is kept. An existing file keeps its permission bits (and, where the
//   process may, its owner); a new one gets 0666 less the umask.
// - In place for anything else: a device node or FIFO is opened and written, never replaced.
// - As it happens, for a log: AppendingOutput (a recording that must survive a kill) writes into
//   the target itself, each append at once, with the same checks, links, devices and modes, and
//   is not atomic by design.
// - All or nothing for a set: OutputFiles writes every temporary first and renames them only at
//   commit(); a set refuses the same file twice (by path after following links, and by device and
//   inode when it exists). Temporaries are removed on failure and on SIGINT/SIGTERM/SIGHUP
//   (temporary_files.h).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace cglab {

// Throws cglab::Error ("PATH: cannot write: ...") when `path` cannot be written.
void check_output_path(const std::string& path);

class OutputFiles {
 public:
  using Id = std::size_t;
  OutputFiles() = default;
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();  // an uncommitted set removes its temporaries; no target is touched

  // Checks `path` (as check_output_path) and that it is not a file already in the set.
  Id add(const std::string& path);
  // Writes the output's bytes to its temporary now (for a device or FIFO: keeps them for commit).
  void stage(Id id, std::string_view contents);
  // Writes device/FIFO outputs in place, then renames every temporary over its target. Every added
  // output must have been staged.
  void commit();

 private:
  struct Output {
    std::string path;       // as given
    std::string target;     // the file the bytes go to (symlinks followed)
    bool in_place = false;  // a device node or FIFO
    bool staged = false;
    std::string pending;    // in-place bytes, held until commit
    std::string temporary;  // beside `target`
    int slot = -1;          // temporary_files.h registration
  };
  void discard_temporaries() noexcept;
  std::vector<Output> outputs_;
};

// A set of one: check, stage, commit.
void write_output_file(const std::string& path, std::string_view contents);

// An output that grows as events happen: checked and opened (truncated, through any symlink, in
// place for a device or FIFO) when constructed; each append() is one write(2), so what was
// appended is in the file even if the process is killed right after.
class AppendingOutput {
 public:
  explicit AppendingOutput(const std::string& path);
  ~AppendingOutput();
  AppendingOutput(const AppendingOutput&) = delete;
  AppendingOutput& operator=(const AppendingOutput&) = delete;
  void append(std::string_view bytes);  // throws cglab::Error naming the path

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace cglab
