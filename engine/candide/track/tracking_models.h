#pragma once
// Everything a sequence is tracked with: the free units (ShapeBasis), the normalised image,
// the texture model and the AAM gradient, plus the adapter settings; trained from accepted
// frames, saved to and loaded from a model folder.
#include <memory>
#include <string>
#include <vector>

#include "candide/adapt/decoupled_adapter.h"
#include "candide/adapt/directed_search.h"
#include "candide/adapt/exhaustive_search.h"
#include "candide/core/adapter_names.h"

namespace candide {

struct TrackerSettings {
  Method method = Method::exhaustive;
  ErrorKind error = ErrorKind::previous;
  ExhaustiveSettings exhaustive;
  DirectedSettings directed;
  DecoupledSettings decoupled;
  std::vector<std::string> free_units = default_animation_units();
  TextureSettings texture;
  double variance_fraction = 0.95;  // texture modes kept when training
};

class TrackingModels {
 public:
  TrackingModels(const Model& model, const TrackerSettings& settings);

  ShapeBasis basis;
  NormalizedImage image;
  TextureModel texture;
  GradientMatrix gradient;
  TrackerSettings settings;

  // Trains the texture model (PCA; the mean alone for one frame) and the AAM gradient from
  // correct fits on grey frames. The gradient uses at most `max_gradient_frames`, evenly
  // spread, since its cost grows with 2·dim·3 warps per frame.
  void train(const std::vector<cv::Mat>& gray_frames, const std::vector<Eigen::VectorXd>& fits,
             int max_gradient_frames = 40);

  // Folder layout: texture.bin, aam.bin, models.json (free units, sizes, what was trained).
  void save(const std::string& dir) const;
  void load(const std::string& dir);

  bool trained() const { return texture.size() > 0; }

  // A new adapter of settings.method working on `error` (which must outlive it).
  std::unique_ptr<Adapter> make_adapter(TextureError& error) const;
};

}  // namespace candide
