// The one list of labs. A lab whose create is nullptr is not built yet: the launcher shows it as
// "coming" and the commands refuse it.
#include "app/lab_registry.h"
#include "labs/raster/raster_lab.h"
#include "labs/raytrace/raytrace_lab.h"
#include "labs/flight/flight_lab.h"
#include "labs/particles/particles_lab.h"
#include "labs/rotations/rotations_lab.h"

namespace cglab {

namespace {
const LabInfo kLabs[] = {
    {"raster", "Scan conversion", "Three clicks make a smoothly colored triangle in a simulated frame buffer", make_raster_lab, "random random random"},
    {"rotations", "Rotations", "Four helicopters: Euler angles, local matrix, world matrix, quaternion", make_rotations_lab, "+X +Y +Y -Z"},
    {"flight", "Flight", "Two helicopters with moving parts, follow camera, lights, textures, shadows", make_flight_lab},
    {"raytrace", "Ray casting", "Whitted ray tracing of scene files and SPD scenes, BVH, threads", make_raytrace_lab},
    {"particles", "Particles and curves", "Emitter, attractor, bouncing obstacles, Bezier animation", make_particles_lab, "", 240},
};
}  // namespace

std::span<const LabInfo> labs() { return kLabs; }

const LabInfo* find_lab(std::string_view name) {
  for (const auto& lab : kLabs)
    if (lab.name == name) return &lab;
  return nullptr;
}

}  // namespace cglab
