// See rotations_lab.h. Drawing and input; the panel is in rotations_lab_panel.cpp.
#include "labs/rotations/rotations_lab.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/rng.h"
#include "gl/draw.h"
#include "gl/gl.h"
#include "helicopter/helicopter_model.h"
#include "labs/model_drawing.h"
#include "core/math/orbit.h"

namespace cglab {

namespace {

using rotations::GlCall;

// Issues one recorded modeling call, exactly as the scheme listed it.
void issue(const GlCall& call) {
  switch (call.op) {
    case GlCall::Op::Translate:
      glTranslatef(static_cast<float>(call.vector.x), static_cast<float>(call.vector.y), static_cast<float>(call.vector.z));
      break;
    case GlCall::Op::Rotate:
      glRotatef(static_cast<float>(call.degrees), static_cast<float>(call.vector.x), static_cast<float>(call.vector.y),
                static_cast<float>(call.vector.z));
      break;
    case GlCall::Op::MultMatrix: gl::mult_matrix(call.matrix); break;
  }
}

// Long thin world axes, shorter thick local ones: both x red, y green, z blue (gl/draw.h), told
// apart by size. The world axes reach past helicopters 2 and 3 so the rectangle reads at a glance;
// the local ones reach past the rotor tips and are drawn on top, since the tail boom (along +z)
// would otherwise hide the z axis.
constexpr double kWorldAxisLength = 9.5, kLocalAxisLength = 3.0;
constexpr double kFieldOfViewDeg = 40.0, kNear = 0.5, kFar = 300.0;

}  // namespace

RotationsLab::RotationsLab() : fleet_(Vec2d{7.0, 6.0}) {
  for (const auto& input : rotations::all_inputs()) {
    const std::string name = input.name();
    // x/y/z turn positively, X/Y/Z (shifted) negatively.
    const std::string axis = name.substr(1);  // "X"
    const std::string key = input.sign > 0 ? std::string(1, "xyz"[static_cast<int>(input.axis)]) : axis;
    controls_.action(name, key,
                     "turn every helicopter 15 degrees " + std::string(input.sign > 0 ? "counter-clockwise" : "clockwise") +
                         " about " + axis + " (looking down +" + axis + " toward the origin), each in its own way",
                     [this, input] { turn(input); });
  }
  controls_.action("reset", "r", "all four helicopters back to the identity orientation", [this] { fleet_.reset(); });
  controls_.mouse("left-drag", "orbit the camera about the four helicopters");
  controls_.mouse("wheel", "move the camera closer or farther");
  controls_.mouse("right click", "the menu of the six rotations");
  controls_.action("gimbal", "g", "gimbal-lock demo: reset, then +Y six times (Euler Y = 90 deg); now try +X and +Z",
                   [this] { demonstrate_gimbal_lock(); });
  controls_.action("orthonormalize", "o", "re-orthonormalise the matrices and renormalise the quaternion now",
                   [this] { fleet_.repair(); });
  controls_.action("random1000", "n", "apply 1000 random inputs (watch the drift readout)", [this] { apply_random_inputs(1000); });
  controls_.boolean("reorthonormalize", &reorthonormalize_, "repair drift after every input (nearest rotation / renormalise)");
  controls_.boolean("local_axes", &local_axes_, "draw each helicopter's local axes");
  controls_.number("camera.azimuth", &azimuth_deg_, -180, 180, "orbit angle about the world y axis (degrees); drag to change");
  controls_.number("camera.elevation", &elevation_deg_, -89, 89, "orbit height angle (degrees); drag to change");
  controls_.number("camera.distance", &distance_, 6, 120, "distance from the rectangle's centre; scroll to change")
      .with_log_scale();
}

RotationsLab::~RotationsLab() = default;

void RotationsLab::setup() {
  model_ = std::make_unique<helicopter::Model>(helicopter::make_helicopter_model());
  model_handle_ = std::make_unique<ModelHandle>(upload_model(*model_));
  part_angles_ = model_->rest_angles();
}

void RotationsLab::teardown() {
  if (model_handle_) release_model(*model_handle_);
  model_handle_.reset();
}

void RotationsLab::turn(const rotations::RotationInput& input) {
  fleet_.apply(input);
  if (reorthonormalize_) fleet_.repair();
}

void RotationsLab::demonstrate_gimbal_lock() {
  fleet_.reset();
  for (int i = 0; i < 6; ++i) turn(*rotations::parse_input("+Y"));
}

void RotationsLab::apply_random_inputs(int count) {
  Rng rng(0x5eed0000u + random_batches_++);
  const auto& inputs = rotations::all_inputs();
  for (int i = 0; i < count; ++i) turn(inputs[static_cast<std::size_t>(rng.integer(0, 5))]);
}

Mat4d RotationsLab::view_matrix() const {
  const Vec3d centre = (fleet_.position(0) + fleet_.position(3)) * 0.5;
  const double az = radians(azimuth_deg_), el = radians(elevation_deg_);
  const Vec3d eye = centre + Vec3d{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)} * distance_;
  return look_at(eye, centre, Vec3d{0, 1, 0});
}

// The one drawing function every helicopter uses (the spec: "place helicopter drawing steps into a
// function"): the shared model at the current modelview, unlit, in its vertex colors.
void RotationsLab::draw_helicopter() const {
  ModelDrawStyle style;
  draw_model(*model_handle_, part_angles_, style);
}

void RotationsLab::draw(int width, int height) {
  glClearColor(0.93f, 0.94f, 0.96f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double aspect = static_cast<double>(width) / std::max(1, height);
  const double top = kNear * std::tan(radians(kFieldOfViewDeg) / 2);
  glFrustum(-top * aspect, top * aspect, -top, top, kNear, kFar);
  projection_ = gl::current_projection();

  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gl::mult_matrix(view_matrix());  // the view transform, under every helicopter's modeling transform
  readback_.view = gl::current_modelview();
  {
    gl::DebugGroup group("world-axes");
    gl::draw_axes(kWorldAxisLength, 1.5f);
  }
  for (std::size_t i = 0; i < rotations::HelicopterFleet::kCount; ++i) {
    gl::DebugGroup group(std::string("heli:") + fleet_.orientation(i).scheme());
    glPushMatrix();  // isolates this helicopter's modeling transform from the next one's
    for (const GlCall& call : fleet_.modeling_calls(i)) issue(call);
    readback_.modelviews[i] = gl::current_modelview();
    draw_helicopter();
    if (local_axes_) {
      glPushAttrib(GL_ENABLE_BIT);
      glDisable(GL_DEPTH_TEST);
      gl::draw_axes(kLocalAxisLength, 3.f);
      glPopAttrib();
    }
    glPopMatrix();
  }
}

bool RotationsLab::mouse(const MouseEvent& event) {
  switch (event.type) {
    case MouseEvent::Type::Press:
      if (event.button != 0) return false;
      dragging_ = true;
      last_x_ = event.x;
      last_y_ = event.y;
      return true;
    case MouseEvent::Type::Release:
      if (event.button != 0 || !dragging_) return false;
      dragging_ = false;
      return true;
    case MouseEvent::Type::Move: {
      if (!dragging_) return false;
      orbit_by_drag(azimuth_deg_, elevation_deg_, event.x - last_x_, event.y - last_y_);
      last_x_ = event.x;
      last_y_ = event.y;
      return true;
    }
    case MouseEvent::Type::Scroll:
      distance_ = zoom_by_scroll(distance_, event.scroll, 6.0, 120.0);
      return true;
  }
  return false;
}

std::string RotationsLab::status() const {
  char line[128];
  std::snprintf(line, sizeof line, "%zu inputs, worst drift %.2e%s", fleet_.history().size(), fleet_.worst_drift(),
                fleet_.euler().gimbal_locked() ? ", Euler helicopter in gimbal lock" : "");
  return line;
}

std::unique_ptr<Lab> make_rotations_lab(const LabContext& /*context*/) { return std::make_unique<RotationsLab>(); }

}  // namespace cglab
