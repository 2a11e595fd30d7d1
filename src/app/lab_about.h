// "About this assignment": the text of src/labs/<lab>/about.md, embedded into
// the binary at build time (src/app/CMakeLists.txt: cglab_embed_about globs the files and
// generates the table), shown in a tab of the F1 overlay. A lab without one has no tab.
#pragma once

#include <string_view>

namespace cglab {

// The about.md text of `lab`; empty when it has none.
std::string_view lab_about(std::string_view lab);

}  // namespace cglab
