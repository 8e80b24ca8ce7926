#pragma once
// What one track runs with once its models are ready (engine/README.md, "Tracking"), made in
// one place so that `candide track`, `candide eval` and the GUI's jobs judge a track alike:
// an Eq. 4 scorer (each frame's error, x̂ for Eq. 7, and the lost rule's test), a second
// error object for the adapter (its kind and Eq. 7 reference change frame by frame, which
// must not disturb the scorer), the adapter of the models' method, and the lost rule learnt
// from the accepted frames (track/accepted_frames.h).
#include <memory>
#include <optional>

#include "candide/core/frame_record.h"
#include "candide/track/accepted_frames.h"
#include "candide/track/lost_rule.h"
#include "candide/track/propagation.h"
#include "candide/track/tracking_models.h"

namespace candide {

// Trains `models` on the accepted frames when they hold no texture model yet (trained or
// loaded models are kept): with the start frame alone that is the template of a new
// sequence, the paper's starting point.
void train_if_untrained(TrackingModels& models, const AcceptedFrames& accepted);

class TrackingSetup {
 public:
  // `models` must hold the sequence's texture model (trained or loaded) and σ, and outlive
  // this; the adapter is models.settings.method's. accepted.gray[0] / accepted.b[0] is the
  // start frame and its fit; the lost threshold is learnt from every accepted frame.
  TrackingSetup(TrackingModels& models, const AcceptedFrames& accepted);
  // The same with the start frame as the only accepted frame.
  TrackingSetup(TrackingModels& models, const cv::Mat& start_gray, const Eigen::VectorXd& start_b);
  // The adapter and the context refer to the members: the object stays where it was made.
  TrackingSetup(const TrackingSetup&) = delete;
  TrackingSetup& operator=(const TrackingSetup&) = delete;

  // Fills the start frame's record with its fit and Eq. 4 error; its
  // status, source and evaluations are the caller's to set.
  void record_start(FrameRecord& first);

  // The context `propagate` runs in, reading frames from `source`.
  PropagationContext context(FrameSource& source) { return {source, *adapter, scorer, lost}; }

  // "Adapt this frame": `gray` (frame `frame`) adapted from `start_b`, the fit on
  // `start_gray`, exactly as propagate adapts each frame (adapt_frame); the record's status
  // is adapted. nullopt when cancelled.
  std::optional<FrameRecord> adapt_one(int frame, const cv::Mat& gray, const cv::Mat& start_gray,
                                       const Eigen::VectorXd& start_b, const CancelToken* cancel = nullptr);

  TextureError scorer;         // Eq. 4, the error written for every frame
  TextureError adapter_error;  // what the adapter minimises (Eq. 4 or Eq. 7)
  std::unique_ptr<Adapter> adapter;
  LostRule lost;

 private:
  cv::Mat start_gray_;
  Eigen::VectorXd start_b_;
};

}  // namespace candide
