// See matrix_stack_panel.h.
#include "labs/matrix_stack_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/counted.h"
#include "labs/ui_fonts.h"

namespace cglab {

namespace {

using Step = MatrixStackTrace::Step;

double largest_difference(const Mat4d& a, const Mat4d& b) {
  double d = 0;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(a(r, c) - b(r, c)));
  return d;
}

void selected_step(const Step& step) {
  switch (step.kind) {
    case Step::Kind::Transform:
    case Step::Kind::Load:
      ImGui::Text("%s multiplies on:", step.text.c_str());
      matrix_text(step.matrix);
      ImGui::Text("modelview after it (depth %d):", step.depth);
      matrix_text(step.modelview);
      break;
    case Step::Kind::Node:
      ImGui::Text("modelview at %s (depth %d), composed:", step.text.c_str(), step.depth);
      matrix_text(step.modelview);
      if (step.gl_modelview) {
        ImGui::Text("read back from GL (glGetFloatv), largest difference %.1e:",
                    largest_difference(step.modelview, *step.gl_modelview));
        matrix_text(*step.gl_modelview);
      }
      break;
    case Step::Kind::Push:
    case Step::Kind::Pop:
      ImGui::Text("%s: depth now %d; top of the stack:", step.text.c_str(), step.depth);
      matrix_text(step.modelview);
      break;
  }
}

}  // namespace

void matrix_text(const Mat4d& m, bool compact) {
  // + 0.0 turns a negative zero into a positive one: "-0.000" would read as a sign that is not there.
  // In the mono face, so that the columns line up; a row never wraps: where the rows are wider
  // than the room left, they scroll sideways in a strip of their own.
  const char* format = compact ? " [% 5.2f % 5.2f % 5.2f % 6.2f]" : "  [% 8.3f % 8.3f % 8.3f % 8.3f]";
  char rows[4][96];
  for (int r = 0; r < 4; ++r)
    std::snprintf(rows[r], sizeof rows[r], format, m(r, 0) + 0.0, m(r, 1) + 0.0, m(r, 2) + 0.0, m(r, 3) + 0.0);
  ImGui::PushFont(ui_fonts().mono);
  const ImGuiStyle& style = ImGui::GetStyle();
  const bool strip = ImGui::CalcTextSize(rows[0]).x > ImGui::GetContentRegionAvail().x;
  if (strip) {
    ImGui::PushID(static_cast<int>(ImGui::GetCursorPosY()));
    ImGui::BeginChild("matrix", ImVec2(0, 4 * ImGui::GetTextLineHeightWithSpacing() + style.ScrollbarSize), false,
                      ImGuiWindowFlags_HorizontalScrollbar);
  }
  ImGui::PushTextWrapPos(-1.0f);
  for (const char* row : rows) ImGui::TextUnformatted(row);
  ImGui::PopTextWrapPos();
  if (strip) {
    ImGui::EndChild();
    ImGui::PopID();
  }
  ImGui::PopFont();
}

void matrix_stack_tree(const MatrixStackTrace& trace, int& selected, const std::string& default_node, float height) {
  const auto& steps = trace.steps();
  if (steps.empty()) {
    ImGui::TextDisabled("(no frame drawn yet)");
    return;
  }
  if (selected < 0 || selected >= static_cast<int>(steps.size())) selected = std::max(0, trace.find_node(default_node));
  ImGui::TextWrapped("%s, %s. Pick a row:", counted(steps.size(), "step").c_str(),
                     trace.balanced() ? "every push popped" : "UNBALANCED: a push without its pop, or a pop too many");
  selected_step(steps[static_cast<std::size_t>(selected)]);
  ImGui::BeginChild("matrix-stack", ImVec2(0, height), true, ImGuiWindowFlags_HorizontalScrollbar);
  // open[d]: whether the tree level opened by the push at depth d is shown (ImGui::TreeNode).
  std::vector<bool> open{true};
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Step& step = steps[i];
    const bool shown = std::all_of(open.begin(), open.end(), [](bool b) { return b; });
    ImGui::PushID(static_cast<int>(i));
    const bool is_selected = static_cast<int>(i) == selected;
    switch (step.kind) {
      case Step::Kind::Push: {
        bool opened = false;
        if (shown) {
          ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_DefaultOpen | ImGuiTreeNodeFlags_OpenOnArrow;
          if (is_selected) flags |= ImGuiTreeNodeFlags_Selected;
          opened = ImGui::TreeNodeEx("push", flags, "glPushMatrix()  depth %d", step.depth);
          if (ImGui::IsItemClicked()) selected = static_cast<int>(i);
        }
        open.push_back(opened);
        break;
      }
      case Step::Kind::Pop:
        if (open.size() > 1) {
          const bool was_open = open.back();
          open.pop_back();
          if (was_open && shown) {
            if (ImGui::Selectable("glPopMatrix()", is_selected)) selected = static_cast<int>(i);
            ImGui::TreePop();
          }
        }
        break;
      case Step::Kind::Node:
        if (shown) {
          ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1.f));
          if (ImGui::Selectable(("@ " + step.text).c_str(), is_selected)) selected = static_cast<int>(i);
          ImGui::PopStyleColor();
        }
        break;
      case Step::Kind::Load:
      case Step::Kind::Transform:
        if (shown && ImGui::Selectable(step.text.c_str(), is_selected)) selected = static_cast<int>(i);
        break;
    }
    ImGui::PopID();
  }
  // A trace cut short (a frame with an unmatched push) still closes every tree level it opened.
  for (std::size_t d = open.size(); d > 1; --d)
    if (open[d - 1] && std::all_of(open.begin(), open.begin() + static_cast<long>(d - 1), [](bool b) { return b; }))
      ImGui::TreePop();
  ImGui::EndChild();
}

}  // namespace cglab
