#pragma once
// Propagation over a sequence (engine/README.md, "Tracking"): from a fitted frame, run an adapter on the next
// frames (or the previous ones), each starting from its neighbour's fit. It stops at the end
// of the range, at a frame the person fitted (never overwritten), when the track is lost,
// or when cancelled. Frames are decoded as they are needed, never all held.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "candide/adapt/adapter.h"
#include "candide/core/frame_record.h"
#include "candide/track/frame_source.h"
#include "candide/track/lost_rule.h"

namespace candide {

struct PropagationProgress {
  int done = 0, total = 0;  // frames adapted so far, frames in the range
  int frame = 0;            // the frame just finished
  double frames_per_second = 0;
};
using ProgressCallback = std::function<void(const PropagationProgress&)>;

struct PropagationSummary {
  int adapted = 0;
  int lost_frame = -1;  // the frame marked lost, or -1
  bool cancelled = false;
  int last_frame = -1;  // the last frame given a fit
  std::string stop_reason;
  double mean_ms = 0;
  double mean_evaluations = 0;
  int skipped = 0;  // frames inside the media that could not be read, marked lost (skip_unreadable)
};

// A further test of each adapted frame after the lost rule passed it (track/frame_checks.h:
// the runaway bound and the review check): it may fill in the record (its review distance)
// and returns why the frame is lost, or nothing. `vertices` are rec's projected vertices.
using FrameCheck = std::function<std::optional<std::string>(const cv::Mat& gray, FrameRecord& rec,
                                                             const Eigen::Matrix2Xd& vertices,
                                                             const FrameRecord& previous)>;

struct PropagationContext {
  FrameSource& source;
  Adapter& adapter;
  TextureError& scorer;  // Eq. 4 with the sequence's texture model: scores and x̂ per frame
  const LostRule& lost;
  const FrameCheck* check = nullptr;
  // A frame inside the media that cannot be read (a damaged image, one of another size) is
  // an error naming the file; with skip_unreadable it is marked lost instead, its source
  // saying why (FrameSource::read_problem_reason: unreadable or other_size), and the
  // track goes on to the next frame from the last fitted one.
  bool skip_unreadable = false;
};

// Marks `rec` (frame `f`) lost with no fit, `source` saying why.
void mark_lost_without_fit(FrameRecord& rec, int f, RecordSource source);

struct FrameAdaptation {
  bool cancelled = false;
  bool texture_ok = false;  // the fit samples a texture with contrast (LostRule::why_lost)
  Eigen::Matrix2Xd vertices;  // the fit's projected vertices (the record does not keep them)
};

// One frame as propagation adapts each, and as "adapt this frame" adapts one: `adapter` runs
// on `gray` from `start`, the fit on `previous_gray`, with `reconstruction` (x̂ there) as
// Eq. 7's reference; the fit is then scored with Eq. 4 by `scorer`, whatever the adapter
// minimised, and `reconstruction` becomes x̂ on this frame. Fills rec's frame, b, source,
// evaluations, ms and error (not its status); rec is untouched when
// cancelled.
FrameAdaptation adapt_frame(Adapter& adapter, TextureError& scorer, int frame, const cv::Mat& gray,
                            const cv::Mat& previous_gray, const Eigen::VectorXd& start, Eigen::VectorXf& reconstruction,
                            FrameRecord& rec, const CancelToken* cancel = nullptr);

// `frames` is indexed by frame number and must cover [min(from,to), max(from,to)];
// frames[from] must hold a fit. Goes from `from` toward `to` (inclusive), by +1 or −1.
PropagationSummary propagate(PropagationContext& ctx, std::vector<FrameRecord>& frames, int from, int to,
                             const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

}  // namespace candide
