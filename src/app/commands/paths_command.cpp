// `cglab paths [--scenes DIR] [--json]` — where this cglab finds its assets and scenes and where it
// caches the generated SPD scenes (the rule is core/data_paths.h), and the scenes the
// ray-casting lab lists. Answers "why doesn't my scene show up?" without reading code.
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/args.h"
#include "app/lab_session.h"
#include "core/data_paths.h"
#include "core/json.h"
#include "core/standard_output.h"
#include "spd/scene_catalog.h"

namespace cglab {

namespace {

bool is_folder(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_directory(p, ec);
}

void folder_list(JsonWriter& json, const std::vector<std::filesystem::path>& dirs) {
  json.begin_array();
  for (const auto& d : dirs)
    json.begin_object().key("path").value(d.string()).key("exists").value(is_folder(d)).end_object();
  json.end_array();
}

}  // namespace

int run_paths_command(std::span<const std::string> args) {
  ArgParser parser("paths", "paths [--scenes DIR] [--json]",
                   "Print where cglab looks for assets (textures, curves) and scene files, in search order, where the "
                   "generated SPD scenes are cached, and the scenes the ray-casting lab lists.");
  parser.flag("--json", "print one JSON object {asset_roots, scene_dirs, spd_cache, scenes}");
  add_scene_option(parser);
  if (!parser.parse(args)) return 0;
  apply_scene_option(parser);
  const DataPaths& paths = data_paths();
  const auto scenes = spd::scene_catalog(paths.scene_dirs);
  std::string out;
  if (parser.has("--json")) {
    JsonWriter json;
    json.begin_object().key("asset_roots");
    folder_list(json, paths.asset_roots);
    json.key("scene_dirs");
    folder_list(json, paths.scene_dirs);
    json.key("spd_cache").value(paths.spd_cache_dir.string()).key("scenes").begin_array();
    for (const auto& s : scenes) {
      json.begin_object().key("name").value(s.name).key("file");
      if (s.file.empty())
        json.null();
      else
        json.value(s.file.string());
      json.key("generator");
      if (s.generator)
        json.value(s.generator->name);
      else
        json.null();
      json.end_object();
    }
    out = json.end_array().end_object().str() + "\n";
  } else {
    auto section = [&out](const char* title, const std::vector<std::filesystem::path>& dirs) {
      out += std::string(title) + " (in search order):\n";
      for (const auto& d : dirs) out += "  " + d.string() + (is_folder(d) ? "\n" : "  (missing)\n");
    };
    section("assets", paths.asset_roots);
    section("scene folders", paths.scene_dirs);
    out += "SPD scene cache:\n  " + paths.spd_cache_dir.string() + "\nscenes the ray-casting lab lists:\n";
    for (const auto& s : scenes)
      out +=
          "  " + s.name + "  " +
          (s.file.empty() ? "(SPD " + std::string(s.generator->name) + ", generated on first use)" : s.file.string()) +
          "\n";
  }
  write_standard_output(out);
  return 0;
}

}  // namespace cglab
