// Generated ImGui panel (see panel.h).
#include "labs/panel.h"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/data_paths.h"
#include "core/error.h"
#include "core/user_folders.h"

namespace cglab {

namespace {

std::map<std::string, bool>* g_memory = nullptr;
std::string g_scope;
std::vector<PanelItem>* g_items = nullptr;

void log_item(const std::string& id) {
  if (!g_items || !ImGui::IsItemVisible()) return;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  // Where a click is sure to land: the middle, and inside the panel's visible part.
  const ImVec2 clip_lo = ImGui::GetWindowPos(),
               clip_hi(clip_lo.x + ImGui::GetWindowWidth(), clip_lo.y + ImGui::GetWindowHeight());
  if (lo.y < clip_lo.y || hi.y > clip_hi.y) return;
  g_items->push_back({id, (lo.x + hi.x) / 2, (lo.y + hi.y) / 2});
}

// `text`, or as much of it as fits in `room` points and "…", keeping `text`'s ImGui ID.
std::string shortened(const std::string& title, float room) {
  if (ImGui::CalcTextSize(title.c_str(), nullptr, true).x <= room) return title;
  const std::string ellipsis = "\xE2\x80\xA6";  // …
  std::size_t keep = 0;
  for (std::size_t next = 0; next < title.size();) {
    std::size_t after = next + 1;
    while (after < title.size() && (static_cast<unsigned char>(title[after]) & 0xC0) == 0x80)
      ++after;  // whole UTF-8 characters
    if (ImGui::CalcTextSize((title.substr(0, after) + ellipsis).c_str()).x > room) break;
    keep = next = after;
  }
  return title.substr(0, keep) + ellipsis + "###" + title;
}

template <typename Widget> bool remembered(const char* label, bool default_open, Widget widget) {
  if (!g_memory) return widget(label, default_open);
  const std::string key = g_scope + "/" + label;
  const auto found = g_memory->find(key);
  ImGui::SetNextItemOpen(found == g_memory->end() ? default_open : found->second, ImGuiCond_Once);
  const bool open = widget(label, default_open);
  (*g_memory)[key] = open;
  return open;
}

void action_tooltip(const Action& a) {
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s\n[%s]   --input %s", a.help.c_str(), key_text(a).c_str(), a.name.c_str());
}

// The sign of a +/- pair's member ("pitch+" -> '+', "+X" -> '+'), 0 for none.
char sign_of(const std::string& name) {
  if (name.size() < 2) return 0;
  if (name.back() == '+' || name.back() == '-') return name.back();
  if (name.front() == '+' || name.front() == '-') return name.front();
  return 0;
}
std::string unsigned_name(const std::string& name) {
  return name.back() == '+' || name.back() == '-' ? name.substr(0, name.size() - 1) : name.substr(1);
}

std::string shown_label(const Action& a, std::size_t prefix) {
  return a.label.empty() ? readable_name(std::string_view(a.name).substr(prefix)) : a.label;
}

// Buttons in rows as wide as the panel: the button `label` goes on the row of the one before it
// when it fits there.
void wrap_row(const std::string& label, bool first) {
  if (first) return;
  const ImGuiStyle& style = ImGui::GetStyle();
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  const float width = ImGui::CalcTextSize(label.c_str()).x + 2 * style.FramePadding.x;
  if (ImGui::GetItemRectMax().x + style.ItemSpacing.x + width <= right) ImGui::SameLine();
}

// One row of a +/- pair: "Azimuth  [<] [>]", the minus member on the left.
void pair_row(Controls& controls, const Action& minus, const Action& plus, std::size_t prefix) {
  ImGui::PushID(&plus);
  if (ImGui::ArrowButton("minus", ImGuiDir_Left)) controls.invoke(minus.name);
  log_item(minus.name);
  action_tooltip(minus);
  ImGui::SameLine(0, 2);
  if (ImGui::ArrowButton("plus", ImGuiDir_Right)) controls.invoke(plus.name);
  log_item(plus.name);
  action_tooltip(plus);
  ImGui::SameLine();
  const std::string label = plus.label.empty() ? readable_name(unsigned_name(plus.name.substr(prefix))) : plus.label;
  ImGui::TextUnformatted(label.c_str());
  ImGui::PopID();
}

// Buttons for the actions, wrapped to the panel's width; +/- pairs as arrow rows first. `prefix`:
// characters of the group's name ("heli0.") left out of the labels.
void action_buttons(Controls& controls, const std::vector<const Action*>& actions, std::size_t prefix = 0) {
  std::map<std::string, std::pair<const Action*, const Action*>> pairs;  // unsigned name -> (minus, plus)
  for (const Action* a : actions)
    if (const char sign = sign_of(a->name))
      (sign == '-' ? pairs[unsigned_name(a->name)].first : pairs[unsigned_name(a->name)].second) = a;
  std::vector<const Action*> singles;
  for (const Action* a : actions) {
    const char sign = sign_of(a->name);
    const auto found = sign ? pairs.find(unsigned_name(a->name)) : pairs.end();
    const bool paired = found != pairs.end() && found->second.first && found->second.second;
    if (!paired)
      singles.push_back(a);
    else if (sign == '+')
      pair_row(controls, *found->second.first, *found->second.second, prefix);
  }
  bool first = true;
  for (const Action* a : singles) {
    const std::string label = shown_label(*a, prefix);
    wrap_row(label, first);
    first = false;
    ImGui::PushID(a);  // not the name alone: a parameter may share it (particles' turbulence)
    if (ImGui::Button(fitted_button_label(label).c_str())) controls.invoke(a->name);
    log_item(a->name);
    action_tooltip(*a);
    ImGui::PopID();
  }
}

bool parameter_widget(Parameter& p) {
  const std::string text = p.label.empty() ? readable_name(p.key) : p.label;
  // A check box's label is its own; the others' go above the widget when the panel is narrow.
  const std::string fitted = p.kind == ParameterKind::Boolean ? text : fitted_label(text);
  const char* label = fitted.c_str();
  switch (p.kind) {
    case ParameterKind::Number: {
      const ImGuiSliderFlags flags = p.logarithmic ? ImGuiSliderFlags_Logarithmic : 0;
      return ImGui::SliderScalar(label, ImGuiDataType_Double, p.number, &p.min, &p.max, "%.4g", flags);
    }
    case ParameterKind::Integer: {
      int lo = static_cast<int>(p.min), hi = static_cast<int>(p.max);
      // A choice among a few numbers (flight's `controlled` helicopter, `camera.follows`) is a row
      // of radio buttons, not a slider a click can land anywhere on.
      if (hi - lo <= 3) {
        bool changed = false;
        for (int v = lo; v <= hi; ++v) {
          ImGui::PushID(v);
          changed |= ImGui::RadioButton(std::to_string(v).c_str(), p.integer, v);
          ImGui::PopID();
          ImGui::SameLine();
        }
        if (fitted == text)
          ImGui::TextUnformatted(label);
        else
          ImGui::NewLine();  // the label is above the buttons
        return changed;
      }
      // A count over decades (particles: 0 to a million) on a linear slider jumps by thousands
      // per pixel; on a log one every decade gets its share (Ctrl+click types an exact value).
      const bool log_scale = p.logarithmic || (hi >= 1000 && hi / std::max(lo, 1) >= 1000);
      return ImGui::SliderInt(label, p.integer, lo, hi, "%d", log_scale ? ImGuiSliderFlags_Logarithmic : 0);
    }
    case ParameterKind::Boolean: {
      // A label too long for a narrow panel wraps beside the box.
      const ImGuiStyle& style = ImGui::GetStyle();
      const bool wraps = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize(label).x >
                         ImGui::GetContentRegionAvail().x;
      const bool changed = ImGui::Checkbox(wraps ? ("##" + text).c_str() : label, p.boolean);
      log_item("set:" + p.key);  // a click anywhere on it toggles it, so a script can click it too
      if (wraps) {
        ImGui::SameLine(0, style.ItemInnerSpacing.x);
        ImGui::TextWrapped("%s", label);
      }
      return changed;
    }
    case ParameterKind::Vector3: {
      double v[3] = {p.vector->x, p.vector->y, p.vector->z};
      const float speed = static_cast<float>((p.max - p.min) / 500.0);
      if (ImGui::DragScalarN(label, ImGuiDataType_Double, v, 3, speed, &p.min, &p.max, "%.3g")) {
        *p.vector = {v[0], v[1], v[2]};
        return true;
      }
      return false;
    }
    case ParameterKind::Color:
      return ImGui::ColorEdit3(label, &p.color->x);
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

static void draw_sections(Controls& controls);

void set_panel_memory(std::map<std::string, bool>* open_sections) { g_memory = open_sections; }
void set_panel_scope(const std::string& scope) { g_scope = scope; }

bool panel_section(const char* label, bool default_open) {
  return remembered(label, default_open, [](const char* l, bool open) {
    return ImGui::CollapsingHeader(fitted_title(l).c_str(), open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
  });
}
bool panel_tree(const char* label) {
  return remembered(label, false, [](const char* l, bool) {
    const bool open = ImGui::TreeNode(l);
    log_item(std::string("tree:") + l);
    return open;
  });
}

namespace {

struct TeachingLayout {
  TeachingArea shell_area;
  bool shell_set = false;
  TeachingArea area;  // this frame's
  int count_last_frame = 0, begun = 0;
  float next_x = 0, next_y = 0;
  std::vector<TeachingArea> placed;
};
TeachingLayout g_teaching;

}  // namespace

void set_teaching_area(const TeachingArea& area) {
  g_teaching.shell_area = area;
  g_teaching.shell_set = true;
}

void begin_teaching_windows(const TeachingArea& fallback) {
  TeachingLayout& t = g_teaching;
  t.area = t.shell_set ? t.shell_area : fallback;
  t.shell_set = false;
  // How many there were last frame decides side by side or stacked: a window opened this frame
  // finds its place from the next frame on.
  t.count_last_frame = std::max(t.begun, 1);
  t.begun = 0;
  t.next_x = t.area.x, t.next_y = t.area.y;
  t.placed.clear();
}

std::vector<TeachingArea> teaching_windows() { return g_teaching.placed; }

bool begin_teaching_window(const char* title, float preferred_width, float preferred_height, bool fit_content) {
  TeachingLayout& t = g_teaching;
  constexpr float kGap = 8;
  const int n = std::max(t.count_last_frame, t.begun + 1), left_after = std::max(0, n - t.begun - 1);
  const float right = t.area.x + t.area.width, bottom = t.area.y + t.area.height;
  const bool side_by_side = t.area.width >= static_cast<float>(n) * (kTeachingMinWidth + kGap);
  TeachingArea place{t.next_x, t.next_y, 0, 0};
  if (side_by_side) {
    // Each as wide as it wants while those after it still get their minimum.
    place.width =
        std::min(preferred_width, right - place.x - static_cast<float>(left_after) * (kTeachingMinWidth + kGap));
    place.height = std::min(preferred_height, bottom - place.y);
  } else {
    place.width = std::min(preferred_width, t.area.width);
    place.height = std::min(preferred_height, (bottom - place.y - static_cast<float>(left_after) * kGap) /
                                                  static_cast<float>(left_after + 1));
  }
  place.width = std::max(place.width, 1.0f), place.height = std::max(place.height, 1.0f);
  ImGui::SetNextWindowPos(ImVec2(place.x, place.y), ImGuiCond_Always);
  if (fit_content)
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(place.width, place.height));
  else
    ImGui::SetNextWindowSize(ImVec2(place.width, place.height), ImGuiCond_Always);
  const bool open =
      ImGui::Begin(title, nullptr,
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoMove |
                       ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_HorizontalScrollbar |
                       (fit_content ? ImGuiWindowFlags_AlwaysAutoResize : 0));
  // Where it really is this frame (a fitted window may be smaller): the next one goes beside or below.
  const ImVec2 size = ImGui::GetWindowSize();
  t.placed.push_back({place.x, place.y, size.x, size.y});
  if (side_by_side)
    t.next_x = place.x + size.x + kGap;
  else
    t.next_y = place.y + size.y + kGap;
  ++t.begun;
  return open;
}

std::string fitted_label(const std::string& label) {
  const float label_width = ImGui::CalcTextSize(label.c_str(), nullptr, true).x;
  if (label_width == 0 ||
      ImGui::CalcItemWidth() + ImGui::GetStyle().ItemInnerSpacing.x + label_width <= ImGui::GetContentRegionAvail().x)
    return label;
  ImGui::TextWrapped("%s", label.c_str());
  ImGui::SetNextItemWidth(-FLT_MIN);
  return "##" + label;
}

std::string fitted_title(const std::string& title) {
  // The arrow before the label and the frame's padding after it.
  return shortened(title,
                   ImGui::GetContentRegionAvail().x - ImGui::GetFontSize() - 3 * ImGui::GetStyle().FramePadding.x);
}

std::string fitted_button_label(const std::string& label) {
  return shortened(label, ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().FramePadding.x);
}

void wrapped_bullet(const std::string& text) {
  ImGui::Bullet();
  ImGui::TextWrapped("%s", text.c_str());
}

void set_panel_item_log(std::vector<PanelItem>* items) { g_items = items; }
void log_panel_item(const std::string& id) { log_item(id); }
std::string key_text(const Action& a) { return a.key.empty() ? std::string("no key") : "key " + a.key; }

void draw_controls_panel(Controls& controls, const DataPaths& paths) {
  // Widgets take 55 % of the panel, their labels the rest (readable, not cut at 360 pixels).
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  draw_sections(controls);
  draw_file_chooser(controls, paths);
  ImGui::PopItemWidth();
}

static void draw_sections(Controls& controls) {
  if (!controls.parameters().empty() && panel_section("Parameters")) {
    // Parameters are edited in place through their pointers; Controls is told afterwards so
    // on_change hooks and the recorder see panel edits exactly like --set.
    for (const Parameter& p : controls.parameters()) {
      if (p.shown && !p.shown()) continue;
      Parameter& editable = const_cast<Parameter&>(p);
      ImGui::PushID(p.key.c_str());
      try {
        // A change the lab refuses (a scene that does not load) throws: the ID stack stays balanced.
        if (parameter_widget(editable)) controls.notify_changed(p);
      } catch (...) {
        ImGui::PopID();
        throw;
      }
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s\n[no key]   --set %s=%s   (Ctrl+click to type a value)", p.help.c_str(), p.key.c_str(),
                          p.value().c_str());
      ImGui::PopID();
    }
    if (ImGui::Button("Reset parameters")) controls.reset_parameters();
    log_item("reset-parameters");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("every parameter back to its default\n[no key]");
  }
  std::vector<const Action*> files;
  for (const Action& a : controls.actions())
    if (!a.extensions.empty()) files.push_back(&a);
  if (!files.empty() && panel_section("Files")) {
    for (const Action* a : files) {
      wrap_row(file_button_label(*a), a == files.front());
      file_chooser_button(controls, *a);
    }
  }
  if (!controls.actions().empty() && panel_section("Actions")) {
    // Actions named PREFIX.NAME with at least kGroup siblings (one helicopter's controls, say) go
    // into a closed tree node per prefix; the rest are buttons in rows as wide as the panel.
    constexpr int kGroup = 4;
    std::map<std::string, std::vector<const Action*>> groups;
    std::vector<const Action*> loose;
    for (const Action& a : controls.actions()) {
      if (!a.argument.empty() || !a.opens_chooser_of.empty())
        continue;  // argument actions come from the mouse, the file chooser or the lab's own widgets; a
                   // chooser action's button is its file action's, under Files
      const auto dot = a.name.find('.');
      if (dot != std::string::npos)
        groups[a.name.substr(0, dot)].push_back(&a);
      else
        loose.push_back(&a);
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
      if (panel_tree(prefix.c_str())) {
        action_buttons(controls, actions, prefix.size() + 1);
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
    while (digits != std::string::npos && digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1])))
      --digits;
    if (dot != std::string::npos && digits < dot && digits > 0) {
      const std::string general = name.substr(0, digits) + "K" + name.substr(dot);
      auto [it, fresh] = instances.emplace(general, name.substr(digits, dot - digits));
      if (fresh)
        unkeyed.emplace_back(general, a.help);
      else
        it->second += ", " + name.substr(digits, dot - digits);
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
  const bool open = ImGui::CollapsingHeader(fitted_title(title).c_str());
  if (open != shown) controls.invoke(toggle);
  return open;
}

}  // namespace cglab
