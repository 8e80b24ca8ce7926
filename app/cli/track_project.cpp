#include "cli/track_project.h"

#include <algorithm>
#include <filesystem>

#include "candide/project/project_checks.h"
#include "candide/project/project_frames.h"
#include "candide/util/input_error.h"

namespace candide::cli {

namespace fs = std::filesystem;

TrackProject::TrackProject(std::string path, const std::string& media_path, int frame_count,
                           const std::string& model_path, const TrackerSettings& settings,
                           const std::string& trained_models_dir)
    : path_(std::move(path)), lock_(path_) {
  const std::string media = fs::absolute(media_path).lexically_normal().string();
  const std::string hash = media_content_hash(media_path);
  const std::string model_sha = sha256_of_file(model_path);
  std::error_code ec;
  if (fs::exists(path_, ec)) {
    project_ = load_project(path_);
    check_project_media(project_, path_, media_path, frame_count, hash);
    check_project_model(project_, path_, model_path);
  }
  project_.media_path = media;
  project_.media_frame_count = frame_count;
  project_.media_hash = hash;
  project_.model_path = fs::absolute(model_path).lexically_normal().string();
  project_.model_sha256 = model_sha;
  project_.adapter = project_adapter(settings);
  if (!trained_models_dir.empty()) project_.trained_models_dir = fs::absolute(trained_models_dir).lexically_normal().string();
  is_tracked_.assign(std::max(frame_count, 0), 0);
}

void TrackProject::seed_key_frames(std::vector<FrameRecord>& frames, const ShapeBasis& basis) const {
  for (const ProjectFrame& pf : project_.frames) {
    if (pf.status != FrameStatus::key || pf.frame >= static_cast<int>(frames.size())) continue;
    frames[pf.frame] = record_from_project_frame(pf, basis);
  }
}

const ProjectFrame* TrackProject::key_frame(int f) const {
  for (const ProjectFrame& pf : project_.frames)
    if (pf.frame == f && pf.status == FrameStatus::key) return &pf;
  return nullptr;
}

void TrackProject::record(const FrameRecord& r, const ShapeBasis& basis) {
  if (r.b.size() == 0 && r.status != FrameStatus::lost) return;  // a lost frame is kept, fit or none
  if (r.status == FrameStatus::key && key_frame(r.frame)) return;  // the project's own key frame stays as it was
  if (!sigma_set_) {
    // σ is the sequence's (paper Eq. 1's S σ, one per person): the track's start fit sets it
    // for the whole project.
    project_.sigma = project_sigma(basis);
    sigma_set_ = true;
  }
  ProjectFrame pf = project_frame_from_record(r, basis);
  const bool in_range = r.frame >= 0 && r.frame < static_cast<int>(is_tracked_.size());
  if (in_range && is_tracked_[r.frame]) {
    // Recorded once already: the newer record replaces it, so the project lists each frame
    // once whatever its caller does. It is one of the last recorded: searched from the back.
    for (auto it = tracked_.rbegin(); it != tracked_.rend(); ++it)
      if (it->frame == r.frame) {
        *it = std::move(pf);
        return;
      }
  }
  if (in_range) is_tracked_[r.frame] = 1;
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
