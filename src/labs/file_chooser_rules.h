// What the panel's file chooser decides, apart from how it is drawn (labs/file_chooser.cpp draws
// it with ImGui): where a typed path leads, the words of a failure, and the sentence a save or an
// open ends with ("saved config to /home/ana/cglab/x.config"). No ImGui, no GL: tested alone.
#pragma once

#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "core/controls.h"

namespace cglab {

// Whether the chooser lists a file of this name: it ends in one of `extensions` (any, if none).
bool lists_file(const std::string& name, const std::vector<std::string>& extensions);

// The text typed in the chooser's path field, read against the folder it shows: an absolute path,
// `~/…` (the home folder), or a name or relative path inside `folder`. A path that ends in '/' or
// names an existing folder is a folder to go into; anything else is the file to save or open (a
// save's name without one of the action's extensions gets the first one).
struct ChosenPath {
  enum class Kind { folder, file } kind = Kind::file;
  std::filesystem::path path;  // absolute, lexically normal
};
ChosenPath resolve_typed_path(const std::filesystem::path& folder, const std::string& typed, const Action& action);

// Makes the folders a save into `file` needs. Throws cglab::Error in words ("cannot save
// /a/b/x.config: /a/b cannot be made a folder, /a is a file") instead of the standard library's
// "filesystem error: cannot create directories: …".
void make_folders_for(const std::filesystem::path& file);

// A failure as the dialog shows it: a std::filesystem error in words (what was being done, to which
// path, why in plain English); anything else (cglab::Error's FILE:LINE messages) as it is.
std::string describe_failure(const std::exception& error);

// What a file action just did with `path`: "saved config to /…/x.config", "opened scene /…/y.scene".
// The noun is the action's label without its verb ("Save config as..." -> "config").
std::string file_action_report(const Action& action, const std::filesystem::path& path);

}  // namespace cglab
