#pragma once
// A restart of a lost track: the frame's detection (adapt/detected_start.h) with the
// sequence's σ kept, refined by the exhaustive search with Eq. 4 against the sequence's
// texture model, and accepted only when the lost rule (and the runaway check) pass the result
// — so a detection on a frame without a face, or on the wrong face, never becomes a fit.
#include <optional>
#include <string>

#include "candide/adapt/detected_start.h"
#include "candide/io/frame_table.h"
#include "candide/track/lost_rule.h"
#include "candide/track/tracking_models.h"

namespace candide {

class Redetector {
 public:
  // `models` and `lost` must outlive this. `choice` must be resolved (landmarks | haar).
  Redetector(TrackingModels& models, const LostRule& lost, DetectorChoice choice);

  // The accepted restart on frame `f` (BGR or grey), status redetected, or nothing with `why`.
  std::optional<FrameRecord> attempt(const cv::Mat& frame, int f, std::string* why);

 private:
  TrackingModels& models_;
  const LostRule& lost_;
  DetectorChoice choice_;
  TextureError scorer_;
};

}  // namespace candide
