// The decoupled adapter behind TrackingModels::make_adapter (kept apart so the factory's
// header does not pull in the feature tracker).
#include "adapt/decoupled_adapter.h"
#include "track/tracking_models.h"

namespace candide {

std::unique_ptr<Adapter> make_decoupled_adapter(TextureError& error, const TrackerSettings&) {
  return std::make_unique<DecoupledAdapter>(error, DecoupledSettings{});
}

}  // namespace candide
