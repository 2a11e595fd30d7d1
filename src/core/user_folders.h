// Where the window keeps what belongs to the user, never to cglab's shipped data:
// - settings: $XDG_CONFIG_HOME/cglab/ (default ~/.config/cglab/), window.conf (window_settings.h);
// - saved images ("Save image", Ctrl+S): $XDG_PICTURES_DIR/cglab/ when XDG_PICTURES_DIR is set,
//   else ~/cglab/ (created on first use), else the current folder when there is no $HOME;
// - saved files (Save As… of curves, configs): ~/cglab/, else the current folder.
// Saving into a shipped asset folder or the scene folder beside it (core/data_paths.h) is refused, so a Save never
// overwrites what a clone or an installation ships.
#pragma once

#include <filesystem>
#include <string>

namespace cglab {

std::filesystem::path settings_folder();
std::filesystem::path pictures_folder();
std::filesystem::path user_files_folder();

// True when `path` lies inside a shipped asset root or the scenes/ beside one (links resolved).
bool inside_shipped_data(const std::filesystem::path& path);
// Throws cglab::Error ("PATH: is inside cglab's shipped data (…); save into … instead") when it is.
void refuse_shipped_target(const std::filesystem::path& path);

}  // namespace cglab
