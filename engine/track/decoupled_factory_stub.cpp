// Until the decoupled adapter lands, asking for it is a clear error, not a link failure.
#include "track/tracking_models.h"

namespace candide {

std::unique_ptr<Adapter> make_decoupled_adapter(TextureError&, const TrackerSettings&) { return nullptr; }

}  // namespace candide
