#pragma once
// Where a track's texture model and AAM gradient come from (engine/README.md, "Tracking"):
// the paper's template, learnt on the accepted frames once the start is known (the default);
// a model folder written by `candide train` (`--model-dir`); models trained beforehand and
// shared (the GUI's "Train"); or a training set of frames at known fits (`candide eval`
// trains on the sequence's first frames at their true fits). The start (track/track_start.h)
// readies them before it refines a placement, and the track (track/video_track.h) runs with
// them, so every caller states which it wants rather than composing the steps again.
#include <memory>
#include <string>
#include <vector>

#include "candide/track/tracking_models.h"

namespace candide {

struct ModelSource {
  enum class Kind { accepted_frames, folder, trained, training_set };
  Kind kind = Kind::accepted_frames;
  std::string folder;                              // folder: TrackingModels::load
  std::shared_ptr<const TrackingModels> trained;   // trained: its texture model and gradient are copied
  std::vector<cv::Mat> gray;                       // training_set: grey frames …
  std::vector<Eigen::VectorXd> fits;               // … and their fits over the track's free units
  int max_gradient_frames = 40;                    // training_set: TrackingModels::train's

  static ModelSource from_folder(std::string dir);
  static ModelSource from_trained(std::shared_ptr<const TrackingModels> models);
  static ModelSource from_training_set(std::vector<cv::Mat> gray, std::vector<Eigen::VectorXd> fits,
                                       int max_gradient_frames = 40);
};

// Gives `models` the texture model and AAM gradient `source` names, trained under
// models.basis' σ as it is then (so the start sets σ first). accepted_frames leaves them
// as they are: the track trains its template on the accepted frames (train_if_untrained).
void ready_models(TrackingModels& models, const ModelSource& source);

}  // namespace candide
