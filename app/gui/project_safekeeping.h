#pragma once
// The rules that keep a person's fitted frames from being lost to a save: a version replaced
// by a save becomes PATH.bak unless the .bak already holds more fitted frames (so the .bak
// never gets emptier), and an autosave never replaces a file holding more fitted frames
// with a session that began with fewer (a session opened empty beside an old autosave writes
// its own file instead).
#include <string>

#include "candide/io/project_file.h"

namespace candide::gui {

// Fitted frames in the project file at `path`; -1 when it does not exist or cannot be read.
int fitted_frames_in(const std::string& path);
// The frames of `p` that have a fit (the lost frames a track gave none are not counted).
int fitted_frames_of(const Project& p);

// An atomic save of `project` to `path` with the .bak rule above.
void save_project_keeping_fuller_backup(const std::string& path, const Project& project);

// The autosave rule above: writes `project` to `path`, or, when `path` holds more fitted
// frames than both `project` and the session began with, to the first "<stem>-N.json"
// beside it that does not hold more either. Returns the path written. Throws InputError.
std::string autosave_project(const std::string& path, const Project& project, int session_began_with);

}  // namespace candide::gui
