#pragma once
// One `candide track` run on one media file: the options made into one request of the engine's
// track call (track/video_track.h: the start, the propagation, the checks, a resume), and its
// records written as the per-frame CSV, the .pts files and the project.
// The batch form runs several of these at once, one per file, each writing its own outputs.
#include <string>

#include "cli/cli_support.h"
#include "candide/track/video_shape_start.h"
#include "candide/track/video_track.h"
#include "candide/util/cancel.h"

namespace candide::cli {

// What every file of a run shares.
struct TrackSettings {
  std::string frames = "0:";
  bool backward = false;
  InitialFitOptions init;
  TrackerOptions tracker;
  int save_every = 100;  // frames between project saves
  // Resume (batch/resume_point.h): a finished video is skipped, a part-saved project goes on from
  // its last save. Set by --list and --resume.
  bool resume = false;
  bool stop_on_lost = false;  // true: a lost frame ends the track (no re-detection)
  // true: a frame inside the media that cannot be read is lost, with its reason as the
  // source, and the track goes on (PropagationContext::skip_unreadable); false: an error.
  bool skip_unreadable = false;
  int review_every = 25;      // the review check's period in frames (0: off)
  // --detect with the landmark detector: σ from the 68 points of this many frames spread over
  // the first seconds (track/video_shape_start.h); 1: from the start frame alone.
  int shape_frames = kShapeFrames;
  double review_flag = 0.08;  // review distance above which a frame is flagged
};

// Where one file's outputs go (empty: not written).
struct TrackJob {
  std::string media, csv, project, pts_dir;
};

// The engine's report of the track (track/video_track.h) and what the command adds.
struct TrackJobReport {
  candide::TrackReport track;
  std::string adapter;    // the adapter and its error, as printed
  int range = 0;          // frames in --frames
  int project_saves = 0;
  bool skipped = false;   // resume: the earlier run had finished, nothing was done
  int resumed_from = -1;  // resume: the saved frame the track went on from, or -1
};

// Throws InputError (one sentence) for bad input. `show_progress` draws the progress bar;
// `cancel` stops the propagation, after which what was tracked is still written.
TrackJobReport run_track_job(const TrackJob& job, const TrackSettings& settings, bool show_progress,
                             const CancelToken* cancel);

}  // namespace candide::cli
