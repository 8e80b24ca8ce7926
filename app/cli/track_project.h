#pragma once
// `candide track --project P.json`: the tracked fits as a GUI project (engine/README.md, "The
// project file"), saved atomically every N frames and at the end, so a crash loses at most N frames
// and the GUI can open what was tracked. An existing project for the same media is updated: its key
// frames (a person's fits) are kept and bound the track, its frames outside the tracked ones are
// kept, and the frames the track fits replace the rest.
#include <optional>
#include <string>
#include <vector>

#include "candide/io/frame_table.h"
#include "candide/io/project_file.h"
#include "candide/io/project_lock.h"
#include "candide/model/shape_basis.h"
#include "candide/track/tracking_models.h"

namespace candide::cli {

class TrackProject {
 public:
  // Reads `path` if it exists (InputError if it is broken or for other media or another
  // model); otherwise starts an empty project.
  TrackProject(std::string path, const std::string& media_path, int frame_count, const std::string& model_path,
               const TrackerSettings& settings, const std::string& trained_models_dir);

  // The existing project's key frames as records over `basis` (for the propagation to stop
  // at and to never overwrite).
  void seed_key_frames(std::vector<FrameRecord>& frames, const ShapeBasis& basis) const;

  // The existing project's key frame at f (a person's fit), or null.
  const ProjectFrame* key_frame(int f) const;
  const std::map<std::string, double>& existing_sigma() const { return project_.sigma; }
  // The project as it was read (its frames: what an earlier run saved, for resuming).
  const Project& existing() const { return project_; }

  // Records frame `r` as tracked (its fit replaces the old project's), then saves when
  // `save_every` frames were recorded since the last save. A key frame is recorded too
  // (the person's start fit of --init), unless it is one of the project's own key frames.
  void record(const FrameRecord& r, const ShapeBasis& basis);
  void save();  // atomic, keeping the previous version as PATH.bak

  int save_every = 100;
  const std::string& path() const { return path_; }
  int saves() const { return saves_; }

 private:
  std::string path_;
  ProjectLock lock_;                   // one writer per project, held from the read to the last save
  Project project_;                   // the header, and the frames the track did not touch
  std::vector<ProjectFrame> tracked_;  // in the order tracked
  std::vector<char> is_tracked_;       // by frame number
  int since_save_ = 0, saves_ = 0;
  bool sigma_set_ = false;
};

}  // namespace candide::cli
