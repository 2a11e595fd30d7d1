// See scene_cache.h.
#include "spd/scene_cache.h"

#include <sys/stat.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <sstream>

#include "core/error.h"
#include "core/input_file.h"
#include "core/output_file.h"
#include "core/private_folder.h"

namespace cglab::spd {

namespace fs = std::filesystem;

namespace {

// The largest entry read back (the NFF reader's own limit).
constexpr std::uint64_t kMaxEntryBytes = std::uint64_t(512) << 20;

std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : bytes) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return hash;
}

// The entry's bytes when it is a regular file (not a link), else refused; nullopt when missing.
std::optional<std::string> read_entry(const fs::path& file) {
  struct stat info {};
  if (::lstat(file.c_str(), &info) != 0 && errno == ENOENT) return std::nullopt;
  InputFile in = InputFile::open(file.string(), InputFile::Stdin::refused, InputFile::Links::refused);
  if (in.size().value_or(0) > kMaxEntryBytes) return std::string();  // not ours: generated again
  std::string bytes(static_cast<std::size_t>(in.size().value_or(0)), '\0');
  bytes.resize(in.read_up_to(bytes.data(), bytes.size()));
  return bytes;
}

}  // namespace

std::string cache_header(const Generator& generator, std::string_view body) {
  char line[160];
  std::snprintf(line, sizeof line, "# cglab SPD cache: %.*s size %d generator r%d fnv1a64 %016" PRIx64 "\n",
                static_cast<int>(generator.name.size()), generator.name.data(), generator.default_size,
                kGeneratorRevision, fnv1a(body));
  return line;
}

CachedScene cached_scene(const Generator& generator, const fs::path& cache_dir, const fs::path& cache_root) {
  const fs::path folder = cache_dir / ("r" + std::to_string(kGeneratorRevision));
  ensure_private_folder(folder, cache_root);
  CachedScene scene{folder / (std::string(generator.name) + ".nff"), {}};
  if (auto bytes = read_entry(scene.file)) {
    const std::size_t newline = bytes->find('\n');
    if (newline != std::string::npos) {
      const std::string_view body = std::string_view(*bytes).substr(newline + 1);
      if (bytes->compare(0, newline + 1, cache_header(generator, body)) == 0) {
        scene.text = std::move(*bytes);
        return scene;
      }
    }
  }
  std::ostringstream body;
  NffWriter writer(body);
  generator.write(writer, generator.default_size);
  scene.text = cache_header(generator, body.str()) + body.str();
  write_own_file(scene.file.string(), scene.text, InputFile::Links::refused);
  return scene;
}

}  // namespace cglab::spd
