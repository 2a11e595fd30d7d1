// Generated ImGui panel (see panel.h).
#include "labs/panel.h"

#include <imgui.h>

namespace cglab {

namespace {

bool parameter_widget(Parameter& p) {
  const char* label = p.key.c_str();
  switch (p.kind) {
    case ParameterKind::Number: {
      const ImGuiSliderFlags flags = p.logarithmic ? ImGuiSliderFlags_Logarithmic : 0;
      return ImGui::SliderScalar(label, ImGuiDataType_Double, p.number, &p.min, &p.max, "%.4g", flags);
    }
    case ParameterKind::Integer: {
      int lo = static_cast<int>(p.min), hi = static_cast<int>(p.max);
      return ImGui::SliderInt(label, p.integer, lo, hi, "%d", p.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
    }
    case ParameterKind::Boolean: return ImGui::Checkbox(label, p.boolean);
    case ParameterKind::Vector3: {
      double v[3] = {p.vector->x, p.vector->y, p.vector->z};
      const float speed = static_cast<float>((p.max - p.min) / 500.0);
      if (ImGui::DragScalarN(label, ImGuiDataType_Double, v, 3, speed, &p.min, &p.max, "%.3g")) {
        *p.vector = {v[0], v[1], v[2]};
        return true;
      }
      return false;
    }
    case ParameterKind::Color: return ImGui::ColorEdit3(label, &p.color->x);
    case ParameterKind::Choice: {
      bool changed = false;
      if (ImGui::BeginCombo(label, p.options[static_cast<std::size_t>(*p.choice)].c_str())) {
        for (std::size_t i = 0; i < p.options.size(); ++i) {
          if (ImGui::Selectable(p.options[i].c_str(), static_cast<int>(i) == *p.choice)) {
            *p.choice = static_cast<int>(i);
            changed = true;
          }
        }
        ImGui::EndCombo();
      }
      return changed;
    }
  }
  return false;
}

}  // namespace

void draw_controls_panel(Controls& controls) {
  if (!controls.parameters().empty() && ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) {
    // Parameters are edited in place through their pointers; Controls is told afterwards so
    // on_change hooks and the recorder see panel edits exactly like --set.
    for (const Parameter& p : controls.parameters()) {
      Parameter& editable = const_cast<Parameter&>(p);
      ImGui::PushID(p.key.c_str());
      if (parameter_widget(editable)) controls.notify_changed(p);
      if (ImGui::IsItemHovered() && !p.help.empty()) ImGui::SetTooltip("%s", p.help.c_str());
      ImGui::PopID();
    }
    if (ImGui::Button("Reset parameters")) controls.reset_parameters();
  }
  if (!controls.actions().empty() && ImGui::CollapsingHeader("Actions", ImGuiTreeNodeFlags_DefaultOpen)) {
    int in_row = 0;
    for (const Action& a : controls.actions()) {
      if (!a.argument.empty()) continue;  // argument actions come from the mouse or the lab's own widgets
      if (in_row > 0 && in_row % 4 != 0) ImGui::SameLine();
      ++in_row;
      if (ImGui::Button(a.name.c_str())) controls.invoke(a.name);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s%s%s", a.help.c_str(), a.key.empty() ? "" : "  [key: ", a.key.empty() ? "" : (a.key + "]").c_str());
    }
  }
}

void draw_key_help(const Controls& controls) {
  if (ImGui::BeginTable("keys", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
    for (const Action& a : controls.actions()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(a.key.empty() ? "-" : a.key.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(a.name.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(a.help.c_str());
    }
    ImGui::EndTable();
  }
}

}  // namespace cglab
