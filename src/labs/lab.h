// The one small interface the app drives every lab through. The app owns the window (or the
// headless context), calls setup() once with a current GL context, then per frame: update(dt),
// draw(), and — in a window — panel() inside the lab's ImGui window. Everything the user can change
// or do is declared once in controls() (core/controls.h); the panel, keys, --set, --input,
// --list-actions and record/replay are all generated from it.
//
// A lab is a GL-free model (labs/lab_model.h) and a view that draws it (labs/lab_view.h), joined
// by ModelViewLab below; the app sees only this interface and the registration list (LabInfo).
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "core/controls.h"
#include "core/json.h"
#include "core/mouse_event.h"
#include "labs/lab_context.h"
#include "labs/lab_model.h"
#include "labs/lab_view.h"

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
  virtual Controls& controls() { return controls_; }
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
  // nor the frame count.
  virtual void set_offline(bool /*offline*/) {}
  // The lab's state for the dumps, as members of the JSON object being written (model first, then
  // what the view read back from GL).
  virtual void inspect(JsonWriter& /*json*/) const {}
  // The GL-free model (every lab has one; null only for a Lab that is not a ModelViewLab, as in tests).
  virtual LabModel* model() { return nullptr; }

 protected:
  Controls controls_;
};

// A lab made of a model and the view that draws it: every call goes to the half it belongs to.
class ModelViewLab final : public Lab {
 public:
  ModelViewLab(std::unique_ptr<LabModel> model, std::unique_ptr<LabView> view)
      : model_(std::move(model)), view_(std::move(view)) {}
  void setup() override { view_->setup(); }
  void teardown() override { view_->teardown(); }
  Controls& controls() override { return model_->controls(); }
  void update(double dt) override { model_->update(dt); }
  void draw(int width, int height) override { view_->draw(width, height); }
  void panel() override { view_->panel(); }
  bool mouse(const MouseEvent& event) override { return view_->mouse(event); }
  bool animating() const override { return model_->animating(); }
  std::string status() const override { return model_->status(); }
  void set_offline(bool offline) override { model_->set_offline(offline); }
  void inspect(JsonWriter& json) const override {
    model_->inspect(json);
    view_->inspect(json);
  }
  LabModel* model() override { return model_.get(); }

 private:
  std::unique_ptr<LabModel> model_;
  std::unique_ptr<LabView> view_;  // after model_: destroyed first, as it refers to the model
};

// The one way a lab is put together: its model made from the context, and the view that draws it.
template <typename Model, typename View> std::unique_ptr<Lab> make_model_view_lab(const LabContext& context) {
  auto model = std::make_unique<Model>(context);
  auto view = std::make_unique<View>(*model);
  return std::make_unique<ModelViewLab>(std::move(model), std::move(view));
}

// One entry of the registration list (app/lab_registry.cpp).
struct LabInfo {
  const char* name;         // "raster"
  const char* title;        // "Scan conversion"
  const char* description;  // one line for the launcher
  // The whole lab (model and view) for a window or a headless shot; a GL context is current.
  std::unique_ptr<Lab> (*create)(const LabContext& context);
  // The model alone, for GL-free users (tests, dumps that need no picture).
  std::unique_ptr<LabModel> (*create_model)(const LabContext& context) = nullptr;
  const char* gallery_input = "";  // actions that make the no-display gallery picture telling
  int gallery_frames = 30;         // animation frames before the gallery picture
  // Whether the lab's model runs a student's library (LabContext::student_library, `--student`,
  // docs/exercises.md); the others refuse `--student` and point to `cglab grade`.
  bool runs_student_code = false;
};

}  // namespace cglab
