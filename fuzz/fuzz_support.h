// What every cglab fuzz target shares (docs/hardening.md): bad input must end in a cglab::Error —
// for file readers an InputError naming the file and a line that exists — and nothing else. Any
// other exception escapes LLVMFuzzerTestOneInput and terminates the process, which libFuzzer
// reports as a crash, like a sanitizer report, a timeout or an allocation over -malloc_limit_mb.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>

#include "core/error.h"

namespace cglab::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Stops the run with a message: an invariant of a reader did not hold.
[[noreturn]] inline void violated(const std::string& what) {
  std::fprintf(stderr, "fuzz invariant violated: %s\n", what.c_str());
  std::abort();
}

inline void require(bool condition, const std::string& what) {
  if (!condition) violated(what);
}

// Runs one reader on one input. A refusal must be a cglab::Error; an InputError must name `file`
// and a physical line from 0 (the file as a whole) to the input's last line. True if accepted.
template <class Read> bool expect_success_or_refusal(std::string_view input, const std::string& file, Read&& read) {
  try {
    read();
    return true;
  } catch (const InputError& e) {
    require(e.file() == file, "InputError names '" + e.file() + "' instead of '" + file + "'");
    long long lines = 1;
    for (char c : input) lines += c == '\n';
    require(e.line() >= 0 && e.line() <= lines, "InputError line " + std::to_string(e.line()) +
                                                    " outside the input's " + std::to_string(lines) +
                                                    " lines: " + e.what());
  } catch (const Error&) {
    // A refusal without a line (e.g. a value out of range): expected for bad input.
  }
  return false;
}

// One file per fuzzing process, rewritten for every input, for readers that take a path.
class ScratchFile {
 public:
  explicit ScratchFile(const char* suffix)
      : path_((access("/dev/shm", W_OK) == 0 ? std::string("/dev/shm") : std::string("/tmp")) + "/cglab-fuzz-" +
              std::to_string(getpid()) + suffix) {}
  ~ScratchFile() { std::remove(path_.c_str()); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  const std::string& write(std::string_view contents) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) violated("cannot write the scratch file " + path_);
    return path_;
  }

 private:
  std::string path_;
};

}  // namespace cglab::fuzz
