// The parent's side of the child process that runs a student's library (student_library.h).
#include "exercise/student_library.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>

#include "exercise/wire.h"

namespace cglab::exercise {

std::string CallOutcome::describe() const {
  switch (kind) {
    case Kind::done:
      return "done";
    case Kind::refused:
      return message;
    case Kind::missing:
      return "not in the library's table";
    case Kind::threw:
      return "threw an exception: " + message;
    case Kind::crashed:
      return message;
    case Kind::timed_out:
      return message;
    case Kind::invalid:
      return message;
  }
  return message;
}

std::string default_runner_path() {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return "cglab-exercise-runner";
  return (exe.parent_path() / "cglab-exercise-runner").string();
}

StudentLibrary::StudentLibrary(StudentOptions options) : options_(std::move(options)) {
  if (options_.runner.empty()) options_.runner = default_runner_path();
  // A child that dies while we write to it must not end cglab: writes then fail with EPIPE.
  signal(SIGPIPE, SIG_IGN);
}

StudentLibrary::~StudentLibrary() { stop(); }

bool StudentLibrary::start(long long deadline_ms) {
  int requests[2], answers[2];
  if (pipe2(requests, O_CLOEXEC) != 0) {
    load_error_ = std::string("cannot make a pipe: ") + std::strerror(errno);
    return false;
  }
  if (pipe2(answers, O_CLOEXEC) != 0) {
    close(requests[0]);
    close(requests[1]);
    load_error_ = std::string("cannot make a pipe: ") + std::strerror(errno);
    return false;
  }
  const std::string memory = std::to_string(options_.memory_mib);
  const char* argv[] = {options_.runner.c_str(), lab_name(options_.lab), options_.library.c_str(), memory.c_str(),
                        nullptr};
  const pid_t pid = fork();
  if (pid == 0) {
    // The child: only async-signal-safe calls until exec.
    dup2(requests[0], 0);
    dup2(answers[1], 1);
    execv(argv[0], const_cast<char* const*>(argv));
    _exit(127);
  }
  close(requests[0]);
  close(answers[1]);
  if (pid < 0) {
    close(requests[1]);
    close(answers[0]);
    load_error_ = std::string("cannot start a process: ") + std::strerror(errno);
    return false;
  }
  pid_ = pid;
  to_child_ = requests[1];
  from_child_ = answers[0];
  tried_ = true;
  Frame hello;
  bool timed_out = false;
  if (!read_frame(from_child_, hello, deadline_ms, &timed_out)) {
    const std::string ended = stop();
    load_error_ = timed_out ? "loading the library did not finish in time"
                            : "the library could not be loaded (" + ended + ", runner " + options_.runner + ")";
    return false;
  }
  if (hello.kind != static_cast<std::uint32_t>(Reply::done)) {
    load_error_ = hello.text;
    stop();
    return false;
  }
  available_.assign(exercise_functions(options_.lab).size(), false);
  for (std::size_t i = 0; i < available_.size() && i < hello.values.size(); ++i) available_[i] = hello.values[i] != 0;
  load_error_.clear();
  return true;
}

std::string StudentLibrary::stop() {
  if (pid_ < 0) return "not running";
  if (to_child_ >= 0) close(to_child_);
  if (from_child_ >= 0) close(from_child_);
  to_child_ = from_child_ = -1;
  int status = 0;
  pid_t ended = 0;
  // A child that closed its pipe is exiting; give it a moment, then make sure.
  for (int i = 0; i < 20 && ended == 0; ++i) {
    ended = waitpid(pid_, &status, WNOHANG);
    if (ended == 0) usleep(2000);
  }
  if (ended == 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return "stopped";
  }
  pid_ = -1;
  if (ended < 0) return "ended";
  if (WIFSIGNALED(status)) {
    const int signal_number = WTERMSIG(status);
    return "crashed (signal " + std::to_string(signal_number) + ", " + strsignal(signal_number) + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended";
}

bool StudentLibrary::loads() {
  if (pid_ >= 0) return true;
  if (tried_ && !load_error_.empty()) return false;
  return start(monotonic_ms() + 10000);
}

bool StudentLibrary::has(int index) {
  if (!loads()) return false;
  return index >= 0 && std::size_t(index) < available_.size() && available_[std::size_t(index)];
}

CallOutcome StudentLibrary::call(int index, std::vector<double> arguments, long long deadline_ms) {
  CallOutcome outcome;
  if (pid_ < 0 && !start(std::max(deadline_ms, monotonic_ms() + 10000))) {
    outcome.kind = CallOutcome::Kind::invalid;
    outcome.message = load_error_;
    return outcome;
  }
  if (std::size_t(index) >= available_.size() || !available_[std::size_t(index)]) {
    outcome.kind = CallOutcome::Kind::missing;
    return outcome;
  }
  Frame request{static_cast<std::uint32_t>(index), {}, std::move(arguments)};
  Frame reply;
  bool timed_out = false;
  if (!write_frame(to_child_, request) || !read_frame(from_child_, reply, deadline_ms, &timed_out)) {
    if (timed_out) {
      kill(pid_, SIGKILL);
      stop();
      outcome.kind = CallOutcome::Kind::timed_out;
      outcome.message = "did not finish in time (stopped)";
    } else {
      outcome.kind = CallOutcome::Kind::crashed;
      outcome.message = stop();
    }
    return outcome;
  }
  switch (static_cast<Reply>(reply.kind)) {
    case Reply::done:
      outcome.kind = CallOutcome::Kind::done;
      break;
    case Reply::refused:
      outcome.kind = CallOutcome::Kind::refused;
      break;
    case Reply::missing:
      outcome.kind = CallOutcome::Kind::missing;
      break;
    case Reply::threw:
      outcome.kind = CallOutcome::Kind::threw;
      break;
    default:
      outcome.kind = CallOutcome::Kind::invalid;
      break;
  }
  outcome.message = std::move(reply.text);
  outcome.values = std::move(reply.values);
  return outcome;
}

}  // namespace cglab::exercise
