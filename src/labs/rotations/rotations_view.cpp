// See rotations_view.h. Drawing, input and the dump's GL half; the panel is in
// rotations_view_panel.cpp.
#include "labs/rotations/rotations_view.h"

#include <algorithm>
#include <cmath>

#include "gl/draw.h"
#include "gl/gl.h"
#include "helicopter/helicopter_model.h"

namespace cglab {

namespace {

using rotations::GlCall;

// Issues one recorded modeling call, exactly as the scheme listed it, and traces it.
void issue(const GlCall& call, TracedStack& stack) {
  switch (call.op) {
    case GlCall::Op::Translate:
      glTranslatef(static_cast<float>(call.vector.x), static_cast<float>(call.vector.y),
                   static_cast<float>(call.vector.z));
      break;
    case GlCall::Op::Rotate:
      glRotatef(static_cast<float>(call.degrees), static_cast<float>(call.vector.x), static_cast<float>(call.vector.y),
                static_cast<float>(call.vector.z));
      break;
    case GlCall::Op::MultMatrix:
      gl::mult_matrix(call.matrix);
      break;
  }
  stack.issued(call.text(), call.effect());
}

// Long thin world axes, shorter thick local ones: both x red, y green, z blue (gl/draw.h), told
// apart by size. The world axes reach past helicopters 2 and 3 so the rectangle reads at a glance;
// the local ones reach past the rotor tips and are drawn on top, since the tail boom (along +z)
// would otherwise hide the z axis.
constexpr double kWorldAxisLength = 9.5, kLocalAxisLength = 3.0;
constexpr double kFieldOfViewDeg = 40.0, kNear = 0.5, kFar = 300.0;
// The default camera frames the four helicopters in a view of kContentAspect at that field of
// view, with kMargin to spare (the labels above the top two, the skids of the bottom one); a
// narrower view sees more above and below instead of cutting them off at the sides, so all four
// are in sight at any aspect ratio.
constexpr double kContentAspect = 1.4, kMargin = 1.15;

}  // namespace

RotationsView::RotationsView(RotationsModel& model) : model_(model) {}

RotationsView::~RotationsView() = default;

void RotationsView::setup() {
  helicopter_ = std::make_unique<helicopter::Model>(helicopter::make_helicopter_model());
  model_handle_ = std::make_unique<ModelHandle>(upload_model(*helicopter_));
  part_angles_ = helicopter_->rest_angles();
}

void RotationsView::teardown() {
  if (model_handle_) release_model(*model_handle_);
  model_handle_.reset();
}

void RotationsView::draw(int width, int height) {
  view_width_ = width;
  view_height_ = height;
  glClearColor(0.93f, 0.94f, 0.96f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double aspect = static_cast<double>(width) / std::max(1, height);
  const double top = kNear * std::tan(radians(kFieldOfViewDeg) / 2) * kMargin * std::max(1.0, kContentAspect / aspect);
  glFrustum(-top * aspect, top * aspect, -top, top, kNear, kFar);
  projection_ = gl::current_projection();

  trace_.clear();
  TracedStack stack(&trace_);
  glMatrixMode(GL_MODELVIEW);
  stack.load_identity();
  // The view transform, under every helicopter's modeling transform.
  stack.mult(model_.view_matrix(), "glMultMatrixf(V)  V = look_at(orbit eye, centre, y)");
  readback_.view = gl::current_modelview();
  {
    gl::DebugGroup group("world-axes");
    stack.node("world-axes");
    gl::draw_axes(kWorldAxisLength, 1.5f);
  }
  const rotations::HelicopterFleet& fleet = model_.fleet();
  for (std::size_t i = 0; i < rotations::HelicopterFleet::kCount; ++i) {
    const std::string name = std::string("heli:") + fleet.orientation(i).scheme();
    gl::DebugGroup group(name);
    stack.push();  // isolates this helicopter's modeling transform from the next one's
    for (const GlCall& call : model_.display_calls(i)) issue(call, stack);
    readback_.modelviews[i] = gl::current_modelview();
    stack.node(name);
    // The one drawing function every helicopter uses (the spec: "place helicopter drawing steps
    // into a function"): the shared model at the current modelview, unlit, in its vertex colors.
    draw_model(*model_handle_, part_angles_, ModelDrawStyle{}, stack, name);
    if (model_.local_axes()) {
      glPushAttrib(GL_ENABLE_BIT);
      glDisable(GL_DEPTH_TEST);
      gl::draw_axes(kLocalAxisLength, 3.f);
      glPopAttrib();
    }
    stack.pop();
    // The difference view: cglab's local axes where the student's transform departs from them.
    if (const auto reference = model_.reference_calls_where_different(i); !reference.empty()) {
      stack.push();
      for (const GlCall& call : reference) issue(call, stack);
      glPushAttrib(GL_ENABLE_BIT);
      glDisable(GL_DEPTH_TEST);
      gl::draw_axes(kLocalAxisLength * 1.5f, 1.f);
      glPopAttrib();
      stack.pop();
    }
  }
}

bool RotationsView::mouse(const MouseEvent& event) {
  return drag_.handle(
      event, [this](double dx, double dy) { model_.orbit(dx, dy); }, [this](double notches) { model_.zoom(notches); });
}

void RotationsView::inspect(JsonWriter& json) const {
  const rotations::HelicopterFleet& fleet = model_.fleet();
  json.key("view").value(readback_.view);
  json.key("helicopters").begin_array();
  for (std::size_t i = 0; i < rotations::HelicopterFleet::kCount; ++i) {
    json.begin_object()
        .key("scheme")
        .value(fleet.orientation(i).scheme())
        .key("modelview")
        .value(readback_.modelviews[i]);
    model_.stored_state(json, i);
    json.end_object();
  }
  json.end_array();
}

}  // namespace cglab
