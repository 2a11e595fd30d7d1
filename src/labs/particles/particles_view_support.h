// Small pieces the particles view's files share: the profiling lap timer and two GL shorthands.
#pragma once

#include <chrono>
#include <string_view>

#include "core/math/vec.h"
#include "core/profiler.h"
#include "gl/draw.h"
#include "gl/gl.h"

namespace cglab {

// Profiling (the context's Profiler, enabled): finishes the GL work issued so far and charges the
// time since the last lap to the named section.
class LapTimer {
 public:
  explicit LapTimer(Profiler* profiler) : profiler_(profiler != nullptr && profiler->enabled() ? profiler : nullptr) {
    if (profiler_ != nullptr) glFinish(), last_ = std::chrono::steady_clock::now();
  }
  void lap(std::string_view section, bool finish = true) {
    if (profiler_ == nullptr) return;
    if (finish) glFinish();
    const auto now = std::chrono::steady_clock::now();
    profiler_->add(section, std::chrono::duration<double, std::milli>(now - last_).count());
    last_ = now;
  }
  // Charges `milliseconds` measured elsewhere (the splat rasterisation inside a lap).
  void add(std::string_view section, double milliseconds) {
    if (profiler_ != nullptr) profiler_->add(section, milliseconds);
  }

 private:
  Profiler* profiler_;
  std::chrono::steady_clock::time_point last_;
};

inline void vertex(const Vec3d& p) { glVertex3d(p.x, p.y, p.z); }

inline void sphere_at(const Vec3d& centre, double radius) {
  glPushMatrix();
  glTranslated(centre.x, centre.y, centre.z);
  gl::draw_sphere(radius);
  glPopMatrix();
}

}  // namespace cglab
