// Lab 3 (Assignment 3): two hierarchical helicopters with moving subparts, a follow camera with
// glFrustum perspective, a world-fixed point light with switchable ambient/diffuse/specular,
// two textures under GL_MODULATE, and planar projected shadows on a stenciled ground quad. The
// lab is FlightModel (model/flight_model.h: controls, state, update, the dump's model half,
// GL-free) drawn by FlightView (flight_view.h: the spec's legacy GL calls, the panel).
#pragma once

#include <memory>

#include "labs/lab.h"

namespace cglab {

std::unique_ptr<Lab> make_flight_lab(const LabContext& context);
std::unique_ptr<LabModel> make_flight_model(const LabContext& context);

}  // namespace cglab
