// The panel's built-in file chooser: a declared file action's button opens a
// popup listing a folder (filtered by the action's extensions) with a path field that completes on
// Tab, and calls the action with the chosen path — so --input and replays open and save the same
// way. Starts in the user's folder (core/user_folders.h); shipped data is never written. "Shipped
// files" looks in the data paths of the lab's LabContext, handed in by the caller.
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/data_paths.h"
#include "core/error.h"
#include "core/user_folders.h"
#include "labs/panel.h"

namespace cglab {

namespace {

namespace fs = std::filesystem;

struct Chooser {
  std::string action;     // the action it is open for
  bool open_now = false;  // asked for this frame (its button or its chooser action's key)
  fs::path folder;
  char name[1024] = {};
  std::string error;
  fs::path listed;                                    // the folder `entries` lists
  std::vector<std::pair<std::string, bool>> entries;  // name, is a folder
};
Chooser g_chooser;

bool matches(const std::string& name, const std::vector<std::string>& extensions) {
  if (extensions.empty()) return true;
  for (const auto& e : extensions)
    if (name.size() >= e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0) return true;
  return false;
}

bool holds_match(const fs::path& folder, const std::vector<std::string>& extensions) {
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && matches(it->path().filename().string(), extensions)) return true;
  return false;
}

// "Shipped files": the first shipped folder holding such files — the scene folders for scenes,
// assets/curves for curves, assets/particles for configs — else the first asset root.
fs::path shipped_folder(const Action& action, const DataPaths& paths) {
  std::vector<fs::path> candidates = paths.scene_dirs;
  std::error_code ec;
  for (const fs::path& root : paths.asset_roots)
    for (fs::directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_directory(ec)) candidates.push_back(it->path());
  for (const fs::path& folder : candidates)
    if (holds_match(folder, action.extensions)) return folder;
  return paths.asset_roots.empty() ? fs::current_path(ec) : paths.asset_roots.front();
}

void list_folder(Chooser& c, const Action& action) {
  if (c.listed == c.folder) return;
  c.listed = c.folder;
  c.entries.clear();
  std::error_code ec;
  for (fs::directory_iterator it(c.folder, ec), end; !ec && it != end && c.entries.size() < 5000; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    const bool folder = it->is_directory(ec);
    if (folder || matches(name, action.extensions)) c.entries.emplace_back(name, folder);
  }
  std::sort(c.entries.begin(), c.entries.end(),
            [](const auto& a, const auto& b) { return a.second != b.second ? a.second : a.first < b.first; });
  // A Save's folder that does not exist yet is made when saving (the user's folder on first use).
  if (ec && !(action.file_output && !fs::exists(c.folder))) c.error = c.folder.string() + ": " + ec.message();
}

// Tab in the path field: completes the name typed so far to the longest prefix its matches share.
int complete_path(ImGuiInputTextCallbackData* data) {
  auto& c = *static_cast<Chooser*>(data->UserData);
  const std::string typed(data->Buf, static_cast<std::size_t>(data->BufTextLen));
  std::string common;
  bool any = false, folder = false;
  for (const auto& [name, is_folder] : c.entries) {
    if (name.rfind(typed, 0) != 0) continue;
    if (!any)
      common = name, folder = is_folder, any = true;
    else {
      std::size_t n = 0;
      while (n < common.size() && n < name.size() && common[n] == name[n]) ++n;
      common.resize(n), folder = false;
    }
  }
  if (!any || common.size() <= typed.size()) return 0;
  data->DeleteChars(0, data->BufTextLen);
  data->InsertChars(0, common.c_str());
  if (folder) c.folder /= common, data->DeleteChars(0, data->BufTextLen);  // a whole folder name: go in
  return 0;
}

// "Open scene##open-scene": the button's words, the action's name keeping popups apart.
std::string popup_title(const Action& action) {
  std::string words = action.label.empty() ? (action.file_output ? "Save as" : "Open") : action.label;
  while (!words.empty() && words.back() == '.') words.pop_back();
  return words + "##" + action.name;
}

void chooser_popup(Controls& controls, const Action& action, const DataPaths& paths) {
  Chooser& c = g_chooser;
  const bool saving = action.file_output;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowSize(ImVec2(std::min(560.0f, display.x * 0.95f), std::min(420.0f, display.y * 0.9f)),
                           ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(popup_title(action).c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) return;
  list_folder(c, action);
  ImGui::TextWrapped("%s", action.help.c_str());
  if (ImGui::Button("Up"))
    c.folder = c.folder.has_parent_path() && c.folder.parent_path() != c.folder ? c.folder.parent_path() : c.folder;
  ImGui::SameLine();
  if (ImGui::Button("Your folder")) c.folder = user_files_folder();
  if (!saving) {
    ImGui::SameLine();
    if (ImGui::Button("Shipped files")) c.folder = shipped_folder(action, paths);
  }
  ImGui::SameLine();
  if (ImGui::Button("Current folder")) c.folder = fs::current_path();
  ImGui::TextWrapped("%s", c.folder.string().c_str());
  const float footer =
      ImGui::GetFrameHeightWithSpacing() * 2 + ImGui::GetTextLineHeightWithSpacing() * (c.error.empty() ? 0 : 2);
  if (ImGui::BeginChild("entries", ImVec2(0, -footer), true)) {
    for (const auto& [name, folder] : c.entries) {
      const std::string shown = folder ? name + "/" : name;
      if (ImGui::Selectable(shown.c_str(), !folder && name == c.name)) {
        if (folder)
          c.folder /= name;
        else
          std::snprintf(c.name, sizeof c.name, "%s", name.c_str());
      }
    }
  }
  ImGui::EndChild();
  // Opened, the path field has the keyboard: a name can be typed at once (lab keys wait meanwhile).
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  bool confirm = ImGui::InputText("file (Tab completes)", c.name, sizeof c.name,
                                  ImGuiInputTextFlags_CallbackCompletion | ImGuiInputTextFlags_EnterReturnsTrue,
                                  complete_path, &c);
  if (!c.error.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", c.error.c_str());
  confirm |= ImGui::Button(saving ? "Save" : "Open");
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  if (confirm && c.name[0]) {
    fs::path path = fs::path(c.name).is_absolute() ? fs::path(c.name) : c.folder / c.name;
    if (saving && !action.extensions.empty() && !matches(path.filename().string(), action.extensions))
      path += action.extensions.front();
    try {
      if (saving) fs::create_directories(path.parent_path());
      controls.invoke(action.name + ":" + path.string());
      c.error.clear();
      ImGui::CloseCurrentPopup();
    } catch (const std::exception& e) {
      c.error = e.what();
    }
  }
  ImGui::EndPopup();
}

// Points the chooser at `action`; it opens when draw_file_chooser runs next.
void open_chooser(const Action& action) {
  Chooser& c = g_chooser;
  if (c.action != action.name) {
    c = Chooser{};
    c.action = action.name;
    std::error_code ec;
    c.folder = fs::exists(user_files_folder(), ec) || action.file_output ? user_files_folder() : fs::current_path(ec);
  }
  c.listed.clear();
  c.error.clear();
  c.open_now = true;
}

}  // namespace

std::string file_button_label(const Action& action) {
  return action.label.empty() ? readable_name(action.name) + "..." : action.label;
}

void file_chooser_button(Controls& controls, const Action& action) {
  ImGui::PushID(action.name.c_str());
  const std::string label = file_button_label(action);
  // With a chooser action (a key for this dialog) the button is that action's, so a click is
  // recorded and replayed like the key; the chooser then opens from its request.
  const Action* opener = controls.find_chooser_of(action.name);
  if (ImGui::Button(fitted_button_label(label).c_str())) {
    if (opener)
      controls.invoke(opener->name);
    else
      open_chooser(action);
  }
  log_panel_item("file:" + action.name);
  if (opener) log_panel_item(opener->name);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s\n%s a file [%s]   --input %s:PATH", action.help.c_str(),
                      action.file_output ? "Saves" : "Opens", key_text(opener ? *opener : action).c_str(),
                      action.name.c_str());
  ImGui::PopID();
}

void draw_file_chooser(Controls& controls, const DataPaths& paths) {
  if (const std::string asked = controls.take_chooser_request(); !asked.empty())
    if (const Action* action = controls.find_action(asked)) open_chooser(*action);
  Chooser& c = g_chooser;
  const Action* action = c.action.empty() ? nullptr : controls.find_action(c.action);
  if (!action) return;  // another lab's chooser
  if (std::exchange(c.open_now, false)) ImGui::OpenPopup(popup_title(*action).c_str());
  chooser_popup(controls, *action, paths);
}

}  // namespace cglab
