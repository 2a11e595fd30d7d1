// The drawing half of a lab: a view draws its model with legacy OpenGL (the spec's own
// calls) and turns window input into model calls. It holds no state the model needs — a view can
// be dropped and made again (a new GL context, the browser) and the lab is the same.
#pragma once

#include "core/json.h"
#include "core/mouse_event.h"

namespace cglab {

class LabView {
 public:
  LabView() = default;
  virtual ~LabView() = default;
  LabView(const LabView&) = delete;
  LabView& operator=(const LabView&) = delete;

  // Creates GL resources; a GL (compatibility) context is current. Called once, before drawing.
  virtual void setup() {}
  // Frees GL resources while the context is still current.
  virtual void teardown() {}
  // Draws the whole frame into the current framebuffer (viewport width × height, already set).
  virtual void draw(int width, int height) = 0;
  // Extra ImGui widgets below the generated parameter/action panel (labs/panel.h).
  virtual void panel() {}
  // Returns true if the view consumed the event (ImGui gets it first in a window). Mapping window
  // pixels to the model (picking, the frame buffer's zoom) is the view's; what a pick means is the
  // model's.
  virtual bool mouse(const MouseEvent& /*event*/) { return false; }
  // What only drawing knows, added to the model's dump (e.g. modelviews read back from GL).
  virtual void inspect(JsonWriter& /*json*/) const {}
};

}  // namespace cglab
