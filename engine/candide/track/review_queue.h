#pragma once
// The frames a tool offers a person to look at next, from the track's own signals (no truth):
// the GUI's "Next frame to review" (R) and "Jump to worst frame", and what `candide eval
// --annotate --pick review` picks, through these same two calls.
#include <optional>
#include <vector>

#include "candide/core/frame_record.h"

namespace candide {

// The first frame after `current` (wrapping round) that is flagged for review
// (track/review_check.h: its review distance above kReviewFlag); nothing when none is.
std::optional<int> next_flagged_frame(const std::vector<FrameRecord>& frames, int current);

// The non-key frame with the largest error relative to its run's lost threshold (1 = lost),
// which compares across runs; when no frame has a lost threshold (an older project), the
// largest raw Eq. 4 error. Frames f with (*skip)[f] are passed over (the frame list sorted by
// error, read down past the frames already looked at). -1 when no frame is scored.
int worst_scored_frame(const std::vector<FrameRecord>& frames, const std::vector<bool>* skip = nullptr);

}  // namespace candide
