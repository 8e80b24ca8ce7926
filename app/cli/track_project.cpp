#include "cli/track_project.h"

#include <algorithm>
#include <filesystem>

#include "geometry/fit.h"
#include "util/input_error.h"

namespace candide::cli {

namespace fs = std::filesystem;

TrackProject::TrackProject(std::string path, const std::string& media_path, int frame_count,
                           const std::string& model_path, const TrackerSettings& settings,
                           const std::string& trained_models_dir)
    : path_(std::move(path)) {
  const std::string media = fs::absolute(media_path).lexically_normal().string();
  const std::string hash = media_content_hash(media_path);
  const std::string model_sha = sha256_of_file(model_path);
  std::error_code ec;
  if (fs::exists(path_, ec)) {
    project_ = load_project(path_);
    if (!project_.media_hash.empty() && project_.media_hash != hash)
      throw InputError("The project '" + path_ + "' belongs to other media ('" + project_.media_path + "'), not to '" +
                       media_path + "'.");
    if (project_.media_frame_count != frame_count)
      throw InputError("The project '" + path_ + "' expects " + std::to_string(project_.media_frame_count) +
                       " frames, but '" + media_path + "' has " + std::to_string(frame_count) + ".");
    if (!project_.model_sha256.empty() && project_.model_sha256 != model_sha)
      throw InputError("The project '" + path_ + "' was made with a different model file than '" + model_path + "'.");
  }
  project_.media_path = media;
  project_.media_frame_count = frame_count;
  project_.media_hash = hash;
  project_.model_path = fs::absolute(model_path).lexically_normal().string();
  project_.model_sha256 = model_sha;
  project_.adapter.method = settings.method;
  project_.adapter.error = to_string(settings.error);
  project_.adapter.free_units = settings.free_units;
  if (!trained_models_dir.empty()) project_.trained_models_dir = fs::absolute(trained_models_dir).lexically_normal().string();
  is_tracked_.assign(std::max(frame_count, 0), 0);
}

void TrackProject::seed_key_frames(std::vector<FrameRecord>& frames, const ShapeBasis& basis) const {
  for (const ProjectFrame& pf : project_.frames) {
    if (pf.status != FrameStatus::key || pf.frame >= static_cast<int>(frames.size())) continue;
    FrameRecord& r = frames[pf.frame];
    r.frame = pf.frame;
    r.status = FrameStatus::key;
    r.source = pf.source;
    r.error = pf.error;
    r.b = fit_to_parameters(pf.fit, basis);
    r.landmarks = project_parameters(r.b, basis);
  }
}

const ProjectFrame* TrackProject::key_frame(int f) const {
  for (const ProjectFrame& pf : project_.frames)
    if (pf.frame == f && pf.status == FrameStatus::key) return &pf;
  return nullptr;
}

void TrackProject::record(const FrameRecord& r, const ShapeBasis& basis) {
  if (r.b.size() == 0 || r.status == FrameStatus::key) return;  // a person's fit stays as it was
  if (!sigma_set_) {
    // σ is the sequence's (DESIGN §5): the track's start fit sets it for the whole project.
    project_.sigma.clear();
    const Eigen::VectorXd& sigma = basis.shape_parameters();
    for (int j = 0; j < sigma.size(); ++j)
      if (sigma[j] != 0) project_.sigma[basis.model().shape_units[j].name] = sigma[j];
    sigma_set_ = true;
  }
  ProjectFrame pf;
  pf.frame = r.frame;
  pf.status = r.status;
  pf.source = r.source;
  pf.error = r.error;
  pf.review = r.review;
  pf.fit = parameters_to_fit(r.b, basis);
  pf.fit.su.clear();  // project-wide
  if (r.frame >= 0 && r.frame < static_cast<int>(is_tracked_.size())) is_tracked_[r.frame] = 1;
  tracked_.push_back(std::move(pf));
  if (save_every > 0 && ++since_save_ >= save_every) save();
}

void TrackProject::save() {
  Project p = project_;
  p.frames.clear();
  p.frames.reserve(project_.frames.size() + tracked_.size());
  for (const ProjectFrame& pf : project_.frames)
    if (pf.frame >= static_cast<int>(is_tracked_.size()) || !is_tracked_[pf.frame]) p.frames.push_back(pf);
  p.frames.insert(p.frames.end(), tracked_.begin(), tracked_.end());
  std::sort(p.frames.begin(), p.frames.end(), [](const auto& a, const auto& b) { return a.frame < b.frame; });
  save_project(path_, p);
  since_save_ = 0;
  ++saves_;
}

}  // namespace candide::cli
