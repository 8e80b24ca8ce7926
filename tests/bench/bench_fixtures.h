#pragma once
// What several Google Benchmark programs set up alike, written once: the resident set of the
// process, a track of franck.mp4 from a face detection as `candide track` runs one, and a
// long tracked project to save, load and hold.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "candide/core/frame_record.h"
#include "candide/io/project_file.h"
#include "candide/model/model.h"
#include "candide/track/frame_source.h"

namespace candide::bench {

// This process's resident set now (VmRSS of /proc/self/status), in MB; 0 when unreadable.
double resident_mb();

// Frame 0 of `source` fitted from OpenCV's face box (face_detector.h), the template texture
// model trained on it, and frames 0 … frames.size() − 1 tracked with the default settings (the
// exhaustive search with Eq. 7) through the engine's TrackingSetup, the path `candide track`
// takes. Returns the frames given a fit, the start included; nothing when frame 0 has no face.
std::optional<int> track_from_face_box(const Model& model, FrameSource& source, std::vector<FrameRecord>& frames);

// A project like one the tracker leaves: `frames` frames, every one fitted (a key frame by
// "person" every 500, the rest propagated by "exhaustive"), a pose and the animation units
// `units` (by name) that drift smoothly, with all their digits (a tracked fit is never round).
Project tracked_project(int frames, const std::vector<std::string>& units);

// A frame as the engine held one before its records stopped keeping their projected vertices
// (geometry/record_vertices.h): the record and its 2×113 vertices. The memory benchmarks'
// baseline.
struct FrameRecordWithVertices {
  FrameRecord record;
  Eigen::Matrix2Xd landmarks;
};

// A folder for one benchmark's files under the system's temporary folder, named after
// `stem` and this process, created if needed.
std::string bench_folder(const std::string& stem);

}  // namespace candide::bench
