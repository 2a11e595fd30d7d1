// The registration list of labs: adding a lab is a folder under src/labs/ plus one line in
// lab_registry.cpp. A lab is its GL-free model (labs/lab_model.h) and the view that draws it
// (labs/lab_view.h); the registry makes both, and LabHost (app/lab_host.h) joins them.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "labs/lab_context.h"
#include "labs/lab_model.h"
#include "labs/lab_view.h"

namespace cglab {

// A lab as the registry makes it: the model, and the view that draws it (and refers to it, so it
// must go first: LabHost destroys the view before the model).
struct ModelAndView {
  std::unique_ptr<LabModel> model;
  std::unique_ptr<LabView> view;
};

// One entry of the registration list (lab_registry.cpp).
struct LabInfo {
  const char* name;         // "raster"
  const char* title;        // "Scan conversion"
  const char* description;  // one line for the launcher
  // The model made from the context and its view, for a window or a headless shot (LabHost); a GL
  // context is current.
  ModelAndView (*create)(const LabContext& context);
  // The model alone, for GL-free users (dumps that need no picture, --list-actions).
  std::unique_ptr<LabModel> (*create_model)(const LabContext& context);
  const char* gallery_input = "";  // actions that make the no-display gallery picture telling
  int gallery_frames = 30;         // animation frames before the gallery picture
  // Whether the lab's model runs a student's library (LabContext::student_library, `--student`,
  // docs/exercises.md); the others refuse `--student` and point to `cglab grade`.
  bool runs_student_code = false;
};

std::span<const LabInfo> labs();
// nullptr if no lab has that name (app/lab_session.h's registered_lab turns that into a usage error).
const LabInfo* find_lab(std::string_view name);
// Every lab's name in registry order, for help texts: "raster, rotations, … or homework".
std::string lab_names_in_words();

}  // namespace cglab
