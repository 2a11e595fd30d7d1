// Lab 1 (Assignment 1): scan conversion into a simulated frame buffer — the GL-free model
// (model/raster_model.h: the frame buffer, clicks, random triangles, undo, step mode) joined with
// the view that shows it with glDrawPixels (raster_view.h). Only app/lab_registry.cpp includes this.
#pragma once

#include <memory>

#include "labs/lab.h"
#include "labs/raster/model/raster_model.h"  // make_raster_model, the model alone

namespace cglab {

// The whole lab, for a window or a headless shot (a GL context is current).
std::unique_ptr<Lab> make_raster_lab(const LabContext& context);

}  // namespace cglab
