// Checked standard output (see standard_output.h).
#include "core/standard_output.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/error.h"

namespace cglab {

namespace {

[[noreturn]] void fail(int error_number) {
  // A sticky stream error whose errno is gone (the failing write was earlier) still gets a reason.
  throw Error(std::string("cannot write to standard output: ") + std::strerror(error_number != 0 ? error_number : EIO));
}

}  // namespace

void prepare_standard_output() {
  // glibc ignores the size when given no buffer, so the buffer is ours (it outlives the stream:
  // close_standard_output runs in main, before static storage goes).
  static char buffer[std::size_t(1) << 20];
  if (!::isatty(1)) std::setvbuf(stdout, buffer, _IOFBF, sizeof buffer);
}

void write_standard_output(std::string_view bytes) {
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::ferror(stdout)) fail(errno);
}

void close_standard_output() {
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0 && !std::ferror(stdout);
  const int flush_error = errno;
  errno = 0;
  const bool closed = std::fclose(stdout) == 0;
  if (!flushed) fail(flush_error);
  if (!closed) fail(errno);
}

}  // namespace cglab
