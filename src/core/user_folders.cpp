// See user_folders.h.
#include "core/user_folders.h"

#include <pwd.h>
#include <unistd.h>

#include <cstdlib>

#include "core/data_paths.h"
#include "core/error.h"

namespace cglab {

namespace fs = std::filesystem;

namespace {

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

fs::path home_or_current(const char* below) {
  const std::string home = home_folder();
  return home.empty() ? fs::path(".") : fs::path(home) / below;
}

// Inside `folder` after resolving links of both (weakly: the target may not exist yet).
bool inside(const fs::path& path, const fs::path& folder) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) return false;
  const fs::path a = fs::weakly_canonical(fs::absolute(path), ec), b = fs::weakly_canonical(folder, ec);
  if (ec) return false;
  auto pi = a.begin();
  for (auto fi = b.begin(); fi != b.end(); ++fi, ++pi)
    if (pi == a.end() || *pi != *fi) return false;
  return true;
}

}  // namespace

std::string home_folder() {
  const std::string home = environment("HOME");
  if (!home.empty()) return home;
  // No $HOME (a cron job, `env -i`): the home the password database gives, as getpwuid(3) advises.
  const passwd* entry = ::getpwuid(::getuid());
  return entry && entry->pw_dir && entry->pw_dir[0] == '/' ? entry->pw_dir : "";
}

fs::path settings_folder() {
  const std::string xdg = environment("XDG_CONFIG_HOME");
  if (!xdg.empty()) return fs::path(xdg) / "cglab";
  const std::string home = home_folder();
  return home.empty() ? fs::path() : fs::path(home) / ".config" / "cglab";  // no home: nothing kept
}

fs::path pictures_folder() {
  const std::string xdg = environment("XDG_PICTURES_DIR");
  return xdg.empty() ? home_or_current("cglab") : fs::path(xdg) / "cglab";
}

fs::path user_files_folder() { return home_or_current("cglab"); }

bool inside_shipped_data(const fs::path& path) {
  const DataPaths& paths = data_paths();
  // The asset roots and the scene folders beside them (a user's --scenes folders are the user's).
  for (const auto& root : paths.asset_roots)
    if (inside(path, root) || inside(path, root.parent_path() / "scenes")) return true;
  return false;
}

void refuse_shipped_target(const fs::path& path) {
  if (inside_shipped_data(path))
    throw Error(path.string() + ": is inside cglab's shipped data, which a save never overwrites; save into " +
                user_files_folder().string() + " (or any folder of yours) instead");
}

}  // namespace cglab
