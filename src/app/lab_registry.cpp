// The one list of labs: adding a lab is a folder under src/labs/ plus one entry here.
#include "app/lab_registry.h"
#include "labs/flight/flight_lab.h"
#include "labs/homework/homework_lab.h"
#include "labs/particles/particles_lab.h"
#include "labs/raster/raster_lab.h"
#include "labs/raytrace/raytrace_lab.h"
#include "labs/rotations/rotations_lab.h"

namespace cglab {

namespace {
const LabInfo kLabs[] = {
    {.name = "raster",
     .title = "Scan conversion",
     .description = "Three clicks make a smoothly colored triangle in a simulated frame buffer",
     .create = make_raster_lab,
     .create_model = make_raster_model,
     .gallery_input = "random random random",
     .runs_student_code = true},
    {.name = "rotations",
     .title = "Rotations",
     .description = "Four helicopters: Euler angles, local matrix, world matrix, quaternion",
     .create = make_rotations_lab,
     .create_model = make_rotations_model,
     .gallery_input = "+X +Y +Y -Z",
     .runs_student_code = true},
    {.name = "flight",
     .title = "Flight",
     .description = "Two helicopters with moving parts, follow camera, lights, textures, shadows",
     .create = make_flight_lab,
     .create_model = make_flight_model,
     .runs_student_code = true},
    {.name = "raytrace",
     .title = "Ray casting",
     .description = "Whitted ray tracing of scene files and SPD scenes, BVH, threads",
     .create = make_raytrace_lab,
     .create_model = make_raytrace_model,
     .runs_student_code = true},
    {.name = "particles",
     .title = "Particles and curves",
     .description = "Emitter, attractor, bouncing obstacles, Bezier animation",
     .create = make_particles_lab,
     .create_model = make_particles_model,
     .gallery_frames = 240,
     .runs_student_code = true},
    {.name = "homework",
     .title = "Written homework",
     .description = "The triangle, its normal, the translation T and rotation R, with the worked answers",
     .create = make_homework_lab,
     .create_model = make_homework_model,
     .gallery_frames = 1},
};
}  // namespace

std::span<const LabInfo> labs() { return kLabs; }

std::string lab_names_in_words() {
  std::string words;
  for (std::size_t i = 0; i < std::size(kLabs); ++i) {
    if (i > 0) words += i + 1 == std::size(kLabs) ? " or " : ", ";
    words += kLabs[i].name;
  }
  return words;
}

const LabInfo* find_lab(std::string_view name) {
  for (const auto& lab : kLabs)
    if (lab.name == name) return &lab;
  return nullptr;
}

}  // namespace cglab
