// Eric Haines' Standard Procedural Databases (SPD 3.14), written by us from their published
// descriptions: each generator writes its scene in NFF at a size factor. `cglab spd NAME` and the
// ray-tracing lab's SPD scene cache call these.
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "spd/nff_writer.h"

namespace cglab::spd {

// Bumped whenever a generator's output changes, so the scene cache (scene_cache.h) never serves a
// scene an older generator wrote.
constexpr int kGeneratorRevision = 1;

struct Generator {
  std::string_view name;         // balls, gears, mount, rings, teapot, tetra, tree
  int default_size;              // the size of the files in SPD's distribution (teapot: 12)
  int min_size, max_size;        // the sizes accepted (bounded so the output stays reasonable)
  std::string_view description;  // one line for --help
  void (*write)(NffWriter& out, int size);
};

// All seven, in alphabetical order.
std::span<const Generator> generators();
// nullptr for an unknown name.
const Generator* find_generator(std::string_view name);

void write_balls(NffWriter& out, int size);
void write_gears(NffWriter& out, int size);
void write_mount(NffWriter& out, int size);
void write_rings(NffWriter& out, int size);
void write_teapot(NffWriter& out, int size);
void write_tetra(NffWriter& out, int size);
void write_tree(NffWriter& out, int size);

}  // namespace cglab::spd
