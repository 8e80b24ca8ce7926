#pragma once
// Our tool in the simulated annotation loop (eval/annotation_run.h), run through the engine calls
// the GUI makes, not a copy of them:
//   the start   as a user starts without a trained model: `candide track --detect` over the
//               whole sequence (track/video_track.h with the detect_landmarks start: dlib's 68
//               points fit the pose, AUs and σ; the checked track, re-detection after lost
//               frames, the review check every 25 frames);
//   review      the GUI's "Next frame to review" (R, track/review_queue.h) pressed until it shows
//               a frame not looked at yet; else a lost frame without a fit (the frame list sorted
//               by status shows them first, the timeline in red), in frame order; else the frame
//               list sorted by error read down from its worst ("Jump to worst frame": the largest
//               error relative to the lost threshold);
//   a correction the frame's fit becomes the truth's, a key frame, as a person's drags with the
//               shape units unlocked leave it: σ becomes the truth's at the first correction
//               (there is no other key frame yet for the GUI to re-fit: a frame within the target
//               is left as it is, not marked key); then the GUI's two runs — forward to the frame
//               before the next key frame, back to the frame after the previous one
//               (frame_before_next_key) — each the GUI's propagation request over the fits
//               already there, every frame keeping the better fit (track/propagation_over_fits.h).
// Frame errors are measured with the σ the session holds, as the GUI draws every frame.
#include <string>
#include <vector>

#include "candide/eval/annotation_run.h"
#include "candide/eval/ground_truth_sequence.h"
#include "candide/model/shape_basis.h"
#include "candide/track/checked_track.h"
#include "candide/track/frame_source.h"
#include "candide/track/tracking_models.h"

namespace candide {

struct CandideAnnotationSettings {
  TrackerSettings tracker;       // its free units are replaced by the truth's
  int shape_frames = 1;          // the start's σ from this many frames (track --shape-frames)
};

// The start and the first propagation: the same for every pick, so made once.
struct FirstTrack {
  std::vector<FrameRecord> frames;  // one per frame
  Eigen::VectorXd sigma;            // the start's σ
  RecordSource detector = RecordSource::none;
  double cpu_seconds = 0;
  long frames_tracked = 0;
};

// Throws InputError when the detector finds no face on frame 0.
FirstTrack first_track(const Model& model, const GroundTruthSequence& sequence, const CandideAnnotationSettings& settings,
                       FrameSource& source);

class CandideTool final : public AnnotationTool {
 public:
  CandideTool(const Model& model, const GroundTruthSequence& sequence, const AnnotationTruth& truth,
              const CandideAnnotationSettings& settings, FrameSource& source, const FirstTrack& first);
  std::vector<double> errors() const override;
  int review_pick(int current, const std::vector<bool>& skip) const override;
  void correct(int f) override;
  long frames_tracked() const override { return tracked_; }

  const std::vector<FrameRecord>& frames() const { return frames_; }
  const ShapeBasis& basis() const { return basis_; }

 private:
  void propagate_to_next_key(int from, int step);

  const Model& model_;
  const GroundTruthSequence& sequence_;
  const AnnotationTruth& truth_;
  CandideAnnotationSettings settings_;
  FrameSource& source_;
  ShapeBasis basis_;
  std::vector<FrameRecord> frames_;
  long tracked_ = 0;
};

}  // namespace candide
