// The one small interface every lab implements. The app owns the window (or the headless
// context), calls setup() once with a current GL context, then per frame: update(dt), draw(), and
// — in a window — panel() inside the lab's ImGui window. Everything the user can change or do is
// declared once in controls() (core/controls.h); the panel, keys, --set, --input, --list-actions
// and record/replay are all generated from it.
#pragma once

#include <memory>
#include <string>

#include "core/controls.h"
#include "core/mouse_event.h"

namespace cglab {

class Lab {
 public:
  virtual ~Lab() = default;
  Lab() = default;
  Lab(const Lab&) = delete;
  Lab& operator=(const Lab&) = delete;

  // Creates GL resources; a GL (compatibility) context is current. Called once, before anything else.
  virtual void setup() {}
  // Frees GL resources while the context is still current.
  virtual void teardown() {}
  Controls& controls() { return controls_; }
  // Advances animation by dt seconds. Headless shots use dt = 1/60 per frame.
  virtual void update(double /*dt*/) {}
  // Draws the whole frame into the current framebuffer (viewport width × height, already set).
  virtual void draw(int width, int height) = 0;
  // Extra ImGui widgets below the generated parameter/action panel (labs/panel.h).
  virtual void panel() {}
  // Returns true if the lab consumed the event (ImGui gets it first in a window).
  virtual bool mouse(const MouseEvent& /*event*/) { return false; }
  // True while the lab wants continuous frames (simulation running, progressive render).
  virtual bool animating() const { return false; }
  // One line shown in the status bar of the window ("3 triangles", "12.4 Mrays/s").
  virtual std::string status() const { return {}; }
  // Headless pictures (`cglab shot`, the no-display gallery) call this before the first update:
  // work a window spreads over frames by the wall clock (the ray tracer's progressive passes) is
  // then done completely and the same way every time, so the picture depends on neither timing
  // nor the frame count (issue 17).
  virtual void set_offline(bool /*offline*/) {}

 protected:
  Controls controls_;
};

// One entry of the registration list (app/lab_registry.cpp).
struct LabInfo {
  const char* name;         // "raster"
  const char* title;        // "Scan conversion"
  const char* description;  // one line for the launcher
  std::unique_ptr<Lab> (*create)();  // nullptr: not built yet, shown as "coming"
  const char* gallery_input = "";    // actions that make the no-display gallery picture telling
  int gallery_frames = 30;           // animation frames before the gallery picture
};

}  // namespace cglab
