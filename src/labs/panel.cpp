// Generated ImGui panel (see panel.h).
#include "labs/panel.h"

#include <imgui.h>

#include <cctype>
#include <map>
#include <string>
#include <vector>

namespace cglab {

namespace {

// Buttons for the actions, wrapped to the panel's width; hovering one shows its help and key.
void action_buttons(Controls& controls, const std::vector<const Action*>& actions) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  bool first = true;
  for (const Action* a : actions) {
    const float width = ImGui::CalcTextSize(a->name.c_str()).x + 2 * style.FramePadding.x;
    if (!first) {
      const float next = ImGui::GetItemRectMax().x + style.ItemSpacing.x + width;
      if (next <= right) ImGui::SameLine();
    }
    first = false;
    if (ImGui::Button(a->name.c_str())) controls.invoke(a->name);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s%s%s", a->help.c_str(), a->key.empty() ? "" : "  [key: ", a->key.empty() ? "" : (a->key + "]").c_str());
  }
}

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
    // Actions named PREFIX.NAME with at least kGroup siblings (one helicopter's controls, say) go
    // into a closed tree node per prefix; the rest are buttons in rows as wide as the panel.
    constexpr int kGroup = 4;
    std::map<std::string, std::vector<const Action*>> groups;
    std::vector<const Action*> loose;
    for (const Action& a : controls.actions()) {
      if (!a.argument.empty()) continue;  // argument actions come from the mouse or the lab's own widgets
      const auto dot = a.name.find('.');
      if (dot != std::string::npos) groups[a.name.substr(0, dot)].push_back(&a);
      else loose.push_back(&a);
    }
    for (auto it = groups.begin(); it != groups.end();) {
      if (it->second.size() >= kGroup) {
        ++it;
        continue;
      }
      loose.insert(loose.end(), it->second.begin(), it->second.end());
      it = groups.erase(it);
    }
    action_buttons(controls, loose);
    for (const auto& [prefix, actions] : groups)
      if (ImGui::TreeNode(prefix.c_str())) {
        action_buttons(controls, actions);
        ImGui::TreePop();
      }
  }
}

void draw_key_help(const Controls& controls) {
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
  auto row = [](const std::string& left, const std::string& middle, const std::string& right) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(left.c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(middle.c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(right.c_str());
  };
  ImGui::TextUnformatted("Keys");
  if (ImGui::BeginTable("keys", 3, flags)) {
    for (const Action& a : controls.actions())
      if (!a.key.empty()) row(a.key, a.name, a.help);
    ImGui::EndTable();
  }
  if (!controls.mouse_bindings().empty()) {
    ImGui::Spacing();
    ImGui::TextUnformatted("Mouse (over the view)");
    if (ImGui::BeginTable("mouse", 2, flags)) {
      for (const MouseBinding& m : controls.mouse_bindings()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(m.gesture.c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(m.help.c_str());
      }
      ImGui::EndTable();
    }
  }
  // Actions without a key are panel buttons and --input names; the per-instance ones (heli0.x,
  // heli1.x) are listed once as heliK.x.
  std::vector<std::pair<std::string, std::string>> unkeyed;
  std::map<std::string, std::string> instances;  // "heliK.pitch+" -> "0, 1"
  for (const Action& a : controls.actions()) {
    if (!a.key.empty()) continue;
    const std::string name = a.name + (a.argument.empty() ? "" : ":" + a.argument);
    const auto dot = name.find('.');
    std::size_t digits = dot;
    while (digits != std::string::npos && digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
    if (dot != std::string::npos && digits < dot && digits > 0) {
      const std::string general = name.substr(0, digits) + "K" + name.substr(dot);
      auto [it, fresh] = instances.emplace(general, name.substr(digits, dot - digits));
      if (fresh) unkeyed.emplace_back(general, a.help);
      else it->second += ", " + name.substr(digits, dot - digits);
      continue;
    }
    unkeyed.emplace_back(name, a.help);
  }
  if (!unkeyed.empty() && ImGui::TreeNode("actions without a key (panel buttons, --input NAME)")) {
    if (ImGui::BeginTable("unkeyed", 2, flags)) {
      for (const auto& [name, help] : unkeyed) {
        const auto it = instances.find(name);
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted((it == instances.end() ? name : name + "  (K = " + it->second + ")").c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(help.c_str());
      }
      ImGui::EndTable();
    }
    ImGui::TreePop();
  }
}

bool parameter_header(Controls& controls, const char* title, bool shown, const char* toggle) {
  ImGui::SetNextItemOpen(shown, ImGuiCond_Always);
  const bool open = ImGui::CollapsingHeader(title);
  if (open != shown) controls.invoke(toggle);
  return open;
}

}  // namespace cglab
