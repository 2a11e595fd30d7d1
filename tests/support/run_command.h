// Test helper shared by every command-line test: runs the built cglab (CGLAB_BINARY) through the
// shell and captures its exit status, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace cglab::testing {

struct CommandResult {
  int status = -1;  // exit status, or -1 if the command did not exit normally
  std::string out, err;
};

inline std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_whole_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// `arguments` is appended to the cglab path as shell words (callers quote what needs quoting);
// `prefix` goes before it (an environment change such as "env -u DISPLAY", or "xvfb-run -a").
// `scratch` names the capture files; the process id and a counter are added, since CTest runs tests
// (separate processes) in parallel and one test may run several commands.
inline CommandResult run_cglab(const std::string& arguments, const std::string& scratch,
                               const std::string& prefix = "") {
  static int counter = 0;
  const std::string unique = scratch + "." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  const std::string out_path = unique + ".out", err_path = unique + ".err";
  const std::string command =
      prefix + " '" + CGLAB_BINARY + "' " + arguments + " >'" + out_path + "' 2>'" + err_path + "'";
  const int raw = std::system(command.c_str());
  CommandResult result;
  result.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
  result.out = read_whole_file(out_path);
  result.err = read_whole_file(err_path);
  std::remove(out_path.c_str());
  std::remove(err_path.c_str());
  return result;
}

}  // namespace cglab::testing
