// RotationsLab::panel(): the teaching panel of Lab 2 — every helicopter's stored state live
// (angles, matrix, quaternion and its angle-axis), the GL calls that built its transform, drift,
// the gimbal-lock state — and the right-click menu with the six rotations (Assignment 2,
// "menu selection").
#include <imgui.h>

#include <cstdio>
#include <string>

#include "labs/rotations/rotations_lab.h"

namespace cglab {

namespace {

using rotations::GlCall;

void matrix_rows(const char* id, const Mat4d& m) {
  ImGui::PushID(id);
  for (int r = 0; r < 4; ++r) ImGui::Text("  [% 8.4f % 8.4f % 8.4f % 8.4f]", m(r, 0), m(r, 1), m(r, 2), m(r, 3));
  ImGui::PopID();
}

void gl_calls(const std::vector<GlCall>& calls) {
  ImGui::TextDisabled("GL calls (after glPushMatrix, under the view):");
  for (const GlCall& call : calls) {
    ImGui::BulletText("%s", call.text().c_str());
    if (call.op == GlCall::Op::MultMatrix) matrix_rows("M", call.matrix);
  }
}

const char* const kTitles[] = {"1  Euler angles X-Y-Z  (origin)", "2  Local-axis matrix  (on X)",
                               "3  World-axis matrix  (on Y)", "4  Quaternion  (rectangle corner)"};

}  // namespace

void RotationsLab::input_menu_items() {
  for (const auto& input : rotations::all_inputs())
    if (ImGui::MenuItem(input.name().c_str())) controls_.invoke(input.name());
  ImGui::Separator();
  if (ImGui::MenuItem("reset")) controls_.invoke("reset");
  if (ImGui::MenuItem("gimbal-lock demo")) controls_.invoke("gimbal");
  if (ImGui::MenuItem("re-orthonormalise now")) controls_.invoke("orthonormalize");
}

void RotationsLab::panel() {
  // Right-click anywhere outside the ImGui windows: the six rotations as a menu.
  if (ImGui::BeginPopupContextVoid("rotations-menu")) {
    input_menu_items();
    ImGui::EndPopup();
  }

  const auto& history = fleet_.history();
  std::string recent;
  const std::size_t shown = std::min<std::size_t>(history.size(), 16);
  for (std::size_t i = history.size() - shown; i < history.size(); ++i) recent += history[i].name() + " ";
  ImGui::Text("%zu inputs since reset%s %s", history.size(), history.size() > shown ? ", last:" : ":", recent.c_str());
  ImGui::Text("worst drift from an exact rotation: %.3e", fleet_.worst_drift());
  ImGui::TextDisabled("right-click the scene for the rotation menu; drag to orbit, scroll to zoom");

  for (std::size_t i = 0; i < rotations::HelicopterFleet::kCount; ++i) {
    const rotations::Orientation& o = fleet_.orientation(i);
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::CollapsingHeader(kTitles[i], ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::TextWrapped("%s", o.rule());
      switch (i) {
        case 0: {
          const Vec3d& a = fleet_.euler().angles_degrees();
          ImGui::Text("stored angles (deg): x %.1f  y %.1f  z %.1f", a.x, a.y, a.z);
          if (fleet_.euler().gimbal_locked())
            ImGui::TextColored({0.85f, 0.3f, 0.f, 1.f},
                               "GIMBAL LOCK: y = +-90 deg, so X and Z now turn about the same axis\n"
                               "(try +X and +Z: same motion here, different on helicopter 2)");
          break;
        }
        case 1: ImGui::Text("stored orientation M:"); matrix_rows("stored", fleet_.local_matrix().matrix()); break;
        case 2: ImGui::Text("stored orientation M (no position in it):"); matrix_rows("stored", fleet_.world_matrix().matrix()); break;
        case 3: {
          const Quatd& q = fleet_.quaternion().quaternion();
          const auto aa = fleet_.quaternion().axis_angle_degrees();
          ImGui::Text("stored q = (w %.5f, x %.5f, y %.5f, z %.5f)", q.w, q.x, q.y, q.z);
          ImGui::Text("angle-axis: %.3f deg about (%.4f, %.4f, %.4f)", aa.angle, aa.axis.x, aa.axis.y, aa.axis.z);
          break;
        }
        default: break;
      }
      gl_calls(fleet_.modeling_calls(i));
      ImGui::Text("drift %.3e", o.drift());
      if (ImGui::TreeNode("modelview read back from GL")) {
        matrix_rows("mv", readback_.modelviews[i]);
        ImGui::TreePop();
      }
    }
    ImGui::PopID();
  }
}

}  // namespace cglab
