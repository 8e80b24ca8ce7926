#pragma once
// A change of expression at set frames (`synth --truth-pose … --truth-au-schedule
// UNIT=V@A:B,…`, issue 27), in place of the motion profile's units, which wander over their
// whole ranges all the time: with a schedule every free unit holds its frame-0 value (the
// independent truth's: 0, the mouth closed, but --truth-au's) except over its spans, where it
// moves to V and back — a raised-cosine rise over the span's first quarter, V held, the same
// fall over its last quarter, frame-0's value again from frame B on. So "the jaw opens over
// 400–460" is exactly that, and every other frame shows the neutral face. The pose still
// follows the motion profile. The schedule is recorded in synth.json ("au_schedule").
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "candide/model/shape_basis.h"
#include "candide/synth/motion_profile.h"
#include "candide/synth/span_degradation.h"

namespace candide {

struct AuChange {
  std::string unit;  // a code or a name
  double value = 0;  // reached over the span's middle half
  FrameSpan span;
};

using AuSchedule = std::vector<AuChange>;

// "AUV11=0.7@400:460,AUV5=0.5@700:760" over a sequence of `frames` frames; InputError
// naming --truth-au-schedule for anything else.
AuSchedule parse_au_schedule(const std::string& text, int frames);

// The weight of a change on frame f of its span: 0 at the span's first and last frame, 1 over
// its middle half; 0 outside the span.
double au_change_weight(const FrameSpan& span, int f);

// Replaces the free units' paths in `trajectory` by the schedule (nothing when it is empty).
// Throws InputError naming --truth-au-schedule for a unit that is unknown or not free, a value
// outside its range, two spans of one unit that overlap, or a change steeper than the
// profile's step bound (`ranges.max_step`, the fast profile's 0.1 a frame).
void apply_au_schedule(const AuSchedule& schedule, const ShapeBasis& basis, const MotionRanges& ranges,
                       std::vector<Eigen::VectorXd>& trajectory);

nlohmann::json au_schedule_json(const AuSchedule& schedule);

}  // namespace candide
