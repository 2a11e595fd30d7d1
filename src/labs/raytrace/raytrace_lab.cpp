// See raytrace_lab.h: the ray-tracing lab = its model + its view.
#include "labs/raytrace/raytrace_lab.h"

#include "labs/raytrace/model/raytrace_model.h"
#include "labs/raytrace/raytrace_view.h"

namespace cglab {

std::unique_ptr<Lab> make_raytrace_lab(const LabContext& context) {
  return make_model_view_lab<RaytraceModel, RaytraceView>(context);
}

std::unique_ptr<LabModel> make_raytrace_model(const LabContext& context) {
  return std::make_unique<RaytraceModel>(context);
}

}  // namespace cglab
