// ParticlesView's teaching views, drawn over the scene and listed in the panel:
//   - the inspected particle: its trail (the positions of its last N steps, fading to the oldest),
//     the forces on it now as arrows to one scale (attractor k1·m·d/r² orange, drag −k2(v − v_wind)
//     cyan, their sum white) and its velocity (green); at its last bounce the normal n and the
//     split of the velocity into v_n (blue) and v_t (yellow), and the velocity leaving (green);
//   - the curve's construction at the current t: de Casteljau's levels on the current segment of
//     each track (emitter, attractor) — the control polygon, the points a fraction t along each
//     leg, and Q(t); in the panel T, M_B, G_B, M_B·G_B and Q(t) = T·M_B·G_B, and the forward-
//     differences table beside direct evaluation with their difference;
//   - with --student, the first particle whose step departs from cglab's (docs/exercises.md).
// Every number comes from the model (particles::explain_step, curves/bezier_construction.h).
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "core/counted.h"
#include "curves/bezier_construction.h"
#include "labs/panel.h"
#include "labs/particles/particles_view.h"
#include "labs/particles/particles_view_support.h"
#include "labs/ui_fonts.h"

namespace cglab {

namespace {

void arrow(const Vec3d& from, const Vec3d& vector, float r, float g, float b) {
  glColor3f(r, g, b);
  glBegin(GL_LINES);
  vertex(from);
  vertex(from + vector);
  glEnd();
  glPointSize(5.f);
  glBegin(GL_POINTS);
  vertex(from + vector);
  glEnd();
}

// Overlays: lines over everything (no depth test, so no depth written either).
struct Overlay {
  Overlay() {
    glPushAttrib(GL_ENABLE_BIT | GL_LINE_BIT | GL_POINT_BIT | GL_COLOR_BUFFER_BIT);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glLineWidth(2.f);
  }
  ~Overlay() { glPopAttrib(); }
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;
};

void text_vector(const char* label, const Vec3d& v) {
  ImGui::Text("%-14s (%8.4f, %8.4f, %8.4f)", label, v.x, v.y, v.z);
}

}  // namespace

void ParticlesView::draw_inspected_particle() {
  const auto explained = model_.explanation();
  if (!explained) return;
  gl::DebugGroup group("inspector");
  const Overlay overlay;
  const auto& inspector = model_.inspector();
  const auto& s = model_.system().state();
  const auto i = static_cast<std::size_t>(inspector.index());
  const Vec3d p = s.position(i), v = s.velocity(i);
  // The trail, brightest at the particle.
  const auto& trail = inspector.trail();
  glBegin(GL_LINE_STRIP);
  for (std::size_t k = 0; k < trail.size(); ++k) {
    const float f = 0.25f + 0.75f * static_cast<float>(k + 1) / static_cast<float>(trail.size());
    glColor3f(f, f, f * 0.6f);
    vertex(trail[k]);
  }
  glEnd();
  glColor3f(1.f, 0.3f, 1.f);
  glPointSize(9.f);
  glBegin(GL_POINTS);
  vertex(p);
  glEnd();
  // Forces to one scale: the largest 0.8 world units long.
  const double largest =
      std::max({length(explained->attraction), length(explained->drag), length(explained->force), 1e-12});
  const double scale = 0.8 / largest;
  arrow(p, explained->attraction * scale, 1.f, 0.55f, 0.1f);
  arrow(p, explained->drag * scale, 0.2f, 0.9f, 1.f);
  arrow(p, explained->force * scale, 1.f, 1.f, 1.f);
  arrow(p, v * 0.12, 0.3f, 1.f, 0.4f);
  if (const auto& b = inspector.last_bounce()) {
    arrow(b->position, b->normal * 0.5, 0.85f, 0.85f, 0.85f);
    arrow(b->position - b->v_in * 0.12, b->v_in * 0.12, 1.f, 0.3f, 0.3f);  // arriving
    arrow(b->position, b->v_n * 0.12, 0.3f, 0.45f, 1.f);
    arrow(b->position, b->v_t * 0.12, 1.f, 0.9f, 0.2f);
    arrow(b->position, b->v_out * 0.12, 0.3f, 1.f, 0.4f);
  }
}

void ParticlesView::draw_student_divergence() {
  const ParticlesStudent* student = model_.student();
  if (!student || model_.view() != ParticlesModel::View::difference) return;
  if (const auto& c = student->curve_divergence(); c && c->mine.size() >= 3) {
    // The diverging sample's emitter point: the student's (orange) and the rule's (white), joined.
    gl::DebugGroup group("student curve divergence");
    const Overlay overlay;
    const Vec3d mine{c->mine[0], c->mine[1], c->mine[2]}, rule{c->reference[0], c->reference[1], c->reference[2]};
    glPointSize(14.f);
    glBegin(GL_POINTS);
    glColor3f(1.f, 1.f, 1.f);
    vertex(rule);
    glColor3f(1.f, 0.55f, 0.1f);
    vertex(mine);
    glEnd();
    glBegin(GL_LINES);
    vertex(rule);
    vertex(mine);
    glEnd();
  }
  if (!student->divergence()) return;
  const auto i = student->divergence()->particle;
  const auto& s = model_.system().state();
  if (i >= s.size()) return;
  gl::DebugGroup group("student divergence");
  const Overlay overlay;
  const Vec3d p = s.position(i);
  glColor3f(1.f, 1.f, 1.f);
  glPointSize(14.f);
  glBegin(GL_POINTS);
  vertex(p);
  glEnd();
  glColor3f(1.f, 0.2f, 0.2f);
  glPointSize(8.f);
  glBegin(GL_POINTS);
  vertex(p);
  glEnd();
  arrow(p, s.velocity(i) * 0.12, 0.3f, 1.f, 0.4f);  // the student's velocity leaving the step
}

void ParticlesView::panel_student() {
  const ParticlesStudent* student = model_.student();
  ImGui::Separator();
  ImGui::TextWrapped("Student library: %s", model_.context().student_library.c_str());
  if (model_.view() == ParticlesModel::View::reference) {
    ImGui::TextWrapped("view reference: cglab's step (the student's functions are not called)");
    return;
  }
  for (const auto& note : student->notes()) ImGui::TextWrapped("- %s", note.c_str());
  if (const auto& d = student->divergence())
    ImGui::TextWrapped("First divergence (ringed in the difference view): %s", d->message.c_str());
  else if (student->used())
    ImGui::TextWrapped("Every particle's step agrees with cglab's.");
  if (!student->curve_note().empty()) ImGui::TextWrapped("- %s", student->curve_note().c_str());
  if (const auto& c = student->curve_divergence())
    ImGui::TextWrapped("Curve: %s (difference view: your sample orange, the rule's white)", c->message.c_str());
}

void ParticlesView::draw_construction() {
  const curves::BezierCurve* curve = model_.curve();
  const curves::CurveWalker* walker = model_.walker();
  if (!model_.show_construction() || curve == nullptr || walker == nullptr) return;
  gl::DebugGroup group("curve-construction");
  const Overlay overlay;
  const std::size_t segment = walker->segment(), n = curve->segment_count();
  const auto levels = curves::de_casteljau(curve->geometry(segment), walker->t());
  const float colors[4][3] = {{0.6f, 0.6f, 0.65f}, {0.2f, 0.85f, 1.f}, {1.f, 0.35f, 1.f}, {1.f, 1.f, 1.f}};
  for (std::size_t first = 0; first + 3 <= std::min<std::size_t>(curve->dimension(), 6); first += 3) {
    // The spec's construction of the control points: the inputs p_i, p_(i+1), p_(i+2) (orange), the
    // midpoints m_i, m_(i+1) the segment joins (yellow); P2 and P3 (level 0 below) lie two thirds of
    // the way from each midpoint toward p_(i+1), on these lines.
    const Vec3d p0 = particles::column_vector(curve->points()[segment], first);
    const Vec3d p1 = particles::column_vector(curve->points()[(segment + 1) % n], first);
    const Vec3d p2 = particles::column_vector(curve->points()[(segment + 2) % n], first);
    const Vec3d m0 = particles::column_vector(curve->midpoint(segment), first);
    const Vec3d m1 = particles::column_vector(curve->midpoint((segment + 1) % n), first);
    glColor3f(0.9f, 0.5f, 0.15f);
    glBegin(GL_LINE_STRIP);
    vertex(p0), vertex(p1), vertex(p2);
    glEnd();
    glPointSize(8.f);
    glBegin(GL_POINTS);
    vertex(p0), vertex(p1), vertex(p2);
    glColor3f(1.f, 0.9f, 0.2f);
    vertex(m0), vertex(m1);
    glEnd();
    for (std::size_t level = 0; level < levels.size(); ++level) {
      glColor3fv(colors[level]);
      glBegin(GL_LINE_STRIP);
      for (const auto& point : levels[level]) vertex(particles::column_vector(point, first));
      glEnd();
      glPointSize(level == 3 ? 10.f : 6.f);
      glBegin(GL_POINTS);
      for (const auto& point : levels[level]) vertex(particles::column_vector(point, first));
      glEnd();
    }
    // The segment itself, for reference.
    glColor3f(0.5f, 0.5f, 0.5f);
    glLineWidth(1.f);
    glBegin(GL_LINE_STRIP);
    for (int j = 0; j <= 40; ++j) vertex(particles::column_vector(curve->evaluate(walker->segment(), j / 40.0), first));
    glEnd();
    glLineWidth(2.f);
  }
}

// The numbers in a window of their own over the view's lower left, so that they are in sight (and
// in `cglab shot --panel` pictures) beside what they explain, whatever the panel's scroll.
void ParticlesView::panel_teaching() {
  ImGui::Separator();
  ImGui::TextWrapped(
      "Teaching views: right-click a particle (or press i for one about to bounce) to see its forces, "
      "its last bounce and its trail; press e for the curve's construction.");
  const bool inspecting = model_.explanation().has_value();
  const bool constructing = model_.show_construction() && model_.curve() != nullptr;
  if (!inspecting && !constructing) return;
  const float scale = ImGui::GetFontSize() / kUiFontSize;  // its size follows the text size
  const float height = ((inspecting ? 330.f : 0.f) + (constructing ? 430.f : 0.f)) * scale;
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (begin_teaching_window("Particles: why", 560 * scale, height, false)) {
    if (inspecting) panel_inspector();
    if (constructing) panel_construction();
  }
  ImGui::End();
}

void ParticlesView::panel_inspector() {
  const auto e = model_.explanation();
  if (!e) return;
  const auto& inspector = model_.inspector();
  const auto& s = model_.system().state();
  const auto& q = model_.system().parameters();
  const auto i = static_cast<std::size_t>(inspector.index());
  const double m = s.mass[i];
  ImGui::Text("Particle %d: life %s, mass m = %.4f, re-emitted %s since picked", inspector.index(),
              counted(s.life[i], "step").c_str(), m, counted(inspector.reemissions(), "time").c_str());
  text_vector("p", s.position(i));
  text_vector("v", s.velocity(i));
  ImGui::Text("attractor: k1 = %.4g, r = |a - p| = %.4f, k1*m/r^2 = %.4f", q.k1, e->r,
              e->r > 0 ? q.k1 * m / (e->r * e->r) : 0.0);
  text_vector("k1*m*d/r^2", e->attraction);
  ImGui::Text("drag: k2 = %.4g, v_wind = (%.3f, %.3f, %.3f)", q.k2, e->wind.x, e->wind.y, e->wind.z);
  text_vector("-k2(v - v_wind)", e->drag);
  text_vector("f (sum)", e->force);
  text_vector("a = f/m", e->acceleration);
  if (const auto& b = inspector.last_bounce()) {
    ImGui::Text("last bounce %s ago, obstacle %d:", counted(inspector.steps_since_bounce(), "step").c_str(),
                b->obstacle);
    text_vector("n", b->normal);
    text_vector("v (arriving)", b->v_in);
    text_vector("v_n = (v.n)n", b->v_n);
    text_vector("v_t = v - v_n", b->v_t);
    ImGui::Text("restitution c = %.4g", b->restitution);
    text_vector("v_t - c v_n", b->v_out);
  } else {
    ImGui::TextUnformatted("no bounce since it was picked (or re-emitted)");
  }
  ImGui::Text("trail: %s (inspect.trail = %s)", counted(inspector.trail().size(), "position").c_str(),
              counted(inspector.trail_length, "step").c_str());
}

void ParticlesView::panel_construction() {
  const curves::BezierCurve* curve = model_.curve();
  const curves::CurveWalker* walker = model_.walker();
  if (!model_.show_construction() || curve == nullptr || walker == nullptr) return;
  if (model_.explanation()) ImGui::Separator();
  const std::size_t segment = walker->segment();
  const double t = walker->t();
  ImGui::Text("Construction: segment %zu, t = %d/%d = %.4f (emitter columns x y z)", segment, walker->step(),
              walker->steps_per_segment(), t);
  ImGui::Text("T = [t^3 t^2 t 1] = [%.5f %.5f %.5f 1]", t * t * t, t * t, t);
  const auto g = curve->geometry(segment);
  const auto& c = curve->coefficients(segment);
  const auto& p1 = curve->points()[(segment + 1) % curve->segment_count()];
  ImGui::Text("p_i+1 = (%.4f, %.4f, %.4f); G_B's rows from it and the midpoints m:", p1[0], p1[1], p1[2]);
  const char* formulas[4] = {"P1 = m_i = (p_i + p_i+1)/2", "P2 = m_i/3 + 2 p_i+1/3", "P3 = m_i+1/3 + 2 p_i+1/3",
                             "P4 = m_i+1"};
  for (std::size_t r = 0; r < 4; ++r) ImGui::Text("%-26s = (%.4f, %.4f, %.4f)", formulas[r], g[r][0], g[r][1], g[r][2]);
  if (ImGui::BeginTable("monomial", 3, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("M_B");
    ImGui::TableSetupColumn("G_B (P1..P4)");
    ImGui::TableSetupColumn("M_B*G_B (t^3 t^2 t 1)");
    ImGui::TableHeadersRow();
    for (std::size_t r = 0; r < 4; ++r) {
      ImGui::TableNextRow();
      const auto& basis = curves::kBezierBasis[r];
      ImGui::TableNextColumn(), ImGui::Text("%3.0f %3.0f %3.0f %3.0f", basis[0], basis[1], basis[2], basis[3]);
      ImGui::TableNextColumn(), ImGui::Text("%8.4f %8.4f %8.4f", g[r][0], g[r][1], g[r][2]);
      ImGui::TableNextColumn(), ImGui::Text("%9.4f %9.4f %9.4f", c[r][0], c[r][1], c[r][2]);
    }
    ImGui::EndTable();
  }
  const auto levels = curves::de_casteljau(g, t);
  const auto q = curve->evaluate(segment, t);
  ImGui::Text("Q(t) = T*M_B*G_B   = (%.6f, %.6f, %.6f)", q[0], q[1], q[2]);
  ImGui::Text("de Casteljau Q(t)  = (%.6f, %.6f, %.6f)", levels[3][0][0], levels[3][0][1], levels[3][0][2]);
  // The forward-differences table around the current step, beside direct evaluation.
  const int j = walker->step();
  const auto rows = curves::forward_difference_table(*curve, segment, walker->steps_per_segment(), j - 3, j + 1);
  ImGui::TextUnformatted("forward differences (f += df; df += d2f; d2f += d3f) vs direct, x column:");
  if (ImGui::BeginTable("differences", 7, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
    for (const char* name : {"j", "f", "df", "d2f", "d3f", "direct", "max|f-direct|"}) ImGui::TableSetupColumn(name);
    ImGui::TableHeadersRow();
    for (const auto& row : rows) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn(), ImGui::Text(row.step == j ? "> %d" : "  %d", row.step);
      ImGui::TableNextColumn(), ImGui::Text("%.6f", row.forward[0]);
      for (const auto& delta : row.deltas) ImGui::TableNextColumn(), ImGui::Text("%.3e", delta[0]);
      ImGui::TableNextColumn(), ImGui::Text("%.6f", row.direct[0]);
      ImGui::TableNextColumn(), ImGui::Text("%.2e", row.difference);
    }
    ImGui::EndTable();
  }
}

}  // namespace cglab
