#pragma once
// When two runs fit the same frame — a forward run from one key frame and a backward run
// from the next, or a run repeated with another adapter — which fit the frame keeps. Each
// fit's error relative to its own run's lost threshold (core/frame_record.h,
// relative_error) is what compares across runs, whose texture models and so raw Eq. 4
// scales differ; the lower one wins. A lost fit never replaces a tracked one, and a fit
// without a relative error (an old project's, a frame never scored) is replaced as before.
#include "candide/core/frame_record.h"

namespace candide {

// True when `existing` should stay rather than be replaced by `incoming`, a new run's fit
// of the same frame. Only tracked fits (adapted, propagated, redetected) are weighed
// against each other; any other existing status (none, lost, key) gives false, since key
// frames are never run over and the rest hold nothing worth keeping.
bool keeps_existing_fit(const FrameRecord& existing, const FrameRecord& incoming);

}  // namespace candide
