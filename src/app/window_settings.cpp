// See window_settings.h.
#include "app/window_settings.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/error.h"
#include "core/output_file.h"
#include "core/text_input.h"
#include "core/user_folders.h"

namespace cglab {

namespace {

constexpr const char* kHeader = "# cglab window settings (written when the window closes)";

int number(const TextInput& in, const InputLine& line, int min, int max) {
  return static_cast<int>(in.integer(line, 1, "a size in pixels", min, max));
}

}  // namespace

WindowSettings load_window_settings(const std::string& path) {
  WindowSettings settings;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return settings;
  try {
    TextInput in = TextInput::open(path, std::size_t(1) << 20);
    WindowSettings read;
    while (auto line = in.next()) {
      if (line->tokens.size() != 2) in.fail(line->number, "expected 'KEY VALUE'");
      const std::string_view key = line->tokens[0], value = line->tokens[1];
      if (key == "width")
        read.width = number(in, *line, 64, 16384);
      else if (key == "height")
        read.height = number(in, *line, 64, 16384);
      else if (key == "panel_width")
        read.panel_width = number(in, *line, 1, 16384);
      else if (key == "panel_shown" || key.rfind("open:", 0) == 0) {
        if (value != "0" && value != "1") in.fail(line->number, "expected 0 or 1");
        if (key == "panel_shown")
          read.panel_shown = value == "1";
        else
          read.open_sections[std::string(key.substr(5))] = value == "1";
      } else {
        in.fail(line->number, "unknown setting '" + std::string(key) + "'");
      }
    }
    settings = read;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cglab: warning: %s (settings ignored)\n", escape_for_message(e.what()).c_str());
  }
  return settings;
}

void save_window_settings(const std::string& path, const WindowSettings& settings) {
  std::ostringstream out;
  out << kHeader << "\nwidth " << settings.width << "\nheight " << settings.height << "\npanel_width "
      << settings.panel_width << "\npanel_shown " << (settings.panel_shown ? 1 : 0) << "\n";
  for (const auto& [section, open] : settings.open_sections)
    if (section.find_first_of(" \t\n#") == std::string::npos)
      out << "open:" << section << " " << (open ? 1 : 0) << "\n";
  try {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    write_output_file(path, out.str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cglab: warning: window settings not saved: %s\n", escape_for_message(e.what()).c_str());
  }
}

std::string default_window_settings_path() { return (settings_folder() / "window.conf").string(); }

}  // namespace cglab
