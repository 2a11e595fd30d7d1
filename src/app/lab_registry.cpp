// The one list of labs: adding a lab is a folder under src/labs/ plus one entry here, naming its
// model and its view (each lab's own folder; the only file of app/ that includes them).
#include "app/lab_registry.h"

#include "labs/flight/flight_view.h"
#include "labs/homework/homework_view.h"
#include "labs/particles/particles_view.h"
#include "labs/raster/raster_view.h"
#include "labs/raytrace/raytrace_view.h"
#include "labs/rotations/rotations_view.h"

namespace cglab {

namespace {

// The one way a lab is put together: its model made from the context, and the view that draws it.
template <typename Model, typename View> ModelAndView make_model_view_lab(const LabContext& context) {
  auto model = std::make_unique<Model>(context);
  auto view = std::make_unique<View>(*model);
  return {std::move(model), std::move(view)};
}

// The model alone, for GL-free users.
template <typename Model> std::unique_ptr<LabModel> make_lab_model(const LabContext& context) {
  return std::make_unique<Model>(context);
}

const LabInfo kLabs[] = {
    {.name = "raster",
     .title = "Scan conversion",
     .description = "Three clicks make a smoothly colored triangle in a simulated frame buffer",
     .create = make_model_view_lab<RasterModel, RasterView>,
     .create_model = make_lab_model<RasterModel>,
     .gallery_input = "random random random",
     .runs_student_code = true},
    {.name = "rotations",
     .title = "Rotations",
     .description = "Four helicopters: Euler angles, local matrix, world matrix, quaternion",
     .create = make_model_view_lab<RotationsModel, RotationsView>,
     .create_model = make_lab_model<RotationsModel>,
     .gallery_input = "+X +Y +Y -Z",
     .runs_student_code = true},
    {.name = "flight",
     .title = "Flight",
     .description = "Two helicopters with moving parts, follow camera, lights, textures, shadows",
     .create = make_model_view_lab<FlightModel, FlightView>,
     .create_model = make_lab_model<FlightModel>,
     .runs_student_code = true},
    {.name = "raytrace",
     .title = "Ray casting",
     .description = "Whitted ray tracing of scene files and SPD scenes, BVH, threads",
     .create = make_model_view_lab<RaytraceModel, RaytraceView>,
     .create_model = make_lab_model<RaytraceModel>,
     .runs_student_code = true},
    {.name = "particles",
     .title = "Particles and curves",
     .description = "Emitter, attractor, bouncing obstacles, Bezier animation",
     .create = make_model_view_lab<ParticlesModel, ParticlesView>,
     .create_model = make_lab_model<ParticlesModel>,
     .gallery_frames = 240,
     .runs_student_code = true},
    {.name = "homework",
     .title = "Written homework",
     .description = "The triangle, its normal, the translation T and rotation R, with the worked answers",
     .create = make_model_view_lab<HomeworkModel, HomeworkView>,
     .create_model = make_lab_model<HomeworkModel>,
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
