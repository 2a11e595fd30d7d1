// See particles_lab.h.
#include "labs/particles/particles_lab.h"

#include "labs/particles/model/particles_model.h"
#include "labs/particles/particles_view.h"

namespace cglab {

std::unique_ptr<Lab> make_particles_lab(const LabContext& context) {
  return make_model_view_lab<ParticlesModel, ParticlesView>(context);
}

}  // namespace cglab
