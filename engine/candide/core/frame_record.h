#pragma once
// What the engine knows about one frame of a sequence: its status in the annotation, where
// its fit came from, and the fit. Its projected vertices are not kept: they follow from b, the
// video's σ and the model (geometry/record_vertices.h), and a long video need not hold
// 2×113 doubles a frame. The CSV table (io/frame_table.h),
// the project file (io/project_file.h), propagation and the GUI all speak in these.
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "candide/core/adapter_names.h"

namespace candide {

// redetected: the track was lost before this frame and restarted here from a detection.
enum class FrameStatus { none, key, adapted, propagated, lost, redetected };
const char* to_string(FrameStatus s);
// Throws InputError for an unknown word.
FrameStatus frame_status_from_string(const std::string& s);
// The same without throwing: nothing for an unknown word (the project reader's fast path,
// which hands such a file to the checked reader).
std::optional<FrameStatus> parse_frame_status(std::string_view s);

// Where a record's fit came from, or for a lost frame without a fit why it has none. The
// set is closed: these words, and only these, are the CSV's and the project's `source`.
enum class RecordSource {
  none,        // "": not fitted
  person,      // "person": placed or corrected by a person (the GUI, or track --init FIT.json)
  landmarks,   // "landmarks": fitted to landmarks from a file (--init-landmarks, the GUI's import)
  dlib68,      // "dlib68": fitted to dlib's 68 detected points (adapt/detected_start.h)
  haar,        // "haar": the mean shape in OpenCV's Haar box
  detect,      // "detect": the evaluation's detection start (and track's word before dlib68/haar)
  truth,       // "truth": the evaluation's start at the true fit
  synth,       // "synth": the true fit of a synthetic sequence
  aam,         // "aam", "exhaustive", "decoupled": the adapter that fitted the frame
  exhaustive,  //   (the adapter's Method, core/adapter_names.h)
  decoupled,
  redetect,    // "redetect": lost, and re-detection found no face on it
  unreadable,  // "unreadable": lost, skipped because the image could not be decoded
  other_size,  // "other-size": lost, skipped because the image's size is not the media's
};
const char* to_string(RecordSource s);
// Nothing for a word outside the set; the readers name the file and the frame.
std::optional<RecordSource> parse_record_source(std::string_view s);
// The source word of frames that the adapter `m` fitted.
RecordSource record_source_of(Method m);

// What a frame's record and its entry in a project file share: all the project keeps of a
// frame besides its fit. FrameRecord and ProjectFrame (io/project_file.h) are each one, so
// converting between them copies these whole (project/project_frames.h), and the project
// format's codecs read and write each member by its line in io/project_frame_fields.h; a
// member added here needs that line too (tests/unit/project_frame_fields_test.cpp counts them).
struct FrameFields {
  int frame = 0;
  FrameStatus status = FrameStatus::none;
  RecordSource source = RecordSource::none;
  // The fit's Eq. 4 error, whatever the adapter minimised (track/propagation.h); NaN: not scored.
  double error = std::numeric_limits<double>::quiet_NaN();
  // The review check's distance between the fit's iBUG points and the landmark detector's,
  // over the detector's outer-eye-corner distance (track/review_check.h); NaN: not checked.
  double review = std::numeric_limits<double>::quiet_NaN();
  // The lost rule's Eq. 4 threshold in the run that scored this fit (track/lost_rule.h):
  // error / lost_threshold is the error relative to being lost (1 = lost), which compares
  // across runs, whose texture models and so error scales differ. NaN: not scored by a run.
  double lost_threshold = std::numeric_limits<double>::quiet_NaN();
};

struct FrameRecord : FrameFields {
  // The adapter's work on this frame (the CSV's columns; a project does not keep them).
  long evaluations = 0;
  double ms = 0;
  Eigen::VectorXd b;  // [θx θy θz tx ty s α…] for the basis' free units; empty: no fit
};

// The fit's Eq. 4 error over its run's lost threshold (1 = lost); NaN when either is unknown.
inline double relative_error(const FrameRecord& r) { return r.error / r.lost_threshold; }

}  // namespace candide
