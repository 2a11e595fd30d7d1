// LabContext's asset lookup: the one asset finder of core/data_paths.h, over the context's paths.
#include "labs/lab_context.h"

namespace cglab {

std::optional<std::filesystem::path> LabContext::locate_asset(const std::string& relative) const {
  return cglab::locate_asset(paths, relative);
}

std::filesystem::path LabContext::find_asset(const std::string& relative) const {
  return cglab::find_asset(paths, relative);
}

}  // namespace cglab
