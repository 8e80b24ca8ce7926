#pragma once
// What a save leaves beside the project (issue: .bak files, autosaves and one models-ID
// folder per Train piled up beside it). After a save of PROJECT holding `saved` fitted
// frames, the files it supersedes are removed, under the rule of project_safekeeping.h that
// a file holding more fitted frames than the save is never dropped:
//   - the autosaves this session wrote (its own snapshots of the work just saved), and any
//     other PROJECT.autosave*.json holding no more fitted frames than the save;
//   - their .bak files, when they hold no more fitted frames than the save;
//   - PROJECT.models-ID folders that no project file beside it names (the project, its .bak,
//     its autosaves), and PROJECT.models.partial-PID folders of a Train whose process is gone.
// The project's own .bak is one file, kept: it is the version this save replaced.
#include <set>
#include <string>
#include <vector>

namespace candide::gui {

// Returns the paths removed. Never throws: what cannot be read or removed is left alone.
std::vector<std::string> tidy_beside_saved_project(const std::string& project, int saved,
                                                   const std::set<std::string>& own_autosaves);

}  // namespace candide::gui
