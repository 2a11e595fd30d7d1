// Per-frame section timing (core/profiler.h).
#include "core/profiler.h"

namespace cglab {

const Profiler::Section* Profiler::find(std::string_view name) const {
  for (const auto& section : sections_)
    if (section.name == name) return &section;
  return nullptr;
}

void Profiler::add(std::string_view name, double milliseconds) {
  for (std::size_t i = 0; i < sections_.size(); ++i)
    if (sections_[i].name == name) {
      running_[i] = (running_[i] < 0 ? 0 : running_[i]) + milliseconds;
      return;
    }
  sections_.push_back({std::string(name)});
  running_.push_back(milliseconds);
}

void Profiler::end_frame() {
  for (std::size_t i = 0; i < sections_.size(); ++i) {
    if (running_[i] < 0) continue;
    Section& section = sections_[i];
    section.last_ms = running_[i];
    section.mean_ms = section.frames == 0 ? running_[i] : section.mean_ms + (running_[i] - section.mean_ms) / 16.0;
    ++section.frames;
    running_[i] = -1;
  }
}

}  // namespace cglab
