// The registration list of labs: adding a lab is a folder under src/labs/ plus one line in
// lab_registry.cpp.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "labs/lab.h"

namespace cglab {

std::span<const LabInfo> labs();
// nullptr if no lab has that name (app/lab_session.h's create_lab turns that into a usage error).
const LabInfo* find_lab(std::string_view name);
// Every lab's name in registry order, for help texts: "raster, rotations, … or homework".
std::string lab_names_in_words();

}  // namespace cglab
