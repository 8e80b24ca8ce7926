#pragma once
// The toolbar (the actions a person reaches for every few seconds) and the status bar (what
// just happened, and a running job's progress), drawn as free functions (toolbar.cpp).
#include <string>

#include "gui/background_job.h"
#include "gui/frame_time_stats.h"
#include "gui/requests.h"
#include "gui/session.h"

namespace candide::gui {

// `rows`: the rows the toolbar took when drawn. It wraps its groups of buttons in a narrow
// window, and the layout gives it that height the next frame. `job`: the running job, or null
// (the actions wait for it; Cancel ends it).
Requests draw_toolbar(int& rows, const Session& session, const BackgroundJob* job);

// `status`: the last sentence said; `frame_time` replaces it when shown; `trained`: the
// models trained from key frames, or null.
void draw_status_bar(const std::string& status, const FrameTimeStats& frame_time, const Session& session,
                     const BackgroundJob* job, const TrackingModels* trained);

}  // namespace candide::gui
