// FlightView::panel(): the flight lab's panel — light switches, which helicopter flies, subpart
// angles, the modelview at each node as GL read it back — and the teaching views
// (docs/teaching-views.md): the live matrix-stack tree (k), the follow camera's C = Rd·Re·Td and T in both readings
// of the spec beside the picture (f), the shadow projection matrix and the stencil view's legend (v).
#include <imgui.h>

#include <algorithm>

#include "labs/flight/flight_view.h"
#include "labs/matrix_stack_panel.h"
#include "labs/panel.h"
#include "labs/ui_fonts.h"

namespace cglab {

namespace {

void reading_rows(const char* title, const flight::CameraReadings::Reading& r, bool drawn) {
  if (drawn)
    ImGui::TextColored(ImVec4(0.4f, 1.f, 0.5f, 1.f), "%s (drawn)", title);
  else
    ImGui::TextDisabled("%s", title);
  ImGui::Text("T:");
  matrix_text(r.T, true);
  ImGui::Text("eye at (%.2f, %.2f, %.2f)", r.eye.x, r.eye.y, r.eye.z);
  ImGui::Text("view = (T*C)^-1:");
  matrix_text(r.view, true);
}

}  // namespace

void FlightView::panel() {
  const flight::FlightScene& scene = model_.scene();
  const helicopter::Model& model = model_.helicopter_model();
  const auto& l = scene.light;
  ImGui::Text("light: ambient %s, diffuse %s, specular %s", l.ambient ? "on" : "off", l.diffuse ? "on" : "off",
              l.specular ? "on" : "off");
  ImGui::Text("keys fly heli%d; camera follows heli%d", model_.controlled(), scene.camera.follows);
  const auto& h = scene.helicopters[static_cast<std::size_t>(model_.controlled())];
  for (std::size_t p = 1; p < model.parts.size(); ++p)
    if (model.parts[p].joint.movable()) ImGui::Text("  %-12s %7.1f deg", model.parts[p].path.c_str(), h.angles_deg[p]);
  if (ImGui::TreeNode("GL modelviews")) {  // the modelview at each node, read back from GL
    for (const auto& n : main_pass_nodes_) {
      ImGui::Text("%s", n.path.c_str());
      matrix_text(n.modelview);
    }
    ImGui::TreePop();
  }
  Controls& controls = model_.controls();
  if (parameter_header(controls, "Matrix stack of the last frame (k)", model_.show_stack(), "view.stack.toggle"))
    ImGui::TextWrapped("The tree is in a window at the left of the picture.");
  if (parameter_header(controls, "Follow camera C = Rd*Re*Td and T (f)", model_.show_camera(), "view.camera.toggle"))
    ImGui::TextWrapped("The matrices are in a window beside the picture.");
  shadow_section();
  if (model_.has_student()) student_section();
  if (model_.show_stack()) stack_window();
  if (model_.show_camera()) camera_window();
}

// Beside the picture, as high as the view allows (labs/panel.h's teaching windows): the matrix
// stack of the last frame as a tree.
void FlightView::stack_window() {
  const float scale = ImGui::GetFontSize() / kUiFontSize;  // its width follows the text size
  ImGui::SetNextWindowBgAlpha(0.85f);
  begin_teaching_window("Matrix stack (k)", 400 * scale, 1e6f, false);
  matrix_stack_tree(trace_, selected_step_, flight::FlightScene::helicopter_path(model_.scene().camera.follows), 0);
  ImGui::End();
}

// Beside the picture (right of the stack tree if shown, else below it): C's factors and both
// readings of T.
void FlightView::camera_window() {
  const flight::FlightScene& scene = model_.scene();
  const flight::CameraReadings r = flight::camera_readings(scene.camera, scene.followed().pose);
  // Wide enough for two columns of matrices side by side (a narrower place scrolls them).
  const float scale = ImGui::GetFontSize() / kUiFontSize;
  ImGui::SetNextWindowBgAlpha(0.82f);
  begin_teaching_window("Follow camera", 580 * scale, 600 * scale, false);
  const auto& c = scene.camera;
  ImGui::Text("C = Rd*Re*Td: az %.1f, el %.1f, dist %.2f", c.azimuth_deg, c.elevation_deg, c.distance);
  if (ImGui::BeginTable("factors", 2)) {
    const std::pair<const char*, const Mat4d*> factors[] = {
        {"Rd (y, azimuth)", &r.Rd}, {"Re (x, -elevation)", &r.Re}, {"Td (z, distance)", &r.Td}, {"C", &r.C}};
    for (const auto& [name, m] : factors) {
      ImGui::TableNextColumn();
      ImGui::Text("%s", name);
      matrix_text(*m, true);
    }
    ImGui::EndTable();
  }
  if (ImGui::BeginTable("readings", 2)) {
    ImGui::TableNextColumn();
    reading_rows("translate: T = position", r.translate_only, !c.chase);
    ImGui::TableNextColumn();
    reading_rows("chase: T = pose", r.chase, c.chase);
    ImGui::EndTable();
  }
  ImGui::End();
}

void FlightView::student_section() {
  ImGui::Separator();
  ImGui::TextWrapped("Student library: %s", model_.context().student_library.c_str());
  for (const auto& note : model_.student_notes()) ImGui::TextWrapped("- %s", note.c_str());
  if (const auto& d = model_.student_divergence())
    ImGui::TextWrapped("First divergence: %s", d->c_str());
  else
    ImGui::TextWrapped("Your C, T and S agree with cglab's.");
  if (model_.view() != FlightModel::View::difference) return;
  const flight::FlightScene& scene = model_.scene();
  ImGui::TextUnformatted("(T*C)^-1: yours, then cglab's");
  matrix_text(model_.viewing_transform());
  matrix_text(scene.view());
  ImGui::TextUnformatted("S: yours, then cglab's");
  matrix_text(model_.drawn_shadow_matrix());
  matrix_text(flight::shadow_matrix(scene.light, scene.ground));
}

// Open while the stencil view is on (v): the matrix and the stencil's meaning beside its picture.
void FlightView::shadow_section() {
  const bool stencil_shown = model_.stencil_view() != FlightModel::kStencilOff;
  ImGui::SetNextItemOpen(stencil_shown, ImGuiCond_Always);
  const bool open = ImGui::CollapsingHeader(fitted_title("Shadow projection and stencil (v)").c_str());
  if (open != stencil_shown) model_.controls().set(open ? "view.stencil=corner" : "view.stencil=off");
  if (!open) return;
  const flight::FlightScene& scene = model_.scene();
  const Vec3d& lp = scene.light.position;
  ImGui::TextWrapped(
      "S projects from the light (%.2f, %.2f, %.2f) onto the ground y = %.2f; the shadow pass draws "
      "view * S * pose * parts, flat and translucent:",
      lp.x, lp.y, lp.z, scene.ground.y);
  matrix_text(flight::shadow_matrix(scene.light, scene.ground));
  ImGui::TextWrapped(
      "Stencil: the ground writes 1; a shadow fragment passes only where the stencil is 1 and "
      "increments it, so each pixel darkens once and only on the ground.");
  const char* meaning[] = {"0 nothing (sky, helicopters)", "1 ground, lit", "2 ground, shadowed once",
                           "3+ darkened again"};
  for (unsigned v = 0; v < 4; ++v) {
    const Vec3f c = stencil_color(v);
    ImGui::ColorButton(meaning[v], ImVec4(c.x, c.y, c.z, 1.f), ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
    ImGui::SameLine();
    ImGui::Text("%s", meaning[v]);
  }
}

}  // namespace cglab
