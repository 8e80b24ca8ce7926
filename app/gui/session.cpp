#include "gui/session.h"

#include <algorithm>
#include <filesystem>

#include "gui/project_safekeeping.h"
#include "candide/geometry/record_vertices.h"
#include "candide/io/project_lock.h"
#include "candide/io/wfm_reader.h"
#include "candide/project/project_checks.h"
#include "candide/project/project_frames.h"
#include "candide/util/input_error.h"

namespace candide::gui {

namespace fs = std::filesystem;

std::unique_ptr<Session> Session::open(const std::string& media_or_project, const std::string& model_path,
                                       size_t cache_bytes) {
  std::unique_ptr<Session> s(new Session());
  std::optional<Project> project;
  std::string media = media_or_project;
  s->model_path_ = model_path;
  if (is_project_path(media_or_project)) {
    project = load_project(media_or_project);
    s->project_path = media_or_project;
    // Paths in a project may be relative to the project file, so it can move with its media.
    media = path_beside_project(media_or_project, project->media_path);
    s->model_path_ = project_model_path(media_or_project, *project, "", model_path);
  }
  s->model_ = std::make_unique<Model>(read_model_file(s->model_path_));
  s->media_path_ = fs::absolute(media).lexically_normal().string();
  s->cache_ = std::make_unique<FrameCache>(open_frame_source(s->media_path_), cache_bytes);
  const int n = s->cache_->frame_count();
  if (n <= 0) throw InputError("The length of '" + media + "' is unknown, so it cannot be annotated.");
  s->frame_size_ = s->cache_->frame_size();
  s->frames_.resize(n);
  for (int f = 0; f < n; ++f) s->frames_[f].frame = f;
  s->basis_ = std::make_unique<ShapeBasis>(*s->model_, s->settings_.free_units);
  if (project) s->apply_project(*project, media_or_project);
  return s;
}

FrameRecord Session::make_record(int f, const Eigen::VectorXd& b, FrameStatus status, RecordSource source,
                                 double error) const {
  FrameRecord r;
  r.frame = f;
  r.b = b;
  r.status = status;
  r.source = source;
  r.error = error;
  return r;
}

FrameChange Session::replace(int f, FrameRecord r) {
  FrameChange c{frames_[f], std::move(r)};
  c.after.frame = f;
  frames_[f] = c.after;
  unsaved_ = true;
  return c;
}

Eigen::VectorXd Session::starting_fit(int f) const {
  if (has_fit(f)) return frames_[f].b;
  for (int d = 1; d < frame_count(); ++d) {
    if (has_fit(f - d)) return frames_[f - d].b;
    if (has_fit(f + d)) return frames_[f + d].b;
  }
  Eigen::VectorXd b = Eigen::VectorXd::Zero(6 + basis_->free_count());
  Pose p;
  p.tx = frame_size_.width / 2.0;
  p.ty = frame_size_.height / 2.0;
  p.scale = frame_size_.height / 3.0;  // the mean face (about 1.2 units tall) fills ~40 % of the height
  set_pose(b, p);
  return b;
}


Eigen::Matrix2Xd Session::vertices(int f) const {
  if (!has_fit(f)) return Eigen::Matrix2Xd(2, 0);
  return record_vertices(frames_[f], *basis_);
}

void Session::set_sigma(const Eigen::VectorXd& sigma) {
  basis_->set_shape_parameters(sigma);
  unsaved_ = true;
}

void Session::set_settings(const TrackerSettings& s) {
  settings_ = s;
  unsaved_ = true;
}

Project Session::to_project(const std::string& destination) const {
  Project p;
  p.media_path = media_path_;
  p.media_frame_count = frame_count();
  p.media_hash = media_content_hash(media_path_);
  p.model_path = fs::absolute(model_path_).lexically_normal().string();
  p.model_sha256 = sha256_of_file(model_path_);
  p.sigma = project_sigma(*basis_);
  p.adapter = project_adapter(settings_);
  // Every frame with a fit, and every lost one without (a project keeps what a track decided).
  for (const auto& r : frames_)
    if (r.b.size() > 0 || r.status == FrameStatus::lost) p.frames.push_back(project_frame_from_record(r, *basis_));
  // Where the person was, so reopening puts them back (ProjectView).
  p.view.present = true;
  p.view.current_frame = current;
  p.view.range = range == Range::frames ? "frames" : range == Range::next_key ? "next_key" : "end";
  p.view.range_frames = range_frames;
  p.view.stop_on_lost = stop_on_lost;
  for (const auto& [f, vertices] : pins)
    if (!vertices.empty()) p.view.pins[f].assign(vertices.begin(), vertices.end());
  // Beside the project (the autosave sits in the same folder), so it is named relatively and
  // the folder can move with the project.
  if (!trained_models_dir.empty()) {
    const fs::path dir(trained_models_dir);
    const fs::path folder = fs::absolute(destination).parent_path();
    p.trained_models_dir = dir.parent_path() == folder ? dir.filename().string() : dir.string();
  }
  return p;
}

void Session::apply_project(const Project& p, const std::string& path) {
  check_project_model(p, path, model_path_);
  check_project_media(p, path, media_path_, frame_count(), media_content_hash(media_path_));
  apply_project_adapter(p.adapter, settings_);
  basis_ = std::make_unique<ShapeBasis>(*model_, settings_.free_units);
  basis_->set_shape_parameters(shape_parameters_of(p.sigma, *model_, path));
  for (auto& r : frames_) {
    const int f = r.frame;
    r = FrameRecord();
    r.frame = f;
  }
  for (const auto& pf : p.frames)
    if (pf.frame < frame_count()) frames_[pf.frame] = record_from_project_frame(pf, *basis_);
  pins.clear();
  if (p.view.present) {
    current = std::clamp(p.view.current_frame, 0, frame_count() - 1);
    range = p.view.range == "next_key" ? Range::next_key : p.view.range == "end" ? Range::end : Range::frames;
    range_frames = p.view.range_frames;
    stop_on_lost = p.view.stop_on_lost;
    const int vertex_count = model_->vertex_count();
    for (const auto& [f, vertices] : p.view.pins)
      for (int v : vertices)
        if (f < frame_count() && v < vertex_count && has_fit(f)) pins[f].insert(v);
  }
  trained_models_dir = trained_models_path(p, path);
  history = UndoHistory();
  unsaved_ = false;  // what the file holds; restore_autosave marks it again
}

void Session::save(const std::string& path) {
  const ProjectLock lock(path);  // refused, in one sentence, while a track is writing the project
  save_project_keeping_fuller_backup(path, to_project(path));
  project_path = path;
  unsaved_ = false;
}

std::string Session::autosave_path_for(const std::string& project_path) {
  fs::path p(project_path);
  return (p.parent_path() / (p.stem().string() + ".autosave.json")).string();
}

}  // namespace candide::gui
