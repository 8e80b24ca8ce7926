#pragma once
// The document the GUI edits: the media (behind a frame cache), the model and its free
// units, the per-frame fits, the undo history and where the project is saved. Only the UI
// thread touches it; a background job gets the records it needs (see BackgroundJob).
#include <Eigen/Core>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "gui/frame_cache.h"
#include "gui/undo_history.h"
#include "candide/core/frame_record.h"
#include "candide/io/project_file.h"
#include "candide/model/model.h"
#include "candide/model/shape_basis.h"
#include "candide/track/tracking_models.h"

namespace candide::gui {

class Session {
 public:
  // Opens media, or a project (which names its media). Throws InputError (one sentence).
  static std::unique_ptr<Session> open(const std::string& media_or_project, const std::string& model_path,
                                       size_t cache_bytes);

  // ---- what is open
  const Model& model() const { return *model_; }
  const ShapeBasis& basis() const { return *basis_; }
  const TrackerSettings& settings() const { return settings_; }
  // The adapter's method, error and settings are the project's (saved with it): a change marks
  // the session unsaved, as every other change does.
  void set_settings(const TrackerSettings& s);
  const std::string& media_path() const { return media_path_; }
  const std::string& model_path() const { return model_path_; }
  std::string project_path;  // where Ctrl+S writes
  FrameCache& cache() { return *cache_; }
  const FrameCache& cache() const { return *cache_; }
  int frame_count() const { return static_cast<int>(frames_.size()); }
  cv::Size frame_size() const { return frame_size_; }

  // ---- fits
  const std::vector<FrameRecord>& frames() const { return frames_; }
  std::vector<FrameRecord>& mutable_frames() { return frames_; }
  const FrameRecord& record(int f) const { return frames_[f]; }
  bool has_fit(int f) const { return f >= 0 && f < frame_count() && frames_[f].b.size() > 0; }
  // Frame f's projected vertices under the current σ (2×0 without a fit). Derived from the
  // fit on each call, not kept: a caller drawing every UI frame asks for the frames it draws.
  Eigen::Matrix2Xd vertices(int f) const;
  // A record for b.
  FrameRecord make_record(int f, const Eigen::VectorXd& b, FrameStatus status, RecordSource source,
                          double error = std::numeric_limits<double>::quiet_NaN()) const;
  // Replaces frame f's record and returns the change (for an undo step).
  FrameChange replace(int f, FrameRecord r);
  // The fit an edit of frame f starts from: its own, else the nearest fitted frame's, else
  // a frontal mean face in the middle of the image.
  Eigen::VectorXd starting_fit(int f) const;
  // Sets the project-wide shape units σ (one per model shape unit); every frame's vertices
  // follow, being derived from its fit.
  void set_sigma(const Eigen::VectorXd& sigma);

  int current = 0;
  UndoHistory history;
  std::map<int, std::set<int>> pins;  // per frame, vertices the person placed
  // The propagation range: N frames (range_frames), to the next key frame, or to the end.
  enum class Range { frames, next_key, end };
  Range range = Range::frames;
  int range_frames = 50;
  bool stop_on_lost = false;  // a propagation ends at a lost frame instead of re-detecting
  // The folder holding the texture model and AAM trained in this session (or reopened with
  // the project), absolute; empty when none. Kept beside the project by save_trained_models.
  std::string trained_models_dir;
  // The unsaved mark: set by every change, cleared only by save() (a session opened from a
  // file starts clean, and one replacing this session replaces its mark with it). Nothing
  // else clears it, so no order of prompts can drop unsaved work unnoticed.
  bool unsaved() const { return unsaved_; }
  void mark_unsaved() { unsaved_ = true; }
  std::string notice;                 // a warning from opening (e.g. the media changed)

  // ---- the project file
  // The project as it is to be written at `destination` (paths beside it are named relatively).
  Project to_project(const std::string& destination) const;
  void apply_project(const Project& p, const std::string& path);  // frames, σ, settings; throws on a model mismatch
  void save(const std::string& path);    // atomic; clears the unsaved mark
  static std::string autosave_path_for(const std::string& project_path);

 private:
  Session() = default;
  std::unique_ptr<Model> model_;
  std::unique_ptr<ShapeBasis> basis_;
  TrackerSettings settings_;
  std::string media_path_, model_path_;
  std::unique_ptr<FrameCache> cache_;
  cv::Size frame_size_;
  std::vector<FrameRecord> frames_;
  bool unsaved_ = false;
};

}  // namespace candide::gui
