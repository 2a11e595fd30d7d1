// See scene_cache.h.
#include "spd/scene_cache.h"

#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace cglab::spd {

namespace fs = std::filesystem;

fs::path cached_scene(const Generator& generator, const fs::path& cache_dir) {
  const fs::path folder = cache_dir / ("r" + std::to_string(kGeneratorRevision));
  const fs::path file = folder / (std::string(generator.name) + ".nff");
  std::error_code ec;
  if (fs::is_regular_file(file, ec)) return file;
  fs::create_directories(folder, ec);
  if (ec) throw Error("cannot create the SPD scene cache " + folder.string() + ": " + ec.message());
  std::ostringstream text;
  NffWriter writer(text);
  generator.write(writer, generator.default_size);
  write_file_atomically(file.string(), text.str());
  return file;
}

}  // namespace cglab::spd
