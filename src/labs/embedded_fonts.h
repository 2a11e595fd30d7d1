// The TTF files of Debian's fonts-dejavu-core, embedded at build time (cglab_embed_files in
// src/labs/CMakeLists.txt generates the definitions).
#pragma once

#include <span>

namespace cglab {

std::span<const unsigned char> embedded_font_sans();
std::span<const unsigned char> embedded_font_sans_bold();
std::span<const unsigned char> embedded_font_mono();

}  // namespace cglab
