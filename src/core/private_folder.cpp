// See private_folder.h.
#include "core/private_folder.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/input_file.h"

namespace cglab {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const fs::path& folder, const std::string& why) {
  throw Error(folder.string() + ": " + why + " (cglab keeps its own files only in a folder of yours alone)");
}

void check_private(const fs::path& folder) {
  struct stat info {};
  if (::lstat(folder.c_str(), &info) != 0) refuse(folder, std::string("cannot look at it: ") + std::strerror(errno));
  if (!S_ISDIR(info.st_mode)) refuse(folder, std::string("is not a folder but ") + file_kind_name(info.st_mode));
  if (info.st_uid != ::geteuid())
    refuse(folder,
           "is not private: owned by user " + std::to_string(info.st_uid) + ", not " + std::to_string(::geteuid()));
  if ((info.st_mode & (S_IWGRP | S_IWOTH)) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(info.st_mode & 07777));
    refuse(folder, std::string("is not private: others may write in it (mode ") + mode + ")");
  }
}

}  // namespace

void ensure_private_folder(const fs::path& folder, const fs::path& owned_from) {
  // The levels from owned_from down to folder, top first.
  std::vector<fs::path> levels;
  for (fs::path p = folder; !p.empty(); p = p.parent_path()) {
    levels.insert(levels.begin(), p);
    if (p == owned_from || p == p.parent_path()) break;
  }
  if (levels.front() != owned_from) throw Error(folder.string() + ": not inside " + owned_from.string());
  std::error_code ec;
  if (owned_from.has_parent_path()) fs::create_directories(owned_from.parent_path(), ec);
  for (const fs::path& level : levels) {
    if (::mkdir(level.c_str(), 0700) != 0 && errno != EEXIST)
      refuse(level, std::string("cannot create it: ") + std::strerror(errno));
    check_private(level);
  }
}

}  // namespace cglab
