// See raster_lab.h: the raster lab as a model and its view.
#include "labs/raster/raster_lab.h"

#include "labs/raster/raster_view.h"

namespace cglab {

std::unique_ptr<Lab> make_raster_lab(const LabContext& context) {
  return make_model_view_lab<RasterModel, RasterView>(context);
}

}  // namespace cglab
