// See raster_lab.h: the raster lab as a model and its view.
#include "labs/raster/raster_lab.h"

#include "labs/raster/raster_view.h"

namespace cglab {

std::unique_ptr<Lab> make_raster_lab(const LabContext& context) {
  auto model = std::make_unique<RasterModel>(context);
  auto view = std::make_unique<RasterView>(*model);
  return std::make_unique<ModelViewLab>(std::move(model), std::move(view));
}

}  // namespace cglab
