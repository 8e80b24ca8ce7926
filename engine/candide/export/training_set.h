#pragma once
// A project's fitted frames as a training set another tool reads as it is: the one export
// path of `candide export` and the GUI's Export dialog. Formats:
//   csv       fits.csv and its σ sidecar fits.shape.json (io/shape_sidecar.h);
//   pts, ljson one iBUG .pts or menpo LJSON v3 file a frame, of the chosen point set
//             (export/point_set.h), each frame's image beside it under the same stem
//             (frame_000012.png + frame_000012.pts, the video's frame 12 counted from 0, as
//             menpo.io.import_images pairs them), and once for the set points.csv (which
//             Candide vertex each point is) and triangles.txt (the set's triangles);
//   textures  textures/ holding each frame's normalised texture (paper §2.2) as PNG and
//             nothing else, fits/ the fit JSON of each, mask.png beside them.
// index.csv lists what was written. The set is written whole beside the output folder and
// moved into place only when complete (io/staged_output): an export that fails or is
// cancelled part-way leaves the previous set as it was.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "candide/export/frame_choice.h"
#include "candide/export/point_set.h"
#include "candide/io/project_file.h"
#include "candide/io/staged_output.h"
#include "candide/model/model.h"
#include "candide/util/cancel.h"

namespace candide {

enum class ExportFormat { csv, pts, ljson, textures };
// "csv" | "pts" | "ljson" | "textures"; other text is one InputError sentence naming --format.
ExportFormat export_format_from_string(const std::string& text);
const char* to_string(ExportFormat format);

struct ExportSettings {
  ExportFormat format = ExportFormat::pts;
  PointSetKind points = PointSetKind::meshed;
  bool images = true;    // pts, ljson: each frame's image beside its landmark file
  int jpeg_quality = 0;  // 0: lossless PNG; 1…100: JPEG of that quality
  FrameChoice choice;
};

// One project as the export reads it: loaded from its file (the command line) or the GUI's
// open session. `media` is read for images and textures only.
struct ExportSource {
  std::string project_path;  // names the project in messages and places its relative paths
  const Project* project = nullptr;
  const Model* model = nullptr;
  std::string model_path;  // an input the output must not be
  std::string media;
};

struct ExportProgress {
  std::function<void(int done, int total)> report;  // after each frame; called on the exporting thread
  const CancelToken* cancel = nullptr;              // checked before each frame
};

class TrainingSetExport {
 public:
  // `output`: the folder the set goes to, checked now against `inputs` (the files the export
  // reads) and again before anything moves; `several`: a set of several videos, each in
  // output/STEM/, with one index.csv whose rows start with the video's stem. Throws InputError
  // for an output that is an input, a file, or cannot be made.
  TrainingSetExport(const std::string& output, const ExportSettings& settings, bool several, std::vector<std::string> inputs);
  ~TrainingSetExport();

  // Exports one project's chosen frames (into STEM/ of a set of several; `stem` is unused
  // otherwise). Returns the frames written, 0 (and nothing written) when none is chosen.
  // Throws InputError when the output is one of this project's inputs, or the media is not
  // the project's. When progress.cancel is requested the rest is skipped and cancelled() is
  // true; the set is then not to be committed.
  size_t add(const ExportSource& source, const std::string& stem, const ExportProgress& progress = {});
  bool cancelled() const { return cancelled_; }

  // Writes index.csv and the set's own files, and moves the set into place.
  void commit();

 private:
  struct Target;
  void export_landmarks(const ExportSource& source, const std::vector<const ProjectFrame*>& chosen, const Target& target,
                        const ExportProgress& progress);
  void export_textures(const ExportSource& source, const std::vector<const ProjectFrame*>& chosen, const Target& target,
                       const ExportProgress& progress);
  // Writes each chosen frame by `write`, which returns its files for index.csv, reporting
  // progress after each and stopping (cancelled_) when the cancel token is set.
  void each_frame(const std::vector<const ProjectFrame*>& chosen, const Target& target, const ExportProgress& progress,
                  const std::function<std::string(const ProjectFrame&)>& write);

  std::string output_;
  ExportSettings settings_;
  bool several_;
  std::vector<std::string> inputs_;
  std::unique_ptr<StagedOutput> stage_;
  std::string staged_;  // the stage folder, without its '/'
  std::string index_;
  bool cancelled_ = false;
  std::unique_ptr<const PointSet> point_set_;  // made from the first project's model
};

}  // namespace candide
