// Lab 5 (Assignment 5 Parts I and II: particles, and the Bézier curve that animates them), as the
// app registers it (app/lab_registry.cpp): a ParticlesModel (model/particles_model.h, GL-free)
// drawn by a ParticlesView (particles_view.h).
#pragma once

#include <memory>

#include "labs/lab.h"
#include "labs/particles/model/particles_model.h"  // make_particles_model: the model alone

namespace cglab {

std::unique_ptr<Lab> make_particles_lab(const LabContext& context);

}  // namespace cglab
