// The SPD scenes as files, generated on first use: the ray-casting lab lists the seven
// generators beside the scene files and reads a generated scene from the cache folder, so a bare
// clone shows them with nothing beside it.
//
// The cache is a file cglab opens on its own (docs/hardening.md "Files cglab opens on its own"):
// its folders are private (core/private_folder.h: made 0700, owner and mode checked), an entry is
// read only if it is a regular file and not a link (O_NOFOLLOW, O_NONBLOCK, fstat), and it is
// served only if it is the generator's own output: its first line names the generator, size and
// revision and holds the FNV-1a hash of the rest. An entry that is not (corrupt, truncated,
// planted) is generated again and replaced; one that is not a regular file is refused.
#pragma once

#include <filesystem>
#include <string>

#include "spd/generators.h"

namespace cglab::spd {

struct CachedScene {
  std::filesystem::path file;  // cache_dir/rREVISION/NAME.nff
  std::string text;            // its contents, checked
};

// The scene of `generator` at its default size from cache_dir/rREVISION/NAME.nff, written
// (atomically, through core/output_file.h) when it is missing or not the generator's own.
// `cache_root` is the first folder of cache_dir that is cglab's (DataPaths::spd_cache_root).
// Throws cglab::Error when a folder is not private or cannot be made, the entry is not a regular
// file, or it cannot be written.
CachedScene cached_scene(const Generator& generator, const std::filesystem::path& cache_dir,
                         const std::filesystem::path& cache_root);

// The first line a cache entry holding `body` starts with.
std::string cache_header(const Generator& generator, std::string_view body);

}  // namespace cglab::spd
