#pragma once
// The autosave of unsaved work (PROJECT.autosave.json, never over the project itself): when
// it last ran, what it cost the UI thread, and the offer of an autosave found on opening.
// The writing itself is the writer's thread (autosave_writer.h).
#include <chrono>
#include <set>
#include <string>

#include "gui/autosave_writer.h"

namespace candide::gui {

struct AutosaveState {
  AutosaveWriter writer;
  int session_began_with = 0;  // fitted frames when the session was opened (or restored)
  int offered_frames = -1;     // fitted frames in the autosave on offer
  bool offer = false;          // the "Recover unsaved work?" prompt is up
  std::chrono::steady_clock::time_point last;
  std::chrono::steady_clock::duration last_took{};
  // A running propagation is autosaved every kRunFrames frames it hands back, so a kill
  // loses at most that many; but never sooner than kRunSpacing times the last autosave took,
  // so that a big project (its snapshot and fsync grow with it) costs the UI thread at most
  // 1/kRunSpacing of its time. The minute rule holds besides.
  static constexpr int kRunFrames = 25;
  static constexpr int kRunSpacing = 20;
  int run_frames_unsaved = 0;  // frames the running propagation handed back since the last autosave
  std::set<std::string> written;  // where this session's autosaves went since its last save
};

}  // namespace candide::gui
