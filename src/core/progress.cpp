// See progress.h.
#include "core/progress.h"

#include <unistd.h>

#include <chrono>
#include <cmath>

namespace cglab {

namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string duration_text(double seconds) {
  const long s = std::lround(seconds);
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
  return std::to_string(s / 3600) + " h " + std::to_string(s % 3600 / 60) + " min";
}

}  // namespace

Progress::Progress(std::string what, std::string unit, std::uint64_t total)
    : Progress(std::move(what), std::move(unit), total, steady_seconds, stderr, ::isatty(STDERR_FILENO) == 1) {}

Progress::Progress(std::string what, std::string unit, std::uint64_t total, Clock clock, std::FILE* out, bool terminal)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      total_(total),
      clock_(std::move(clock)),
      out_(out),
      terminal_(terminal),
      start_(clock_()),
      next_report_(start_ + kQuietSeconds) {}

Progress::~Progress() {
  if (printed_ && terminal_) std::fputc('\n', out_);
}

void Progress::update(std::uint64_t done) {
  const double now = clock_();
  if (now < next_report_) return;
  print(done, now - start_);
  next_report_ = now + (terminal_ ? kTerminalInterval : kLogInterval);
}

void Progress::print(std::uint64_t done, double elapsed) {
  const double fraction = total_ > 0 ? static_cast<double>(done) / static_cast<double>(total_) : 0;
  std::string line = "cglab: " + what_ + ": " + std::to_string(static_cast<int>(std::floor(fraction * 100))) + "% (" +
                     std::to_string(done) + " of " + std::to_string(total_) + " " + unit_ + "), " +
                     duration_text(elapsed);
  if (fraction > 0) line += ", about " + duration_text(elapsed * (1 - fraction) / fraction) + " left";
  if (terminal_)
    std::fprintf(out_, "\r%s\033[K", line.c_str());  // rewritten in place; \033[K clears what was longer
  else
    std::fprintf(out_, "%s\n", line.c_str());
  std::fflush(out_);
  printed_ = true;
}

}  // namespace cglab
