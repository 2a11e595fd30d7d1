// See particles_lab.h.
#include "labs/particles/particles_lab.h"

#include "labs/particles/model/particles_model.h"
#include "labs/particles/particles_view.h"

namespace cglab {

std::unique_ptr<Lab> make_particles_lab(const LabContext& context) {
  auto model = std::make_unique<ParticlesModel>(context);
  auto view = std::make_unique<ParticlesView>(*model);
  return std::make_unique<ModelViewLab>(std::move(model), std::move(view));
}

}  // namespace cglab
