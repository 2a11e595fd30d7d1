// See raytrace_view.h: the glDrawPixels of the model's image, the BVH and ray-tree overlays in the
// scene camera, and the mouse.
#include "labs/raytrace/raytrace_view.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "gl/gl.h"

namespace cglab {

using namespace raytrace;

void RaytraceView::draw(int width, int height) {
  glClearColor(0.12f, 0.12f, 0.14f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const Frame& frame = model_.frame();
  if (!model_.scene() || frame.width == 0) return;
  const std::vector<std::uint8_t>& pixels = model_.image();
  // Fit the image to the window, centered.
  const double zoom = std::min(static_cast<double>(width) / frame.width, static_cast<double>(height) / frame.height);
  layout_ = {static_cast<int>((width - frame.width * zoom) / 2), static_cast<int>((height - frame.height * zoom) / 2),
             zoom};
  {
    gl::DebugGroup group("image");
    glWindowPos2i(layout_.x0, layout_.y0);
    glPixelZoom(static_cast<float>(zoom), static_cast<float>(zoom));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glDrawPixels(frame.width, frame.height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
    glPixelZoom(1.f, 1.f);
  }
  if (model_.bvh_overlay()) draw_bvh_overlay();
  if (model_.inspected()) draw_ray_tree();
  draw_student_divergence();
  if (model_.user_ray()) draw_user_ray();
  glViewport(0, 0, width, height);
}

// The cast ray in the scene camera: yellow from its origin to its hit (a dot there, the hit's
// normal in cyan), or on for 100 eye distances when it hits nothing.
void RaytraceView::draw_user_ray() const {
  gl::DebugGroup group("user-ray");
  const UserRay& ray = *model_.user_ray();
  const Camera& c = model_.scene()->camera;
  const double scale = length(c.eye - c.center);
  const Vec3d end = ray.hit ? ray.hit->point : ray.origin + normalize(ray.direction) * (100 * scale);
  begin_scene_camera();
  glLineWidth(2);
  glBegin(GL_LINES);
  glColor3f(1, 0.85f, 0.1f);
  glVertex3d(ray.origin.x, ray.origin.y, ray.origin.z);
  glVertex3d(end.x, end.y, end.z);
  if (ray.hit) {
    const Vec3d tip = end + ray.hit->normal * (0.15 * scale);
    glColor3f(0.2f, 0.9f, 1);
    glVertex3d(end.x, end.y, end.z);
    glVertex3d(tip.x, tip.y, tip.z);
  }
  glEnd();
  glLineWidth(1);
  glPointSize(7);
  glBegin(GL_POINTS);
  glColor3f(1, 0.85f, 0.1f);
  glVertex3d(ray.origin.x, ray.origin.y, ray.origin.z);
  if (ray.hit) glVertex3d(end.x, end.y, end.z);
  glEnd();
  glPointSize(1);
  end_scene_camera();
}

void RaytraceView::begin_scene_camera() const {
  const Frame& frame = model_.frame();
  const Camera& c = model_.scene()->camera;
  glViewport(layout_.x0, layout_.y0, static_cast<int>(frame.width * layout_.zoom),
             static_cast<int>(frame.height * layout_.zoom));
  // Our frustum spans the outer pixel centers; GL's spans the viewport edges: widen by half a pixel.
  const double dx = (c.right - c.left) / (c.width - 1) / 2, dy = (c.top - c.bottom) / (c.height - 1) / 2;
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glFrustum(c.left - dx, c.right + dx, c.bottom - dy, c.top + dy, c.near, c.near * 1e6);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  gl::load_matrix(look_at(c.eye, c.center, c.up));
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
}

void RaytraceView::end_scene_camera() const {
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
}

void RaytraceView::draw_bvh_overlay() const {
  const Bvh& bvh = model_.accelerator()->bvh();
  if (bvh.nodes.empty()) return;
  const int levels = model_.bvh_levels();
  gl::DebugGroup group("bvh");
  begin_scene_camera();
  glBegin(GL_LINES);
  struct Item {
    std::uint32_t node;
    int level;
  };
  std::vector<Item> stack{{0, 0}};
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    const BvhNode& n = bvh.nodes[it.node];
    const float shade = 1.0f - 0.7f * static_cast<float>(it.level) / static_cast<float>(std::max(1, levels));
    glColor3f(1.0f * shade, 0.85f * shade, 0.2f);
    for (int e = 0; e < 12; ++e) {
      // Edge e runs along axis e / 4 with the other two coordinates from the bits of e % 4.
      const int axis = e / 4, a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      float p[3], q[3];
      p[axis] = n.lo[axis], q[axis] = n.hi[axis];
      p[a1] = q[a1] = (e & 1) ? n.hi[a1] : n.lo[a1];
      p[a2] = q[a2] = (e & 2) ? n.hi[a2] : n.lo[a2];
      glVertex3fv(p);
      glVertex3fv(q);
    }
    if (n.count == 0 && it.level + 1 < levels) {
      stack.push_back({n.first, it.level + 1});
      stack.push_back({n.first + 1, it.level + 1});
    }
  }
  glEnd();
  end_scene_camera();
}

void RaytraceView::draw_segments(const std::vector<RaySegment>& segments, bool dashed) const {
  begin_scene_camera();
  const auto color = [dashed](RaySegment::Kind kind) {
    if (dashed && kind != RaySegment::Kind::shadow_blocked && kind != RaySegment::Kind::shadow_lit) {
      glColor3f(1, 0.55f, 0.1f);  // the student's rays: orange
      return;
    }
    switch (kind) {
      case RaySegment::Kind::eye:
        glColor3f(1, 1, 1);
        break;
      case RaySegment::Kind::reflect:
        glColor3f(0.3f, 0.9f, 1);
        break;
      case RaySegment::Kind::refract:
        glColor3f(0.4f, 1, 0.4f);
        break;
      case RaySegment::Kind::shadow_lit:
        glColor3f(1, 0.9f, 0.2f);
        break;
      case RaySegment::Kind::shadow_blocked:
        glColor3f(1, 0.25f, 0.2f);
        break;
    }
  };
  glLineWidth(2);
  if (dashed) {
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0F0F);
  }
  glBegin(GL_LINES);
  for (const RaySegment& s : segments) {
    color(s.kind);
    glVertex3d(s.from.x, s.from.y, s.from.z);
    glVertex3d(s.to.x, s.to.y, s.to.z);
  }
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  glLineWidth(1);
  glPointSize(6);
  glBegin(GL_POINTS);
  for (const RaySegment& s : segments)
    if (s.hit) {
      color(s.kind);
      glVertex3d(s.to.x, s.to.y, s.to.z);
    }
  glEnd();
  glPointSize(1);
  end_scene_camera();
}

void RaytraceView::frame_pixel(int i, int j, float r, float g, float b, bool ring) const {
  const Frame& frame = model_.frame();
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(0, frame.width * layout_.zoom, 0, frame.height * layout_.zoom, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  const double half = std::max(4.0, layout_.zoom / 2 + 2);
  const double cx = (i + 0.5) * layout_.zoom, cy = (j + 0.5) * layout_.zoom;
  glColor3f(r, g, b);
  glBegin(GL_LINE_LOOP);
  glVertex2d(cx - half, cy - half);
  glVertex2d(cx + half, cy - half);
  glVertex2d(cx + half, cy + half);
  glVertex2d(cx - half, cy + half);
  glEnd();
  if (ring) {  // large enough to find at any zoom
    const double radius = std::max(12.0, 6 * layout_.zoom);
    glBegin(GL_LINE_LOOP);
    for (int k = 0; k < 48; ++k) {
      const double a = 2 * M_PI * k / 48;
      glVertex2d(cx + radius * std::cos(a), cy + radius * std::sin(a));
    }
    glEnd();
  }
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
}

void RaytraceView::draw_ray_tree() const {
  gl::DebugGroup group("ray-tree");
  draw_segments(model_.inspected_segments(), false);
  // The eye ray projects onto its own pixel: frame that pixel in window pixels.
  const PixelExplanation& e = *model_.inspected();
  frame_pixel(e.i, e.j, 1, 0.3f, 1, false);
}

void RaytraceView::draw_student_divergence() const {
  if (!model_.shows_student() || !model_.student()->divergence()) return;
  gl::DebugGroup group("student-divergence");
  draw_segments(model_.divergence_segments(false), false);
  draw_segments(model_.divergence_segments(true), true);
  const auto& d = *model_.student()->divergence();
  glLineWidth(2);
  frame_pixel(d.i, d.j, 1, 1, 1, true);
  glLineWidth(1);
}

void RaytraceView::pick(double x, double y) {
  if (!(layout_.zoom > 0)) return;
  const int i = static_cast<int>(std::floor((x - layout_.x0) / layout_.zoom));
  const int j = static_cast<int>(std::floor((y - layout_.y0) / layout_.zoom));
  const Frame& frame = model_.frame();
  if (i < 0 || j < 0 || i >= frame.width || j >= frame.height) return;  // outside the image: keep the pick
  // Through the action, so that a recording replays the pick.
  model_.controls().invoke("inspect:" + std::to_string(i) + "," + std::to_string(j));
}

bool RaytraceView::mouse(const MouseEvent& event) {
  switch (event.type) {
    case MouseEvent::Type::Press:
      if (event.button != 0) return false;
      dragging_ = true;
      drag_x_ = event.x, drag_y_ = event.y;
      if (model_.inspector_on()) pick(event.x, event.y);
      return true;
    case MouseEvent::Type::Release:
      dragging_ = false;
      return event.button == 0;
    case MouseEvent::Type::Move: {
      if (!dragging_) return false;
      // Inspector on: dragging scrubs the pick across the image; off, it orbits.
      if (model_.inspector_on())
        pick(event.x, event.y);
      else
        model_.orbit_by_drag(event.x - drag_x_, event.y - drag_y_);
      drag_x_ = event.x, drag_y_ = event.y;
      return true;
    }
    case MouseEvent::Type::Scroll:
      model_.zoom_by_scroll(event.scroll);
      return true;
  }
  return false;
}

}  // namespace cglab
