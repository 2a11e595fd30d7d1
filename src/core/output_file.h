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

#include "core/input_file.h"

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
  // As add(), for a file cglab writes on its own (write_own_file): only a regular file or a
  // missing one is accepted, now and when it is staged.
  Id add_own_file(const std::string& path, InputFile::Links links);
  // Writes the output's bytes to its temporary now (for a device or FIFO: keeps them for commit).
  void stage(Id id, std::string_view contents);
  // Writes device/FIFO outputs in place, then renames every temporary over its target with
  // SIGINT, SIGTERM and SIGHUP blocked, so that a signal cannot split the set (a new -o beside an
  // old --ids): it takes effect once every rename is done. Every added output must have been staged.
  void commit();

 private:
  struct Output {
    std::string path;       // as given
    std::string target;     // the file the bytes go to (symlinks followed)
    bool in_place = false;  // a device node or FIFO
    bool own_file = false;  // add_own_file: a regular file or nothing
    InputFile::Links links = InputFile::Links::followed;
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

// A file cglab writes on its own, unasked (window.conf, the SPD scene cache; docs/hardening.md
// "Files cglab opens on its own"): a regular file or nothing may be there. A FIFO, a device or a
// directory — and with Links::refused a symbolic link — is refused ("not a regular file (a FIFO)"),
// never written in place, so that no write the user did not ask for can block or go where a link
// points. The bytes go to a new temporary (mkstemp: O_CREAT|O_EXCL, which never follows a link),
// renamed over the target as every output is.
void write_own_file(const std::string& path, std::string_view contents, InputFile::Links links);

// Whether two paths name one file: the same canonical name (links followed, a missing file by
// the name it would get), or the same device and inode (a hard link). For the checks that a run's
// files are distinct (`--record` beside its replay and outputs).
bool same_file(const std::string& a, const std::string& b);

// An output that grows as events happen: checked and opened (through any symlink, in place for a
// device or FIFO) when constructed; each append() is one write(2), so what was appended is in the
// file even if the process is killed right after. A regular file is this output's alone while it
// is open (an exclusive lock, taken before it is truncated): a second run recording into it is
// refused, and the first run's file stays whole.
class AppendingOutput {
 public:
  explicit AppendingOutput(const std::string& path);
  ~AppendingOutput();
  AppendingOutput(const AppendingOutput&) = delete;
  AppendingOutput& operator=(const AppendingOutput&) = delete;
  void append(std::string_view bytes);  // throws cglab::Error naming the path
  void sync();                          // fsync: complete on disk (a regular file)

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace cglab
