// Lab 2 (Assignment 2): four helicopters turned by the same ±X/±Y/±Z inputs through four rotation
// representations — Euler angles, local-axis matrix, world-axis matrix, quaternion. The lab is
// RotationsModel (model/rotations_model.h: controls, state, what the dump prints, GL-free) drawn
// by RotationsView (rotations_view.h: the spec's legacy GL calls, the panel).
#pragma once

#include <memory>

#include "labs/lab.h"

namespace cglab {

std::unique_ptr<Lab> make_rotations_lab(const LabContext& context);
std::unique_ptr<LabModel> make_rotations_model(const LabContext& context);

}  // namespace cglab
