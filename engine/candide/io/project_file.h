#pragma once
// The project file (engine/README.md, "The project file"): everything needed to reopen an
// annotation session — the media (path, frame count, content hash), the model (path, sha256), σ,
// the adapter settings, and per frame a track or a person decided its fit, status, source and error. Saved atomically
// with a backup, so a crash mid-save never loses the previous version; loading checks every field
// and says in one sentence what is wrong.
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "candide/geometry/fit.h"
#include "candide/core/adapter_names.h"
#include "candide/core/frame_record.h"

namespace candide {

struct ProjectFrame {
  int frame = 0;
  FrameStatus status = FrameStatus::none;
  RecordSource source = RecordSource::none;
  double error = std::numeric_limits<double>::quiet_NaN();  // NaN: not scored
  // The review check's distance (FrameRecord::review); NaN: not checked.
  double review = std::numeric_limits<double>::quiet_NaN();
  // FrameRecord::lost_threshold; NaN: not scored by a run.
  double lost_threshold = std::numeric_limits<double>::quiet_NaN();
  Fit fit;             // pose and AUs; the shape units are project-wide (Project::sigma)
  // false: a lost frame the track gave no fit (re-detection found no face there, or the image
  // could not be read), kept so the project holds every frame the track decided; `fit` is
  // then empty, written as null.
  bool has_fit = true;
};

// Every setting a track ran with, so that reopening the project runs the same thing.
struct ProjectAdapter {
  Method method = Method::exhaustive;
  std::string error = "previous";     // pca (Eq. 4) | previous (Eq. 7)
  std::string search = "default";     // the exhaustive search: default | paper (track's --search)
  std::vector<std::string> free_units;  // empty: the paper's six
  // The decoupled adapter's (paper §5.2) settings: track's --features, --ransac-iterations,
  // --ransac-threshold and --no-texture-term. A project without them gets these defaults.
  int features = 100;
  int ransac_iterations = 200;
  double ransac_threshold_px = 2.0;
  bool texture_term = true;
};

// Where the GUI left the person, so reopening a project puts them back: the current frame,
// the propagation range and the vertices they pinned. Written only by the GUI ("session").
struct ProjectView {
  bool present = false;
  int current_frame = 0;
  std::string range = "frames";  // frames (range_frames of them) | next_key | end
  int range_frames = 50;
  bool stop_on_lost = false;  // "Stop at a lost frame" rather than re-detect and resume
  std::map<int, std::vector<int>> pins;  // frame → vertices the person placed
};

struct Project {
  static constexpr int kFormatVersion = 1;
  std::string media_path;
  int media_frame_count = 0;
  std::string media_hash;  // media_content_hash() when saved
  std::string model_path;
  std::string model_sha256;
  std::map<std::string, double> sigma;  // shape unit name → value
  ProjectAdapter adapter;
  std::vector<ProjectFrame> frames;  // frames with a fit, and lost ones without, in increasing frame order
  // Texture model + AAM folder, empty when not trained; a relative path is relative to the
  // project's own folder (the GUI keeps its trained models beside the project).
  std::string trained_models_dir;
  ProjectView view;
};

// trained_models_dir as a path to open: a relative one taken from the project's folder.
std::string trained_models_path(const Project& project, const std::string& project_path);

std::string project_to_json_text(const Project& project);
// `where` names the source in messages. Throws InputError (one sentence) for anything
// malformed: wrong version, missing field, frame out of range or repeated, unknown status.
Project project_from_json_text(const std::string& text, const std::string& where);

// Atomic, keeping the previous version as PATH.bak.
void save_project(const std::string& path, const Project& project);
Project load_project(const std::string& path);

// True when `path` looks like a project rather than media (ends in .json).
bool is_project_path(const std::string& path);

// Hex SHA-256 of bytes / of a whole file (InputError naming it when unreadable).
std::string sha256_hex(const std::string& bytes);
std::string sha256_of_file(const std::string& path);
// A fast identity for media that can be gigabytes: SHA-256 of the first MiB plus the size
// ("sha256-1mib:<hex>:<bytes>"); for an image folder, of its sorted names and sizes.
std::string media_content_hash(const std::string& path);

}  // namespace candide
