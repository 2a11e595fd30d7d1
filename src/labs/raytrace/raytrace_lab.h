// Lab 4 (Assignment 4): the ray tracer in a window — RaytraceModel (model/raytrace_model.h, GL-free)
// drawn by RaytraceView (raytrace_view.h). The app reaches it only through its registry entry.
#pragma once

#include <memory>

#include "labs/lab.h"

namespace cglab {

std::unique_ptr<Lab> make_raytrace_lab(const LabContext& context);
std::unique_ptr<LabModel> make_raytrace_model(const LabContext& context);

}  // namespace cglab
