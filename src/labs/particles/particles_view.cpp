// See particles_view.h. Setup, the frame, the scene around the particles (grid, obstacles,
// markers, curve, legend) and the mouse; the particles themselves are drawn in
// particles_view_particles.cpp, the teaching views in particles_view_explain.cpp, the panel in
// particles_view_panel.cpp.
#include "labs/particles/particles_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/math/orbit.h"
#include "gl/draw.h"
#include "labs/particles/particles_view_support.h"
#include "labs/particles/segment_text.h"

namespace cglab {

void ParticlesView::setup() {
  // A soft round sprite for the billboards: alpha falls off smoothly to the rim.
  Image sprite(32, 32, 4);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const double dx = (x + 0.5) / 16 - 1, dy = (y + 0.5) / 16 - 1;
      const double a = std::clamp(1.0 - std::sqrt(dx * dx + dy * dy), 0.0, 1.0);
      std::uint8_t* px = sprite.at(x, y);
      px[0] = px[1] = px[2] = 255;
      px[3] = static_cast<unsigned char>(std::lround(255 * a * a));
    }
  sprite_texture_ = gl::upload_texture(sprite);
  sprite_mips_ = mip_chain(sprite);
}

void ParticlesView::teardown() {
  gl::release_texture(sprite_texture_);
  if (layer_texture_) glDeleteTextures(1, &layer_texture_), layer_texture_ = 0, layer_w_ = layer_h_ = 0;
  for (auto& b : buffers_)
    if (b.name) glDeleteBuffers(1, &b.name), b = {};
}

void ParticlesView::draw_obstacles() {
  if (!model_.appearance().show_obstacles) return;
  gl::DebugGroup group("obstacles");
  glPushAttrib(GL_ENABLE_BIT | GL_LIGHTING_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const float specular[] = {0.5f, 0.5f, 0.5f, 1.f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.f);
  for (int i = 0; i < model_.obstacle_count(); ++i) {
    const auto& o = model_.obstacle(i);
    if (i == model_.dragged_obstacle())
      glColor3f(0.95f, 0.75f, 0.35f);
    else
      glColor3f(0.42f, 0.48f, 0.58f);
    sphere_at(o.center, o.radius);
  }
  glPopAttrib();
}

void ParticlesView::draw_markers() {
  const auto& q = model_.system().parameters();
  glPushAttrib(GL_ENABLE_BIT | GL_LIGHTING_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  {
    gl::DebugGroup group("emitter");
    glColor3f(0.2f, 0.9f, 0.35f);
    sphere_at(q.emitter, 0.09);
    // The mean ejection velocity as a short line.
    glDisable(GL_LIGHTING);
    glBegin(GL_LINES);
    vertex(q.emitter);
    vertex(q.emitter + q.velocity * 0.12);
    glEnd();
    glEnable(GL_LIGHTING);
  }
  {
    gl::DebugGroup group("attractor");
    // Size grows with |k1|, color says attract (warm) or repel (cold).
    if (q.k1 >= 0)
      glColor3f(1.0f, 0.45f, 0.15f);
    else
      glColor3f(0.3f, 0.6f, 1.0f);
    sphere_at(q.attractor, 0.08 + 0.006 * std::min(40.0, std::abs(q.k1)));
  }
  glPopAttrib();
}

void ParticlesView::draw_curve_constraints() {
  const curves::BezierCurve* curve = model_.curve();
  if (!model_.show_curve() || curve == nullptr) return;
  gl::DebugGroup group("curve");
  glPushAttrib(GL_ENABLE_BIT | GL_LINE_BIT);
  glDisable(GL_LIGHTING);
  const std::size_t dim = curve->dimension();
  // One 3D track per position the curve animates: the emitter (columns 0-2), the attractor (3-5).
  for (std::size_t first = 0; first + 3 <= std::min<std::size_t>(dim, 6); first += 3) {
    const bool emitter = first == 0;
    glColor3f(1, 1, 1);
    for (const auto& p : curve->points()) sphere_at(particles::column_vector(p, first), 0.06);  // inputs
    for (std::size_t s = 0; s < curve->segment_count(); ++s) {
      const auto g = curve->geometry(s);
      glColor3f(0.5f, 0.5f, 0.55f);  // the control polygon
      glLineWidth(1.f);
      glBegin(GL_LINE_STRIP);
      for (const auto& row : g) vertex(particles::column_vector(row, first));
      glEnd();
      glColor3f(1.0f, 0.85f, 0.2f);  // P1, P4: the midpoints the curve passes through
      sphere_at(particles::column_vector(g[0], first), 0.035);
      glColor3f(0.2f, 0.85f, 1.0f);  // P2, P3: the tangent handles
      sphere_at(particles::column_vector(g[1], first), 0.03);
      sphere_at(particles::column_vector(g[2], first), 0.03);
      if (emitter)
        glColor3f(0.3f, 1.0f, 0.45f);
      else
        glColor3f(1.0f, 0.5f, 0.2f);
      glLineWidth(2.f);
      glBegin(GL_LINE_STRIP);
      for (int j = 0; j <= 40; ++j) vertex(particles::column_vector(curve->evaluate(s, j / 40.0), first));
      glEnd();
    }
  }
  glPopAttrib();
}

void ParticlesView::draw_legend(int width, int height) {
  gl::DebugGroup group("legend");
  const gl::PixelProjection pixels(width, height);
  glPushAttrib(GL_ENABLE_BIT | GL_LINE_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  // On the left edge: in the window the parameter panel sits on the right (and the status box at
  // the top left ends above 85 % of the height).
  const bool by_speed = model_.appearance().color_by == static_cast<int>(ColorBy::Speed);
  const double x0 = 24, x1 = 44, y0 = height * 0.15, y1 = height * 0.85;
  glBegin(GL_QUAD_STRIP);
  for (int k = 0; k <= 32; ++k) {
    const double f = k / 32.0;
    const Rgba c = by_speed ? speed_color(f) : age_color(f);
    glColor3ub(c.r, c.g, c.b);
    glVertex2d(x0, y0 + f * (y1 - y0));
    glVertex2d(x1, y0 + f * (y1 - y0));
  }
  glEnd();
  glColor3f(0.85f, 0.85f, 0.9f);
  glLineWidth(1.f);
  glBegin(GL_LINE_LOOP);
  glVertex2d(x0, y0), glVertex2d(x1, y0), glVertex2d(x1, y1), glVertex2d(x0, y1);
  glEnd();
  // Tick marks at quarters; the numbers are drawn by the 7-segment digits beside the bar.
  char label[32];
  for (int k = 0; k <= 4; ++k) {
    const double y = y0 + k / 4.0 * (y1 - y0);
    glBegin(GL_LINES);
    glVertex2d(x1, y), glVertex2d(x1 + 6, y);
    glEnd();
    const double value = by_speed ? model_.appearance().speed_scale * k / 4.0 : 100.0 * k / 4.0;
    std::snprintf(label, sizeof label, by_speed ? "%.1f" : "%.0f", value);
    draw_segment_text(label, x1 + 10, y - 6, 12, /*align_right=*/false);
  }
  glPopAttrib();
}

void ParticlesView::draw(int width, int height) {
  viewport_w_ = width, viewport_h_ = height;
  LapTimer timer(model_.context().profiler);
  glClearColor(0.05f, 0.06f, 0.09f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glMatrixMode(GL_PROJECTION);
  gl::load_matrix(model_.camera().projection_matrix(width, height));
  glMatrixMode(GL_MODELVIEW);
  const Mat4d view = model_.camera().view_matrix();
  gl::load_matrix(view);
  // The light sits up and to the side of the camera, fixed in the world.
  const float light_position[] = {4.f, 8.f, 6.f, 1.f}, ambient[] = {0.25f, 0.25f, 0.28f, 1.f},
              diffuse[] = {0.9f, 0.9f, 0.85f, 1.f};
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, diffuse);
  {
    gl::DebugGroup group("ground-grid");
    glDisable(GL_LIGHTING);
    glColor3f(0.16f, 0.18f, 0.23f);
    glBegin(GL_LINES);
    for (int k = -6; k <= 6; ++k) {
      glVertex3d(k, -1.5, -6), glVertex3d(k, -1.5, 6);
      glVertex3d(-6, -1.5, k), glVertex3d(6, -1.5, k);
    }
    glEnd();
  }
  draw_obstacles();
  draw_markers();
  draw_curve_constraints();
  timer.lap("scene");
  draw_particles(view, timer);
  // The teaching views over the particles (nothing unless switched on).
  draw_construction();
  draw_inspected_particle();
  draw_student_divergence();
  draw_legend(width, height);
  timer.lap("legend");
}

bool ParticlesView::ray_at(double x, double y, Ray* ray) const {
  return model_.camera().ray_through(x, y, viewport_w_, viewport_h_, ray);
}

bool ParticlesView::mouse(const MouseEvent& event) {
  Ray ray;
  switch (event.type) {
    case MouseEvent::Type::Press:
      if (event.button == 1) {  // right: inspect the particle under the cursor (within 6 pixels)
        if (ray_at(event.x, event.y, &ray))
          model_.pick_particle(ray, 6 * ParticlesCamera::radians_per_pixel(viewport_h_));
        return true;
      }
      if (event.button != 0) return false;
      last_x_ = event.x, last_y_ = event.y;
      if (event.shift && ray_at(event.x, event.y, &ray) && model_.begin_obstacle_drag(ray))
        dragging_obstacle_ = true;
      else
        orbiting_ = true;
      return true;
    case MouseEvent::Type::Release:
      if (event.button != 0) return event.button == 1;
      orbiting_ = dragging_obstacle_ = false;
      model_.end_obstacle_drag();
      return true;
    case MouseEvent::Type::Move:
      if (dragging_obstacle_) {
        if (ray_at(event.x, event.y, &ray)) model_.drag_obstacle(ray);
        return true;
      }
      if (!orbiting_) return false;
      orbit_by_drag(model_.camera().azimuth_deg, model_.camera().elevation_deg, event.x - last_x_, event.y - last_y_);
      last_x_ = event.x, last_y_ = event.y;
      return true;
    case MouseEvent::Type::Scroll:
      model_.camera().distance = zoom_by_scroll(model_.camera().distance, event.scroll, 2.0, 60.0);
      return true;
  }
  return false;
}

void ParticlesView::inspect(JsonWriter& json) const {
  json.key("splat_fragments").value(model_.draw_statistics().splat_fragments);
}

}  // namespace cglab
