// Where the window keeps what belongs to the user, never to cglab's shipped data:
// - settings: $XDG_CONFIG_HOME/cglab/ (default ~/.config/cglab/), window.conf (window_settings.h);
// - saved images ("Save image", Ctrl+S): $XDG_PICTURES_DIR/cglab/ when XDG_PICTURES_DIR is set,
//   else ~/cglab/ (created on first use);
// - saved files (Save As… of curves, configs): ~/cglab/.
// ~ is $HOME, or the password database's home when HOME is unset (home_folder()); only when
// neither exists do saved images and files fall back to the current folder, and settings are
// not kept at all (settings_folder() is empty: nothing is written into the current folder).
// The settings folder is private (core/private_folder.h).
// Saving into a shipped asset folder or the scene folder beside it (core/data_paths.h) is refused, so a Save never
// overwrites what a clone or an installation ships.
#pragma once

#include <filesystem>
#include <string>

namespace cglab {

// $HOME, else the user's home from the password database, else "".
std::string home_folder();
std::filesystem::path settings_folder();
std::filesystem::path pictures_folder();
std::filesystem::path user_files_folder();

// True when `path` lies inside a shipped asset root or the scenes/ beside one (links resolved).
bool inside_shipped_data(const std::filesystem::path& path);
// Throws cglab::Error ("PATH: is inside cglab's shipped data (…); save into … instead") when it is.
void refuse_shipped_target(const std::filesystem::path& path);

}  // namespace cglab
