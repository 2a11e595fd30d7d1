// Per-frame timing of named sections (the step, the colours, the splat bands, the draw), shown in
// a lab's panel and printed by `cglab bench`. One profiler per app is handed to every lab through
// its LabContext (labs/lab_context.h), so no lab keeps its own stopwatch bookkeeping.
#pragma once

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

namespace cglab {

class Profiler {
 public:
  struct Section {
    std::string name;
    double last_ms = 0;    // this section's total in the last finished frame
    double mean_ms = 0;    // exponential mean over frames (weight 1/16), 0 before the first frame
    long long frames = 0;  // finished frames in which the section ran
  };

  // Disabled by default: a Scope then costs one branch, and nothing is recorded.
  void set_enabled(bool enabled) { enabled_ = enabled; }
  bool enabled() const { return enabled_; }

  // Adds `milliseconds` to the named section of the frame in progress.
  void add(std::string_view name, double milliseconds);
  // Closes the frame in progress: every section that ran gets its last_ms and mean_ms updated.
  void end_frame();
  void clear() {
    sections_.clear();
    running_.clear();
  }
  // In the order the sections first ran.
  const std::vector<Section>& sections() const { return sections_; }
  const Section* find(std::string_view name) const;

  // Times the enclosing block into `name` (a no-op on a null or disabled profiler).
  class Scope {
   public:
    Scope(Profiler* profiler, std::string_view name)
        : profiler_(profiler != nullptr && profiler->enabled() ? profiler : nullptr), name_(name) {
      if (profiler_ != nullptr) start_ = std::chrono::steady_clock::now();
    }
    ~Scope() {
      if (profiler_ != nullptr)
        profiler_->add(name_,
                       std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count());
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    Profiler* profiler_;
    std::string_view name_;
    std::chrono::steady_clock::time_point start_;
  };

 private:
  bool enabled_ = false;
  std::vector<Section> sections_;
  std::vector<double> running_;  // per section, the frame in progress's total (-1: did not run)
};

}  // namespace cglab
