// RotationsView::panel(): the teaching panel of Lab 2 — every helicopter's stored state live
// (angles, matrix, quaternion and its angle-axis), the GL calls that built its transform, drift,
// the gimbal-lock state, the matrix stack of the last frame as a tree — and the
// right-click menu with the six rotations (Assignment 2, "menu selection").
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/counted.h"
#include "labs/matrix_stack_panel.h"
#include "labs/panel.h"
#include "labs/rotations/rotations_view.h"

namespace cglab {

namespace {

using rotations::GlCall;

void gl_calls(const std::vector<GlCall>& calls) {
  ImGui::TextDisabled("GL calls (after glPushMatrix, under the view):");
  for (const GlCall& call : calls) {
    wrapped_bullet(call.text());
    if (call.op == GlCall::Op::MultMatrix) matrix_text(call.matrix);
  }
}

const char* const kLabels[] = {"1 Euler", "2 local matrix", "3 world matrix", "4 quaternion"};
const char* const kTitles[] = {"1  Euler angles X-Y-Z  (origin)", "2  Local-axis matrix  (on X)",
                               "3  World-axis matrix  (on Y)", "4  Quaternion  (rectangle corner)"};

}  // namespace

void RotationsView::input_menu_items() {
  Controls& controls = model_.controls();
  for (const auto& input : rotations::all_inputs())
    if (ImGui::MenuItem(input.name().c_str())) controls.invoke(input.name());
  ImGui::Separator();
  if (ImGui::MenuItem("reset")) controls.invoke("reset");
  if (ImGui::MenuItem("gimbal-lock demo")) controls.invoke("gimbal");
  if (ImGui::MenuItem("re-orthonormalise now")) controls.invoke("orthonormalize");
}

// Names the helicopters in the 3D view: each label sits above its helicopter, projected with the
// matrices the last frame read back from GL, in the view's viewport (the window's left part: the
// docked panel takes the rest).
void RotationsView::label_helicopters() const {
  const ImGuiIO& io = ImGui::GetIO();  // ImGui works in points; the viewport is in pixels
  const double width = view_width_ / std::max(1e-6f, io.DisplayFramebufferScale.x);
  const double height = view_height_ / std::max(1e-6f, io.DisplayFramebufferScale.y);
  ImDrawList* draw_list = ImGui::GetBackgroundDrawList();
  for (std::size_t i = 0; i < rotations::HelicopterFleet::kCount; ++i) {
    const Vec3d above = model_.fleet().position(i) + Vec3d{0, 2.9, 0};
    const Vec4d clip = projection_ * (readback_.view * Vec4d(above, 1.0));
    if (!(clip.w > 0)) continue;  // behind the camera
    const double x = (clip.x / clip.w * 0.5 + 0.5) * width;
    const double y = (0.5 - clip.y / clip.w * 0.5) * height;
    const ImVec2 size = ImGui::CalcTextSize(kLabels[i]);
    draw_list->AddText(ImVec2(static_cast<float>(x) - size.x / 2, static_cast<float>(y) - size.y),
                       IM_COL32(25, 25, 35, 255), kLabels[i]);
  }
}

void RotationsView::panel() {
  label_helicopters();
  // Right-click anywhere outside the ImGui windows: the six rotations as a menu.
  if (ImGui::BeginPopupContextVoid("rotations-menu")) {
    input_menu_items();
    ImGui::EndPopup();
  }

  const rotations::HelicopterFleet& fleet = model_.fleet();
  const auto& history = fleet.history();
  std::string recent;
  const std::size_t shown = std::min<std::size_t>(history.size(), 16);
  for (std::size_t i = history.size() - shown; i < history.size(); ++i) recent += history[i].name() + " ";
  ImGui::Text("%s since reset%s %s", counted(history.size(), "input").c_str(), history.size() > shown ? ", last:" : ":",
              recent.c_str());
  ImGui::Text("worst drift from an exact rotation: %.3e", fleet.worst_drift());
  if (model_.animating())
    ImGui::TextColored(ImVec4(0.3f, 0.8f, 1.f, 1.f),
                       "animating the last turn: %.0f%% (the stored state already took the whole step)",
                       100 * model_.turn_fraction());
  ImGui::TextDisabled("right-click the scene for the rotation menu; drag to orbit, scroll to zoom");
  if (model_.has_student()) student_section();

  if (parameter_header(model_.controls(), "Matrix stack of the last frame (k)", model_.show_stack(),
                       "view.stack.toggle"))
    matrix_stack_tree(trace_, selected_step_, "heli:euler");

  for (std::size_t i = 0; i < rotations::HelicopterFleet::kCount; ++i) helicopter_section(i);
}

// With --student: whose functions each helicopter turns by, and the first input whose state departs.
void RotationsView::student_section() const {
  ImGui::Separator();
  ImGui::TextWrapped("Student library: %s", model_.context().student_library.c_str());
  for (const auto& note : model_.student_notes()) ImGui::TextWrapped("- %s", note.c_str());
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped(
      "view: reference / student / difference (the student's helicopters; cglab's local axes, thin, "
      "beside each one that departs)");
  ImGui::PopStyleColor();
  if (const auto& divergence = model_.divergence()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.f, 0.9f, 0.2f, 1.f));
    ImGui::TextWrapped("First divergence at input %zu: %s", divergence->step, divergence->message.c_str());
    ImGui::PopStyleColor();
  } else {
    ImGui::TextColored(ImVec4(0.5f, 1.f, 0.5f, 1.f), "Your functions agree with the rule on every input so far.");
  }
}

void RotationsView::helicopter_section(std::size_t i) {
  const rotations::HelicopterFleet& fleet = model_.fleet();
  const rotations::Orientation& o = fleet.orientation(i);
  ImGui::PushID(static_cast<int>(i));
  if (ImGui::CollapsingHeader(fitted_title(kTitles[i]).c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::TextWrapped("%s", o.rule());
    switch (i) {
      case 0: {
        const Vec3d& a = fleet.euler().angles_degrees();
        ImGui::Text("stored angles (deg): x %.1f  y %.1f  z %.1f", a.x, a.y, a.z);
        if (fleet.euler().gimbal_locked()) {
          ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.95f, 0.45f, 0.1f, 1.f));
          ImGui::TextWrapped(
              "GIMBAL LOCK: y = +-90 deg, so X and Z now turn this helicopter about the same axis "
              "(try +X and +Z: the same motion here, different motions on helicopter 2).");
          ImGui::PopStyleColor();
        }
        break;
      }
      case 1:
        ImGui::Text("stored orientation M:");
        matrix_text(fleet.local_matrix().matrix());
        break;
      case 2:
        ImGui::Text("stored orientation M (no position in it):");
        matrix_text(fleet.world_matrix().matrix());
        break;
      case 3: {
        const Quatd& q = fleet.quaternion().quaternion();
        const auto aa = fleet.quaternion().axis_angle_degrees();
        ImGui::Text("stored q = (w %.5f, x %.5f, y %.5f, z %.5f)", q.w, q.x, q.y, q.z);
        ImGui::Text("angle-axis: %.3f deg about (%.4f, %.4f, %.4f)", aa.angle, aa.axis.x, aa.axis.y, aa.axis.z);
        break;
      }
      default:
        break;
    }
    gl_calls(fleet.modeling_calls(i));
    ImGui::Text("drift %.3e", o.drift());
    if (ImGui::TreeNode("GL modelviews")) {
      matrix_text(readback_.modelviews[i]);
      ImGui::TreePop();
    }
  }
  ImGui::PopID();
}

}  // namespace cglab
