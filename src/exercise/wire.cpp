// Frames over pipes (wire.h): u32 kind, u32 text bytes, the text, u64 value count, the values.
#include "exercise/wire.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>

#include "core/error.h"

namespace cglab::exercise {

double WireReader::get() {
  if (next_ >= values_.size()) throw Error("exercise: a message ended early");
  return values_[next_++];
}

int WireReader::get_int() {
  const double v = get();
  if (!(std::abs(v) < 2147483648.0) || v != std::floor(v)) throw Error("exercise: a message holds a bad integer");
  return static_cast<int>(v);
}

void WireReader::get(double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = get();
}

long long monotonic_ms() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<long long>(now.tv_sec) * 1000 + now.tv_nsec / 1000000;
}

namespace {

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t size, long long deadline_ms, bool* timed_out) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    if (deadline_ms >= 0) {
      const long long left = deadline_ms - monotonic_ms();
      if (left <= 0) {
        if (timed_out) *timed_out = true;
        return false;
      }
      pollfd waiting{fd, POLLIN, 0};
      const int ready = ::poll(&waiting, 1, static_cast<int>(left));
      if (ready < 0 && errno == EINTR) continue;
      if (ready < 0) return false;
      if (ready == 0) continue;  // the loop's deadline check decides
    }
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

bool write_frame(int fd, const Frame& frame) {
  const std::uint32_t header[2] = {frame.kind, static_cast<std::uint32_t>(frame.text.size())};
  const std::uint64_t count = frame.values.size();
  return write_all(fd, header, sizeof header) && write_all(fd, frame.text.data(), frame.text.size()) &&
         write_all(fd, &count, sizeof count) && write_all(fd, frame.values.data(), count * sizeof(double));
}

bool read_frame(int fd, Frame& frame, long long deadline_ms, bool* timed_out) {
  if (timed_out) *timed_out = false;
  std::uint32_t header[2] = {0, 0};
  if (!read_all(fd, header, sizeof header, deadline_ms, timed_out)) return false;
  if (header[1] > kMaxFrameText) return false;
  frame.kind = header[0];
  frame.text.assign(header[1], '\0');
  if (!read_all(fd, frame.text.data(), header[1], deadline_ms, timed_out)) return false;
  std::uint64_t count = 0;
  if (!read_all(fd, &count, sizeof count, deadline_ms, timed_out)) return false;
  if (count > kMaxFrameValues) return false;
  frame.values.resize(count);
  return read_all(fd, frame.values.data(), count * sizeof(double), deadline_ms, timed_out);
}

}  // namespace cglab::exercise
