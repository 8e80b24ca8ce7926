#include "bench/benchmark_scene.h"

#include "candide/adapt/face_detector.h"
#include "candide/geometry/fit.h"
#include "candide/io/wfm_reader.h"
#include "candide/track/frame_source.h"
#include "candide/texture/gray_image.h"
#include "candide/track/propagation.h"
#include "candide/util/input_error.h"

namespace candide {

BenchmarkScene::BenchmarkScene(const BenchmarkSceneSettings& s)
    : settings(s), model(read_model_file(s.model_path)), models(model, TrackerSettings{}) {
  if (s.frames < 2) throw InputError("A benchmark scene needs at least 2 frames.");
  auto source = open_frame_source(s.media_path);
  cv::Mat bgr, first_bgr;
  for (int f = s.first_frame; f < s.first_frame + s.frames; ++f) {
    if (!source->read(f, bgr))
      throw InputError("Frame " + std::to_string(f) + " of '" + s.media_path + "' cannot be decoded (the scene needs " +
                       std::to_string(s.frames) + " frames from " + std::to_string(s.first_frame) + ").");
    if (gray.empty()) first_bgr = bgr.clone();
    gray.push_back(to_gray(bgr));
  }
  // The first fit as `candide track --detect --detector haar` places it (the mean shape in the box).
  const auto face = detect_face(first_bgr);
  if (!face)
    throw InputError("No face was found in frame " + std::to_string(s.first_frame) + " of '" + s.media_path + "'.");
  const Fit fit = initial_fit_from_detection(model, *face);
  models.basis.set_shape_parameters(shape_parameters_of(fit, model));
  fits.push_back(fit_to_parameters(fit, models.basis));
  // Track on from the first frame's template (the paper's start of a sequence) with the
  // default adapter, each frame from the one before.
  models.train({gray[0]}, {fits[0]});
  {
    TextureError error(models.basis, models.image, models.texture);
    ExhaustiveSearch search(error, models.settings.exhaustive);
    for (size_t t = 1; t < gray.size(); ++t) {
      AdaptInput in;
      in.gray = &gray[t];
      in.previous_gray = &gray[t - 1];
      in.start = fits[t - 1];
      fits.push_back(search.adapt(in).b);
    }
  }
  // The models a trained sequence runs with: PCA over the fitted frames, AAM gradient there.
  models.train(gray, fits);
}

Eigen::Matrix2Xd BenchmarkScene::probe_points() const { return project_parameters(probe_fit(), models.basis); }

}  // namespace candide
