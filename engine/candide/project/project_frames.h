#pragma once
// Between a project file's contents (io/project_file.h) and what the engine works on: a
// project frame and a frame record, the project-wide shape units, the adapter settings, and
// the name a frame's exported file gets. The GUI, `candide track --project` and
// `candide export` all convert through these, so they cannot disagree.
#include <map>
#include <string>

#include "candide/core/frame_record.h"
#include "candide/io/project_file.h"
#include "candide/model/shape_basis.h"
#include "candide/track/tracking_models.h"

namespace candide {

// The record of a project frame over `basis`: its b (σ is the basis', since a project keeps
// the shape units project-wide, and so are the vertices record_vertices derives from b).
FrameRecord record_from_project_frame(const ProjectFrame& frame, const ShapeBasis& basis);
// The project frame of a record: its fit, which carries no σ, or none for a lost frame
// without one (r.b empty).
ProjectFrame project_frame_from_record(const FrameRecord& r, const ShapeBasis& basis);

// The basis' non-zero shape units by name, as Project::sigma holds them.
std::map<std::string, double> project_sigma(const ShapeBasis& basis);

// The adapter settings a project records, and back: method, error, the exhaustive search,
// the decoupled adapter's settings, and the free units (when the project names them; else
// `settings` keeps its own).
ProjectAdapter project_adapter(const TrackerSettings& settings);
void apply_project_adapter(const ProjectAdapter& adapter, TrackerSettings& settings);

// "frame_000042" + extension (".pts", ".png", …): every per-frame file the tools write.
std::string frame_file_name(int frame, const std::string& extension);

}  // namespace candide
