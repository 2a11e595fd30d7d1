// See window_settings.h.
#include "app/window_settings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/input_file.h"
#include "core/memory_budget.h"
#include "core/output_file.h"
#include "core/private_folder.h"
#include "core/text_input.h"
#include "core/user_folders.h"

namespace cglab {

namespace {

constexpr const char* kHeader = "# cglab window settings (written when the window closes; other lines are kept)";
constexpr std::size_t kMaxBytes = std::size_t(1) << 20;

bool known_key(std::string_view key) {
  return key == "width" || key == "height" || key == "panel_width" || key == "panel_shown" ||
         key.rfind("open:", 0) == 0;
}

// Applies one "KEY VALUE" line to `settings`; throws cglab::Error saying what is wrong with it.
void apply_line(std::string_view key, std::string_view value, WindowSettings& settings) {
  const auto size = [&](int min) {
    const auto v = parse_integer(value, min, 16384);
    if (!v)
      throw Error("expected a size in pixels from " + std::to_string(min) + " to 16384, found " + quote_token(value));
    return static_cast<int>(*v);
  };
  if (key == "width") {
    settings.width = size(64);
  } else if (key == "height") {
    settings.height = size(64);
  } else if (key == "panel_width") {
    settings.panel_width = size(1);
  } else if (key == "panel_shown" || key.rfind("open:", 0) == 0) {
    if (value != "0" && value != "1") throw Error("expected 0 or 1, found " + quote_token(value));
    if (key == "panel_shown")
      settings.panel_shown = value == "1";
    else
      settings.open_sections[std::string(key.substr(5))] = value == "1";
  } else {
    throw Error("unknown setting " + quote_token(key) + ", kept as it is");
  }
}

// The file's lines as they are (without their '\n'), or nullopt when there is no file.
std::optional<std::vector<std::string>> raw_lines(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) return std::nullopt;
  InputFile in = InputFile::open(path);  // regular files only: a FIFO is refused, not waited on
  if (in.size().value_or(0) > kMaxBytes) throw InputError(path, 0, "larger than 1 MiB");
  std::string bytes(static_cast<std::size_t>(in.size().value_or(0)), '\0');
  bytes.resize(in.read_up_to(bytes.data(), bytes.size()));
  std::vector<std::string> lines;
  for (std::size_t start = 0; start < bytes.size();) {
    const std::size_t end = std::min(bytes.find('\n', start), bytes.size());
    lines.push_back(bytes.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

// The settings as "KEY VALUE" lines, keyed by KEY.
std::map<std::string, std::string> setting_lines(const WindowSettings& settings) {
  std::map<std::string, std::string> lines = {
      {"width", "width " + std::to_string(settings.width)},
      {"height", "height " + std::to_string(settings.height)},
      {"panel_width", "panel_width " + std::to_string(settings.panel_width)},
      {"panel_shown", std::string("panel_shown ") + (settings.panel_shown ? "1" : "0")},
  };
  for (const auto& [section, open] : settings.open_sections)
    if (!section.empty() && section.find_first_of(" \t\r\n#") == std::string::npos)
      lines["open:" + section] = "open:" + section + " " + (open ? "1" : "0");
  return lines;
}

}  // namespace

void fit_window_size(int& width, int& height) {
  const double budget_side_area = static_cast<double>(memory_budget()) / static_cast<double>(kFrameBytesPerPixel);
  double scale = std::min(1.0, static_cast<double>(kMaxWindowSide) / std::max(width, height));
  const double area = static_cast<double>(width) * height * scale * scale;
  if (area > budget_side_area) scale *= std::sqrt(budget_side_area / area);
  if (scale >= 1) return;
  width = std::max(64, static_cast<int>(width * scale));
  height = std::max(64, static_cast<int>(height * scale));
}

WindowSettings load_window_settings(const std::string& path) {
  WindowSettings settings;
  try {
    TextInput in = TextInput::open(path, kMaxBytes);  // follows a link; refuses a FIFO or device
    std::optional<InputError> first_problem;
    int problems = 0;
    while (auto line = in.next()) {
      try {
        if (line->tokens.size() != 2) throw Error("expected 'KEY VALUE'");
        apply_line(line->tokens[0], line->tokens[1], settings);
      } catch (const InputError&) {
        throw;
      } catch (const Error& e) {
        if (!first_problem) first_problem.emplace(path, line->number, e.what());
        ++problems;
      }
    }
    if (first_problem)
      std::fprintf(stderr, "cglab: warning: %s%s\n", first_problem->what(),
                   problems == 1 ? "" : (" (and " + std::to_string(problems - 1) + " more lines skipped)").c_str());
  } catch (const std::exception& e) {
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(path, ec)))
      std::fprintf(stderr, "cglab: warning: %s (settings ignored)\n", escape_for_message(e.what()).c_str());
    settings = WindowSettings{};
  }
  fit_window_size(settings.width, settings.height);
  return settings;
}

void save_window_settings(const std::string& path, const WindowSettings& settings) {
  try {
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (!folder.empty()) ensure_private_folder(folder, folder);
    std::map<std::string, std::string> pending = setting_lines(settings);
    std::string out;
    const auto lines = raw_lines(path);
    if (!lines) out = std::string(kHeader) + "\n";
    for (const std::string& line : lines.value_or(std::vector<std::string>{})) {
      const std::string_view text = std::string_view(line).substr(0, line.find('#'));
      const auto tokens = split_tokens(text);
      if (tokens.size() == 2 && known_key(tokens[0])) {
        const std::string key(tokens[0]);
        const auto value = pending.find(key);
        if (value == pending.end()) continue;  // a section no longer named, or a repeated key
        const std::size_t comment = line.find('#');
        out += value->second + (comment == std::string::npos ? "" : "  " + line.substr(comment)) + "\n";
        pending.erase(value);
        continue;
      }
      out += line + "\n";  // a comment, a blank line or a line cglab does not know: kept
    }
    for (const auto& [key, line] : pending) out += line + "\n";
    write_own_file(path, out, InputFile::Links::followed);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cglab: warning: window settings not saved: %s\n", escape_for_message(e.what()).c_str());
  }
}

std::string default_window_settings_path() {
  const std::filesystem::path folder = settings_folder();
  return folder.empty() ? std::string() : (folder / "window.conf").string();  // no home: none kept
}

}  // namespace cglab
