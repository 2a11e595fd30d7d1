// Lab 3's front-end (Assignment 3 Parts I and II). How each object in the scene is made:
//   helicopters  our own generated surfaces (helicopter/helicopter_model.h lists them: tapered
//                superellipsoid fuselage with analytic normals and texture coordinates, ellipsoid
//                canopy, boxes, cylinders) — no modelers, loaders or glut/glu shapes;
//   ground       a 48×48 grid of quads generated here (normal +y, repeating texture coordinates),
//                so the per-vertex fixed-function lighting shows the point light's falloff;
//   light marker our superellipsoid generator with exponents 1 (a sphere), unlit;
//   axes         lines with cone arrowheads (gl/draw.h);
//   textures     assets/textures/fuselage.png and ground.png, made by our script
//                assets/textures/make_textures.py (no outside images).
// Drawing is a walk of flight::FlightScene's graph: glPushMatrix, one glMultMatrixf per edge,
// glPopMatrix on return; each node in a KHR_debug group named by its dump path.
#include "labs/flight/flight_lab.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/data_paths.h"
#include "core/error.h"
#include "gl/draw.h"
#include "helicopter/surfaces.h"

namespace cglab {

namespace {

constexpr double kPoseStepDeg = 5, kForwardStep = 0.5;
constexpr double kAzimuthStep = 10, kElevationStep = 5, kDistanceStep = 1;
constexpr double kWorldAxisLength = 3, kBodyAxisLength = 2.2, kPartAxisLength = 0.8;
const Vec3f kSky{0.55f, 0.72f, 0.92f};
const Vec3f kTints[flight::FlightScene::kHelicopters] = {{1.0f, 0.38f, 0.28f}, {0.35f, 0.6f, 1.0f}};

helicopter::Mesh make_ground_mesh(const flight::Ground& g) {
  helicopter::Mesh mesh = helicopter::parametric_grid(g.grid, g.grid, [&g](double u, double v) {
    return helicopter::SurfacePoint{{-g.half_size + 2 * g.half_size * u, g.y, g.half_size - 2 * g.half_size * v}, {0, 1, 0}};
  });
  for (auto& vertex : mesh.vertices) vertex.uv = vertex.uv * static_cast<float>(g.texture_repeats);
  return mesh;
}

const helicopter::Material& ground_material() {
  static const helicopter::Material m = helicopter::make_material({0.92f, 0.95f, 0.80f}, 0.25f, 12.f, 0.45f);
  return m;
}

void light_vector(GLenum name, const Vec4f& v) {
  const float rgba[4] = {v.x, v.y, v.z, v.w};
  glLightfv(GL_LIGHT0, name, rgba);
}

}  // namespace

FlightLab::FlightLab() : model_(helicopter::make_helicopter_model()), scene_(model_) { declare_controls(); }

void FlightLab::declare_controls() {
  auto& c = controls_;
  auto& cam = scene_.camera;
  c.integer("controlled", &controlled_, 0, flight::FlightScene::kHelicopters - 1, "which helicopter the keys fly");
  c.number("camera.azimuth", &cam.azimuth_deg, -360, 360, "camera azimuth about the followed helicopter (degrees)");
  c.number("camera.elevation", &cam.elevation_deg, flight::CameraState::kMinElevation, flight::CameraState::kMaxElevation,
           "camera elevation above the helicopter (degrees)");
  c.number("camera.distance", &cam.distance, flight::CameraState::kMinDistance, flight::CameraState::kMaxDistance,
           "camera distance from the helicopter");
  c.integer("camera.follows", &cam.follows, 0, flight::FlightScene::kHelicopters - 1, "which helicopter the camera follows");
  c.boolean("camera.chase", &cam.chase, "the camera also turns with the helicopter (off: it only translates with it)");
  c.vector3("light.position", &scene_.light.position, -30, 30, "point light position in world coordinates");
  c.boolean("axes", &show_axes_, "draw the world and helicopter body axes");
  c.boolean("axes.parts", &show_part_axes_, "also draw every subpart's local axes");
  c.boolean("textures", &textures_, "texture the fuselages and the ground (GL_MODULATE)");
  c.boolean("shadows", &shadows_, "planar projected shadows on the ground");
  c.boolean("shadows.stencil", &stencil_, "stencil the shadows (off: see double darkening and spill past the ground)");
  c.number("shadows.alpha", &shadow_alpha_, 0, 1, "how much a shadow darkens the ground");
  c.number("camera.fovy", &fovy_deg_, 10, 120, "vertical field of view (degrees)");

  // Flying: the keys act on the controlled helicopter, heliK.* on helicopter K.
  struct PoseAction {
    const char* name;
    const char* key_plus;
    const char* key_minus;
    void (flight::HelicopterState::*turn)(double);
    double step;
    const char* what;
  };
  const PoseAction pose_actions[] = {
      {"pitch", "s", "w", &flight::HelicopterState::pitch, kPoseStepDeg, "pitch about local x (+: nose up)"},
      {"yaw", "a", "d", &flight::HelicopterState::yaw, kPoseStepDeg, "yaw about local y (+: nose left)"},
      {"roll", "q", "e", &flight::HelicopterState::roll, kPoseStepDeg, "roll about local z"},
      {"forward", "Up", "Down", &flight::HelicopterState::forward, kForwardStep, "move along the nose (local -z)"},
  };
  for (const auto& a : pose_actions)
    for (const int sign : {1, -1}) {
      const std::string suffix = sign > 0 ? "+" : "-";
      const double step = sign * a.step;
      const auto turn = a.turn;
      c.action(std::string(a.name) + suffix, sign > 0 ? a.key_plus : a.key_minus,
               std::string(a.what) + " (controlled helicopter)",
               [this, turn, step] { scene_.fly(controlled_, turn, step); });
      for (int k = 0; k < flight::FlightScene::kHelicopters; ++k)
        c.action(flight::FlightScene::helicopter_path(k) + "." + a.name + suffix, "", std::string(a.what) + ", helicopter " + std::to_string(k),
                 [this, turn, step, k] { scene_.fly(k, turn, step); });
    }
  c.action("select", "Tab", "fly the other helicopter", [this] { controlled_ = (controlled_ + 1) % flight::FlightScene::kHelicopters; });
  c.mouse("left-drag", "turn the follow camera about the helicopter (azimuth and elevation)");
  c.mouse("wheel", "camera distance");

  // Subparts: one +/- pair per movable part of the model, for each helicopter.
  struct PartKeys {
    const char* part;
    const char* plus;
    const char* minus;
    double step;
  };
  const PartKeys part_keys[] = {{"door", "o", "O", 15}, {"mast", "t", "T", 5}, {"rotor", "u", "U", 15}, {"tail_rotor", "i", "I", 15}};
  for (std::size_t p = 1; p < model_.parts.size(); ++p) {
    const helicopter::Part& part = model_.parts[p];
    if (!part.joint.movable()) continue;
    const PartKeys* keys = nullptr;
    for (const auto& pk : part_keys)
      if (part.name == pk.part) keys = &pk;
    const double step = keys ? keys->step : 10;
    for (const int sign : {1, -1}) {
      const std::string suffix = sign > 0 ? "+" : "-";
      const std::string what = "turn " + part.path + (part.joint.continuous ? " (spins)" : " (limited joint)");
      c.action(part.name + suffix, keys ? (sign > 0 ? keys->plus : keys->minus) : "", what + ", controlled helicopter",
               [this, p, step, sign] { scene_.move_part(controlled_, p, sign * step); });
      for (int k = 0; k < flight::FlightScene::kHelicopters; ++k)
        c.action(flight::FlightScene::helicopter_path(k) + "." + part.name + suffix, "", what + ", helicopter " + std::to_string(k),
                 [this, p, step, sign, k] { scene_.move_part(k, p, sign * step); });
    }
  }
  c.action("rotors", "p", "start/stop the rotors of the controlled helicopter", [this] {
    auto& h = scene_.helicopters[static_cast<std::size_t>(controlled_)];
    h.rotors_spinning = !h.rotors_spinning;
  });
  for (int k = 0; k < flight::FlightScene::kHelicopters; ++k)
    c.action(flight::FlightScene::helicopter_path(k) + ".rotors", "", "start/stop helicopter " + std::to_string(k) + "'s rotors",
             [this, k] { auto& h = scene_.helicopters[static_cast<std::size_t>(k)]; h.rotors_spinning = !h.rotors_spinning; });

  // Camera.
  const auto camera_step = [this](double flight::CameraState::*field, double step) {
    return [this, field, step] {
      scene_.camera.*field += step;
      scene_.camera.clamp();
    };
  };
  c.action("camera.azimuth+", "Right", "orbit the camera (azimuth +)", camera_step(&flight::CameraState::azimuth_deg, kAzimuthStep));
  c.action("camera.azimuth-", "Left", "orbit the camera (azimuth -)", camera_step(&flight::CameraState::azimuth_deg, -kAzimuthStep));
  c.action("camera.elevation+", "PageUp", "raise the camera", camera_step(&flight::CameraState::elevation_deg, kElevationStep));
  c.action("camera.elevation-", "PageDown", "lower the camera", camera_step(&flight::CameraState::elevation_deg, -kElevationStep));
  c.action("camera.distance+", "-", "move the camera away", camera_step(&flight::CameraState::distance, kDistanceStep));
  c.action("camera.distance-", "+", "move the camera closer", camera_step(&flight::CameraState::distance, -kDistanceStep));
  c.action("camera.follow", "c", "follow the other helicopter",
           [this] { scene_.camera.follows = (scene_.camera.follows + 1) % flight::FlightScene::kHelicopters; });

  // Light.
  const char* axis_names[3] = {"x", "y", "z"};
  for (std::size_t axis = 0; axis < 3; ++axis)
    for (const int sign : {1, -1}) {
      const std::string name = std::string("light.") + axis_names[axis] + (sign > 0 ? "+" : "-");
      const std::string key = sign > 0 ? std::string(1, static_cast<char>('x' + axis)) : std::string(1, static_cast<char>('X' + axis));
      c.action(name, key, std::string("move the light along world ") + axis_names[axis],
               [this, axis, sign] { scene_.light.position[axis] += sign * flight::LightState::kStep; });
    }
  c.action("light.ambient", "1", "switch the light's ambient term", [this] { scene_.light.ambient = !scene_.light.ambient; });
  c.action("light.diffuse", "2", "switch the light's diffuse term", [this] { scene_.light.diffuse = !scene_.light.diffuse; });
  c.action("light.specular", "3", "switch the light's specular term", [this] { scene_.light.specular = !scene_.light.specular; });
  c.action("reset", "r", "start poses, camera and light", [this] { scene_.reset(); controlled_ = 0; });
  // Axes: b for the world and body axes, shift+b (B) for the finer level, every subpart's axes.
  c.action("axes.toggle", "b", "show or hide the world and helicopter body axes", [this] { show_axes_ = !show_axes_; });
  c.action("axes.parts.toggle", "B", "show or hide every subpart's local axes", [this] { show_part_axes_ = !show_part_axes_; });
}

void FlightLab::setup() {
  model_handle_ = upload_model(model_);
  ground_ = gl::upload(make_ground_mesh(scene_.ground));
  fuselage_texture_ = gl::upload_texture(read_image(find_asset("textures/fuselage.png").string()));
  ground_texture_ = gl::upload_texture(read_image(find_asset("textures/ground.png").string()));
}

void FlightLab::teardown() {
  release_model(model_handle_);
  gl::release(ground_);
  gl::release_texture(fuselage_texture_);
  gl::release_texture(ground_texture_);
}

void FlightLab::update(double dt) { scene_.update(dt); }

bool FlightLab::animating() const {
  for (const auto& h : scene_.helicopters)
    if (h.rotors_spinning) return true;
  return false;
}

std::string FlightLab::status() const {
  char line[160];
  const Vec3d p = scene_.helicopters[static_cast<std::size_t>(controlled_)].pose.translation();
  std::snprintf(line, sizeof line, "flying heli%d at (%.1f, %.1f, %.1f), camera follows heli%d, %zu triangles per helicopter", controlled_,
                p.x, p.y, p.z, scene_.camera.follows, model_.triangle_count());
  return line;
}

ModelDrawStyle FlightLab::helicopter_style(int k) const {
  ModelDrawStyle style;
  style.materials = true;
  style.tint = kTints[k];
  if (textures_) {
    const GLuint texture = fuselage_texture_;
    style.texture = [texture](helicopter::TextureSlot slot) { return slot == helicopter::TextureSlot::Fuselage ? texture : 0u; };
  }
  return style;
}

void FlightLab::draw(int width, int height) {
  glClearColor(kSky.x, kSky.y, kSky.z, 1.f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);  // every mesh is closed and wound outward; the ground shows only from above
  glShadeModel(GL_SMOOTH);

  const flight::Frustum f = flight::perspective(fovy_deg_, double(width) / std::max(height, 1), 0.5, 300);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(f.left, f.right, f.bottom, f.top, f.near, f.far);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  set_up_lighting();
  main_pass_nodes_.clear();
  const std::vector<flight::SceneNode> nodes = scene_.graph();
  walk(nodes, 0);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
}

void FlightLab::set_up_lighting() {
  const float black[4] = {0, 0, 0, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);  // all ambient light comes from the switchable light
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  // Specular added after texturing, so highlights stay white on textured surfaces.
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  light_vector(GL_AMBIENT, scene_.light.ambient_rgba());
  light_vector(GL_DIFFUSE, scene_.light.diffuse_rgba());
  light_vector(GL_SPECULAR, scene_.light.specular_rgba());
  glEnable(GL_LIGHT0);
}

// One node: its debug group opens before its transform; push, the edge's one transform, read the
// modelview back, draw, visit the children, pop.
void FlightLab::walk(const std::vector<flight::SceneNode>& nodes, std::size_t index) {
  const flight::SceneNode& node = nodes[index];
  gl::DebugGroup group(node.path);
  glPushMatrix();
  gl::mult_matrix(node.edge);
  main_pass_nodes_.push_back({node.path, gl::current_modelview()});
  if (node.helicopter < 0) {
    draw_world_contents();
  } else {
    glEnable(GL_LIGHTING);
    draw_model_part(model_handle_, node.part, helicopter_style(node.helicopter));
  }
  for (const std::size_t child : node.children) walk(nodes, child);
  // A helicopter's axes come after its whole subtree (the children popped back to this frame)
  // and ignore depth, so the axes of parts inside the body still show.
  if (node.helicopter >= 0 && (node.part == 0 ? show_axes_ : show_part_axes_)) {
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_DEPTH_TEST);
    gl::draw_axes(node.part == 0 ? kBodyAxisLength : kPartAxisLength);
    glPopAttrib();
  }
  glPopMatrix();
}

// At the world node (modelview = viewing transform): the light's position, the ground, the
// shadows, the light marker and the world axes.
void FlightLab::draw_world_contents() {
  const Vec3d& lp = scene_.light.position;
  const float position[4] = {float(lp.x), float(lp.y), float(lp.z), 1.f};
  glLightfv(GL_LIGHT0, GL_POSITION, position);  // transformed by the current (world) modelview
  {
    gl::DebugGroup group("ground");
    draw_ground(shadows_ && stencil_);
  }
  if (shadows_) draw_shadows();
  draw_light_marker();
  if (show_axes_) {
    gl::DebugGroup group("world-axes");
    gl::draw_axes(kWorldAxisLength);
  }
}

void FlightLab::draw_ground(bool mark_stencil) {
  if (mark_stencil) {  // stencil 1 wherever the ground is visible: shadows may go only there
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  }
  glEnable(GL_LIGHTING);
  gl::apply_material(ground_material());
  if (textures_) {
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, ground_texture_);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  }
  gl::draw(ground_);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_STENCIL_TEST);
}

// Each helicopter again, flattened onto the ground by the shadow matrix from the light, as a
// translucent black. Depth test off (the ground is the only thing drawn so far, so nothing can be
// in front; no z-fighting with the ground); with the stencil, a pixel is darkened at most once
// (1 -> 2 on the first shadow fragment, later ones fail) and only where the ground is.
void FlightLab::draw_shadows() {
  // A shadow is where the light's direct (diffuse and specular) part is blocked; with both
  // switched off there is nothing to block, as with ambient light in the world.
  if (!scene_.light.diffuse && !scene_.light.specular) return;
  gl::DebugGroup group("shadows");
  glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_DEPTH_TEST);
  // Every mesh is closed, so the flattened triangles of either facing alone cover its whole
  // shadow: culling one facing halves the shadow's fragments (it matters on llvmpipe).
  glEnable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  if (stencil_) {
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  }
  glColor4f(0.f, 0.f, 0.f, static_cast<float>(shadow_alpha_));
  ModelDrawStyle bare;
  bare.bare = true;
  glPushMatrix();
  gl::mult_matrix(flight::shadow_matrix(scene_.light, scene_.ground));
  for (int k = 0; k < flight::FlightScene::kHelicopters; ++k) {
    // A helicopter reaching up to the light or above it would be thrown onto the ground from
    // behind the light (the projection's known failure): it casts no ground shadow then.
    if (!scene_.casts_ground_shadow(k)) continue;
    const auto& h = scene_.helicopters[static_cast<std::size_t>(k)];
    glPushMatrix();
    gl::mult_matrix(h.pose);
    draw_model(model_handle_, h.angles_deg, bare);
    glPopMatrix();
  }
  glPopMatrix();
  glPopAttrib();
}

void FlightLab::draw_light_marker() {
  gl::DebugGroup group("light");
  glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT);
  glDisable(GL_LIGHTING);
  glColor3f(1.f, 0.95f, 0.6f);
  glPushMatrix();
  const Vec3d& p = scene_.light.position;
  glTranslated(p.x, p.y, p.z);
  gl::draw_sphere(0.25);
  glPopMatrix();
  glPopAttrib();
}

void FlightLab::panel() {
  const auto& l = scene_.light;
  ImGui::Text("light: ambient %s, diffuse %s, specular %s", l.ambient ? "on" : "off", l.diffuse ? "on" : "off", l.specular ? "on" : "off");
  ImGui::Text("keys fly heli%d; camera follows heli%d", controlled_, scene_.camera.follows);
  const auto& h = scene_.helicopters[static_cast<std::size_t>(controlled_)];
  for (std::size_t p = 1; p < model_.parts.size(); ++p)
    if (model_.parts[p].joint.movable()) ImGui::Text("  %-12s %7.1f deg", model_.parts[p].path.c_str(), h.angles_deg[p]);
  if (ImGui::TreeNode("modelview at each node (read back from GL)")) {
    for (const auto& n : main_pass_nodes_) {
      ImGui::Text("%s", n.path.c_str());
      for (int r = 0; r < 4; ++r)
        ImGui::Text("  % 8.3f % 8.3f % 8.3f % 8.3f", n.modelview(r, 0), n.modelview(r, 1), n.modelview(r, 2), n.modelview(r, 3));
    }
    ImGui::TreePop();
  }
}

bool FlightLab::mouse(const MouseEvent& e) {
  switch (e.type) {
    case MouseEvent::Type::Press:
      if (e.button != 0) return false;
      dragging_ = true;
      drag_x_ = e.x;
      drag_y_ = e.y;
      return true;
    case MouseEvent::Type::Release:
      dragging_ = false;
      return e.button == 0;
    case MouseEvent::Type::Move:
      if (!dragging_) return false;
      scene_.camera.azimuth_deg -= 0.4 * (e.x - drag_x_);
      scene_.camera.elevation_deg -= 0.4 * (e.y - drag_y_);
      scene_.camera.clamp();
      drag_x_ = e.x;
      drag_y_ = e.y;
      return true;
    case MouseEvent::Type::Scroll:
      scene_.camera.distance *= std::pow(0.9, e.scroll);
      scene_.camera.clamp();
      return true;
  }
  return false;
}

std::unique_ptr<Lab> make_flight_lab(const LabContext& /*context*/) { return std::make_unique<FlightLab>(); }

}  // namespace cglab
