#pragma once
// The timeline (timeline_panel.cpp), drawn ImGui-style: a free function of its own state and
// the session, returning what the person asked for this frame; the app carries it out.
#include "gui/requests.h"

namespace candide::gui {

class Session;
class BackgroundJob;

// The span of frames shown; the wheel zooms it, the current frame keeps it in place.
struct TimelineState {
  int span = 0;   // frames shown; 0 until first drawn
  int first = 0;  // the first frame shown
};

// `job`: the running job (its range is outlined, the review tools are off), or null. Returns
// a seek (a click or drag on the strip) and the review tools' requests.
Requests draw_timeline(TimelineState& state, const Session& session, const BackgroundJob* job);

}  // namespace candide::gui
