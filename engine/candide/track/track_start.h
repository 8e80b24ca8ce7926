#pragma once
// The start of a track, and of `candide fit` (engine/README.md, "The start"): the one place a
// frame's first fit is made, whichever way it is asked for. `candide fit`, `candide track`,
// `candide eval --start` and the GUI's Auto-fit all call make_track_start, so the same frame
// and the same choice give the same fit and σ everywhere.
//   given_fit         a fit as it is given: --init FIT.json, a person's key frame of the project
//                     at the start frame, eval's truth, a resumed run's saved start, the fit a
//                     GUI propagation starts from. Kept, under its own σ (its su).
//   landmark_files    --init-landmarks: the file's points fitted (fit/landmark_start.h), σ
//                     fitted from the basis' σ (ShapeMode::fit) or kept (fixed).
//   detect_landmarks  --detect: dlib's 68 points fitted (adapt/detected_start.h), σ from the
//                     mean shape — from the start frame alone or, with shape_frames > 1, from
//                     the points of that many frames over the first seconds
//                     (track/video_shape_start.h) — or, with ShapeMode::fixed, the basis' σ
//                     kept. OpenCV's Haar box runs instead, with a notice, when dlib's model
//                     file is missing.
//   detect_haar       --detect --detector haar: the mean shape (fixed: the basis' σ) in the box.
// A placement (a landmark fit, a detection) is then refined with the texture model when the
// ModelSource gives a trained one (track/refined_start.h); a given fit is kept.
#include <Eigen/Core>
#include <limits>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "candide/adapt/adapter.h"
#include "candide/core/frame_record.h"
#include "candide/fit/landmark_start.h"
#include "candide/geometry/fit.h"
#include "candide/track/frame_source.h"
#include "candide/track/model_source.h"
#include "candide/track/video_shape_start.h"
#include "candide/util/input_error.h"

namespace candide {

enum class StartChoice { given_fit, landmark_files, detect_landmarks, detect_haar };
const char* to_string(StartChoice c);

struct StartRequest {
  StartChoice choice = StartChoice::detect_landmarks;
  Fit fit;                                     // given_fit: the fit, its su the σ it goes with
  RecordSource source = RecordSource::person;  // given_fit: whose it is (person; eval: truth, …)
  std::vector<std::string> landmark_files;     // landmark_files: one per frame, the start frame's first
  ShapeMode shape = ShapeMode::fit;            // landmark_files, detect_*: fit σ, or keep the basis' σ
  int shape_frames = kShapeFrames;             // detect_landmarks fitting σ: the frames σ comes from
  bool backward = false;                       // … taken before the start frame (a backward track)
  bool refine_given = false;                   // refine a given fit too (`candide fit --init`)
  bool review = true;                          // measure the start's review distance (track/review_check.h)
};

struct TrackStart {
  Eigen::VectorXd b;                        // over the models' basis, whose σ is the start's
  RecordSource source = RecordSource::none; // person/truth (given), landmarks, dlib68 or haar
  FrameStatus status = FrameStatus::adapted;  // key for a given fit (a person's or the truth)
  double review = std::numeric_limits<double>::quiet_NaN();  // NaN: not measured
  Eigen::VectorXd placed;                   // the start as its path placed it, before any refinement
  bool refined = false;
  AdaptResult refinement;                   // when refined: the search's error, evaluations, ms
  Eigen::Matrix2Xd ibug68;                  // the landmark detector's points on the frame, else empty
  cv::Rect box;                             // a detection's face box
  std::vector<int> shape_frames;            // the frames σ was fitted to (detect_landmarks)
  std::string notice;                       // why the Haar box ran instead of the landmarks
  std::vector<std::string> warnings;        // a landmark σ unit that ended at its bound
};

// A detection that found no face on the start frame; `why` says what the detector saw.
class NoFaceFound : public InputError {
 public:
  NoFaceFound(int frame, std::string why);
  int frame;
  std::string why;
};

// The start on frame `frame` (BGR `bgr`). `models` holds the free units and the prior σ
// (the project's, else 0) on entry, and the start's σ and the texture model `trained` names
// on return. `source` is the media, read only for shape_frames > 1 (may be null: then σ comes
// from the start frame). Throws NoFaceFound, and InputError for landmark files that give no
// face.
TrackStart make_track_start(const StartRequest& request, const cv::Mat& bgr, int frame, TrackingModels& models,
                            const ModelSource& trained, FrameSource* source = nullptr);

}  // namespace candide
