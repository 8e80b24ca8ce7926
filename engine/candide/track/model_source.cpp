#include "candide/track/model_source.h"

namespace candide {

ModelSource ModelSource::from_folder(std::string dir) {
  ModelSource s;
  s.kind = Kind::folder;
  s.folder = std::move(dir);
  return s;
}

ModelSource ModelSource::from_trained(std::shared_ptr<const TrackingModels> models) {
  ModelSource s;
  s.kind = Kind::trained;
  s.trained = std::move(models);
  return s;
}

ModelSource ModelSource::from_training_set(std::vector<cv::Mat> gray, std::vector<Eigen::VectorXd> fits,
                                           int max_gradient_frames) {
  ModelSource s;
  s.kind = Kind::training_set;
  s.gray = std::move(gray);
  s.fits = std::move(fits);
  s.max_gradient_frames = max_gradient_frames;
  return s;
}

void ready_models(TrackingModels& models, const ModelSource& source) {
  switch (source.kind) {
    case ModelSource::Kind::accepted_frames: return;
    case ModelSource::Kind::folder: return models.load(source.folder);
    case ModelSource::Kind::trained:
      if (!source.trained) return;  // nothing trained yet: as accepted_frames
      models.texture = source.trained->texture;
      models.gradient = source.trained->gradient;
      return;
    case ModelSource::Kind::training_set: return models.train(source.gray, source.fits, source.max_gradient_frames);
  }
}

}  // namespace candide
