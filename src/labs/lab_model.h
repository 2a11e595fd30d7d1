// The GL-free half of a lab: everything a lab knows and does — its controls, its state,
// how it advances, what a click means, what the dumps print — with no GL, EGL, GLFW or ImGui.
// Tests, the command-line dumps and benches use a model without any GL context; the lab's view
// (labs/lab_view.h) only draws it and turns window input into model calls.
//
// A model lives in its lab's `model/` folder (src/labs/LAB/model/, target cglab::LAB_model), which
// scripts/check-layers.sh keeps GL-free.
#pragma once

#include <string>

#include "core/controls.h"
#include "core/json.h"
#include "labs/lab_context.h"

namespace cglab {

class LabModel {
 public:
  explicit LabModel(LabContext context) : context_(std::move(context)) {}
  virtual ~LabModel() = default;
  LabModel(const LabModel&) = delete;
  LabModel& operator=(const LabModel&) = delete;

  // Everything the user can change or do, declared once (core/controls.h): the panel, keys, --set,
  // --input, --list-actions and record/replay are all generated from it.
  Controls& controls() { return controls_; }
  const Controls& controls() const { return controls_; }
  const LabContext& context() const { return context_; }

  // Advances animation by dt seconds. Headless shots use dt = 1/60 per frame.
  virtual void update(double /*dt*/) {}
  // True while the model wants continuous frames (simulation running, progressive render).
  virtual bool animating() const { return false; }
  // One line for the window's status bar ("3 triangles", "12.4 Mrays/s").
  virtual std::string status() const { return {}; }
  // Headless pictures do completely and the same way every time what a window spreads over frames
  // by the wall clock: called before the first update.
  virtual void set_offline(bool /*offline*/) {}
  // The state the dumps print, as members of the JSON object being written (the caller opens and
  // closes the object). Views add what only drawing knows (GL read-backs) in LabView::inspect.
  virtual void inspect(JsonWriter& /*json*/) const {}

 protected:
  LabContext context_;
  Controls controls_;
};

}  // namespace cglab
