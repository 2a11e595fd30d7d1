// Temporary files that must not outlive the process: the output writer (output_file.h) registers
// each temporary it creates beside a target, and a SIGINT, SIGTERM or SIGHUP handler unlinks every
// registered one before the signal takes its usual course (docs/hardening.md).
#pragma once

#include <signal.h>

#include <string>

namespace cglab {

// While alive, blocks SIGINT, SIGTERM and SIGHUP in the calling thread, and holds one that another
// thread takes (the signal is process-wide: a pool worker may be the one that receives it) until
// the block ends, so that creating a temporary and registering it, or the renames of a commit,
// cannot be split by a signal.
class TerminationSignalsBlocked {
 public:
  TerminationSignalsBlocked();
  ~TerminationSignalsBlocked();
  TerminationSignalsBlocked(const TerminationSignalsBlocked&) = delete;
  TerminationSignalsBlocked& operator=(const TerminationSignalsBlocked&) = delete;

 private:
  sigset_t saved_;  // the previous signal mask
};

// Registers `path` for removal on a termination signal (installing the handlers the first time);
// returns a slot for unregister_temporary, or -1 when every slot is taken (the file is then
// removed only by the normal paths).
int register_temporary(const std::string& path);
void unregister_temporary(int slot);

}  // namespace cglab
