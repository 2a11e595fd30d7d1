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
// glPopMatrix on return; each node in a KHR_debug group named by its dump path. Every modelview
// call goes through TracedStack (labs/model_drawing.h), so the panel's matrix-stack tree is the
// frame as drawn. The panel and the teaching views' overlays are in flight_view_panel.cpp and
// flight_stencil_view.cpp.
#include "labs/flight/flight_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/image.h"
#include "geometry/surfaces.h"
#include "gl/draw.h"

namespace cglab {

namespace {

constexpr double kWorldAxisLength = 3, kBodyAxisLength = 2.2, kPartAxisLength = 0.8;
const Vec3f kSky{0.55f, 0.72f, 0.92f};
const Vec3f kTints[flight::FlightScene::kHelicopters] = {{1.0f, 0.38f, 0.28f}, {0.35f, 0.6f, 1.0f}};

geometry::Mesh make_ground_mesh(const flight::Ground& g) {
  geometry::Mesh mesh = geometry::parametric_grid(g.grid, g.grid, [&g](double u, double v) {
    return geometry::SurfacePoint{{-g.half_size + 2 * g.half_size * u, g.y, g.half_size - 2 * g.half_size * v},
                                  {0, 1, 0}};
  });
  for (auto& vertex : mesh.vertices) vertex.uv = vertex.uv * static_cast<float>(g.texture_repeats);
  return mesh;
}

const geometry::Material& ground_material() {
  static const geometry::Material m = geometry::make_material({0.92f, 0.95f, 0.80f}, 0.25f, 12.f, 0.45f);
  return m;
}

void light_vector(GLenum name, const Vec4f& v) {
  const float rgba[4] = {v.x, v.y, v.z, v.w};
  glLightfv(GL_LIGHT0, name, rgba);
}

}  // namespace

FlightView::FlightView(FlightModel& model) : model_(model) {}

void FlightView::setup() {
  const LabContext& context = model_.context();
  model_handle_ = upload_model(model_.helicopter_model());
  ground_ = gl::upload(make_ground_mesh(model_.scene().ground));
  fuselage_texture_ = gl::upload_texture(read_image(context.find_asset("textures/fuselage.png").string()));
  ground_texture_ = gl::upload_texture(read_image(context.find_asset("textures/ground.png").string()));
}

void FlightView::teardown() {
  release_model(model_handle_);
  gl::release(ground_);
  gl::release_texture(fuselage_texture_);
  gl::release_texture(ground_texture_);
}

ModelDrawStyle FlightView::helicopter_style(int k) const {
  ModelDrawStyle style;
  style.materials = true;
  style.tint = kTints[k];
  if (model_.textures()) {
    const GLuint texture = fuselage_texture_;
    style.texture = [texture](geometry::TextureSlot slot) {
      return slot == geometry::TextureSlot::Fuselage ? texture : 0u;
    };
  }
  return style;
}

void FlightView::draw(int width, int height) {
  glClearColor(kSky.x, kSky.y, kSky.z, 1.f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);  // every mesh is closed and wound outward; the ground shows only from above
  glShadeModel(GL_SMOOTH);

  const flight::Frustum f = flight::perspective(model_.fovy_deg(), double(width) / std::max(height, 1), 0.5, 300);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(f.left, f.right, f.bottom, f.top, f.near, f.far);
  projection_ = gl::current_projection();
  glMatrixMode(GL_MODELVIEW);
  trace_.clear();
  stack_.load_identity();

  set_up_lighting();
  main_pass_nodes_.clear();
  std::vector<flight::SceneNode> nodes = model_.scene().graph();
  nodes[0].edge = model_.viewing_transform();  // the student's (T*C)^-1 with --student
  walk(nodes, 0);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  if (model_.stencil_view() != FlightModel::kStencilOff) draw_stencil_view(width, height);
}

void FlightView::set_up_lighting() {
  const float black[4] = {0, 0, 0, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);  // all ambient light comes from the switchable light
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  // Specular added after texturing, so highlights stay white on textured surfaces.
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  const flight::LightState& light = model_.scene().light;
  light_vector(GL_AMBIENT, light.ambient_rgba());
  light_vector(GL_DIFFUSE, light.diffuse_rgba());
  light_vector(GL_SPECULAR, light.specular_rgba());
  glEnable(GL_LIGHT0);
}

// One node: its debug group opens before its transform; push, the edge's one transform, read the
// modelview back, draw, visit the children, pop.
void FlightView::walk(const std::vector<flight::SceneNode>& nodes, std::size_t index) {
  const flight::SceneNode& node = nodes[index];
  gl::DebugGroup group(node.path);
  stack_.push();
  stack_.mult(node.edge, node.helicopter < 0 ? "glMultMatrixf((T*C)^-1)  the viewing transform"
                         : node.part == 0    ? "glMultMatrixf(pose)"
                                             : "glMultMatrixf(attachment * R(joint))");
  main_pass_nodes_.push_back({node.path, gl::current_modelview()});
  stack_.node(node.path);
  if (node.helicopter < 0) {
    draw_world_contents();
  } else {
    glEnable(GL_LIGHTING);
    draw_model_part(model_handle_, node.part, helicopter_style(node.helicopter));
  }
  for (const std::size_t child : node.children) walk(nodes, child);
  // A helicopter's axes come after its whole subtree (the children popped back to this frame)
  // and ignore depth, so the axes of parts inside the body still show.
  if (node.helicopter >= 0 && (node.part == 0 ? model_.show_axes() : model_.show_part_axes())) {
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_DEPTH_TEST);
    gl::draw_axes(node.part == 0 ? kBodyAxisLength : kPartAxisLength);
    glPopAttrib();
  }
  stack_.pop();
}

// At the world node (modelview = viewing transform): the light's position, the ground, the
// shadows, the light marker and the world axes.
void FlightView::draw_world_contents() {
  const Vec3d& lp = model_.scene().light.position;
  const float position[4] = {float(lp.x), float(lp.y), float(lp.z), 1.f};
  glLightfv(GL_LIGHT0, GL_POSITION, position);  // transformed by the current (world) modelview
  {
    gl::DebugGroup group("ground");
    draw_ground(model_.shadows() && model_.stencil());
  }
  if (model_.shadows()) draw_shadows();
  draw_light_marker();
  if (model_.show_axes()) {
    gl::DebugGroup group("world-axes");
    gl::draw_axes(kWorldAxisLength);
  }
}

void FlightView::draw_ground(bool mark_stencil) {
  if (mark_stencil) {  // stencil 1 wherever the ground is visible: shadows may go only there
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  }
  glEnable(GL_LIGHTING);
  gl::apply_material(ground_material());
  if (model_.textures()) {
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
void FlightView::draw_shadows() {
  // A shadow is where the light's direct (diffuse and specular) part is blocked; with both
  // switched off there is nothing to block, as with ambient light in the world.
  const flight::FlightScene& scene = model_.scene();
  if (!scene.light.diffuse && !scene.light.specular) return;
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
  if (model_.stencil()) {
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  }
  glColor4f(0.f, 0.f, 0.f, static_cast<float>(model_.shadow_alpha()));
  ModelDrawStyle bare;
  bare.bare = true;
  // Only what lies below the light casts a shadow: S gives a point at height y the homogeneous
  // w = light.y − y, negative above the light, where the projection would throw it onto the ground
  // from behind the light. The user clip plane w ≥ 0 cuts those parts away (set under the affine
  // viewing transform, whose inverse keeps the plane (0, 0, 0, 1) as it is), so a helicopter the
  // light's height passes through keeps the shadow of its lower part.
  const GLdouble below_the_light[4] = {0, 0, 0, 1};
  glClipPlane(GL_CLIP_PLANE0, below_the_light);
  glEnable(GL_CLIP_PLANE0);
  stack_.push();
  stack_.mult(model_.drawn_shadow_matrix(), "glMultMatrixf(S)  the shadow projection onto the ground");
  for (int k = 0; k < flight::FlightScene::kHelicopters; ++k) {
    // Wholly above the light (or the light below the ground): no shadow can be.
    if (!scene.casts_ground_shadow(k)) continue;
    const auto& h = scene.helicopters[static_cast<std::size_t>(k)];
    stack_.push();
    stack_.mult(h.pose, "glMultMatrixf(pose)");
    draw_model(model_handle_, h.angles_deg, bare, stack_, "shadow:" + flight::FlightScene::helicopter_path(k));
    stack_.pop();
  }
  stack_.pop();
  glPopAttrib();
}

void FlightView::draw_light_marker() {
  gl::DebugGroup group("light");
  glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT);
  glDisable(GL_LIGHTING);
  glColor3f(1.f, 0.95f, 0.6f);
  stack_.push();
  const Vec3d& p = model_.scene().light.position;
  glTranslated(p.x, p.y, p.z);
  stack_.issued("glTranslated(light position)", translation(p));
  stack_.node("light");
  gl::draw_sphere(0.25);
  stack_.pop();
  glPopAttrib();
}

bool FlightView::mouse(const MouseEvent& e) {
  return orbit_drag_.handle(
      e, [this](double dx, double dy) { model_.drag_camera(dx, dy); },
      [this](double notches) { model_.zoom_camera(notches); });
}

void FlightView::inspect(JsonWriter& json) const {
  json.key("projection").value(projection_);
  model_.inspect_scene(json);
  json.key("nodes").begin_array();
  for (const auto& n : main_pass_nodes_)
    json.begin_object().key("path").value(n.path).key("modelview").value(n.modelview).end_object();
  json.end_array();
}

}  // namespace cglab
