// The decoupled adapter behind TrackingModels::make_adapter.
#include "candide/adapt/decoupled_adapter.h"
#include "candide/track/tracking_models.h"

namespace candide {

std::unique_ptr<Adapter> make_decoupled_adapter(TextureError& error, const TrackerSettings& settings) {
  return std::make_unique<DecoupledAdapter>(error, settings.decoupled);
}

}  // namespace candide
