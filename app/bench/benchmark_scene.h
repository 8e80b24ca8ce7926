#pragma once
// The real scene the timings are taken on (`candide bench` and tests/bench share it): the
// real Candide-3 model, consecutive frames of a real video (franck.mp4 by default), a fit of
// each obtained the way `candide track --detect` gets one (a detection on the first frame,
// then the exhaustive search with Eq. 7 against that frame's template), and the texture
// model (PCA) and AAM gradient trained on those frames and fits, as `candide train` would.
// Timing on this rather than on a synthetic frame puts real image content and a real
// number of search steps under the clock.
#include <memory>
#include <string>
#include <vector>

#include "candide/track/tracking_models.h"

namespace candide {

struct BenchmarkSceneSettings {
  std::string model_path;  // the .wfm file
  std::string media_path;  // a video or image folder with a detectable face in `first_frame`
  int first_frame = 0;
  int frames = 25;         // consecutive frames read and fitted (≥ 2)
};

class BenchmarkScene {
 public:
  // Throws InputError when the media cannot be read, is too short or has no face to detect.
  explicit BenchmarkScene(const BenchmarkSceneSettings& settings);
  BenchmarkScene(const BenchmarkScene&) = delete;
  BenchmarkScene& operator=(const BenchmarkScene&) = delete;

  const BenchmarkSceneSettings settings;
  const Model model;
  TrackingModels models;               // basis, normalised image, PCA texture model, AAM gradient
  std::vector<cv::Mat> gray;           // the frames, 8-bit grey
  std::vector<Eigen::VectorXd> fits;   // b of each frame

  // The frame the single-warp and single-evaluation timings use (the middle one), its fit
  // and the fit's projected vertices.
  int probe() const { return static_cast<int>(gray.size()) / 2; }
  const cv::Mat& probe_frame() const { return gray[probe()]; }
  const Eigen::VectorXd& probe_fit() const { return fits[probe()]; }
  Eigen::Matrix2Xd probe_points() const;
};

}  // namespace candide
