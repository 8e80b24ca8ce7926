#pragma once
// The side panel in its Fit place (fit_panel.cpp): the current frame's record and texture,
// the pose, AU and shape-unit sliders, the View toggles and the Adapter section. Drawn as a
// free function: the fit edits and the Adapter section's settings (the project's, saved with
// it) come back as requests (requests.h); the View toggles and the slider in progress, the
// panel's own state, are edited in place.
#include "gui/drag_state.h"
#include "gui/requests.h"
#include "gui/run_comparison.h"
#include "gui/session.h"
#include "gui/texture_panel_state.h"
#include "gui/view_state.h"

namespace candide::gui {

struct FitPanelState {
  ViewState& view;
  DragState& drag;  // a slider's edit in progress, and whether vertex drags solve σ too
  const TexturePanelState& texture;
  bool& follow;  // the view follows a run
};

struct FitPanelInfo {
  bool locked;  // a job runs: the fits and settings are the worker's until it ends
  const TrackingModels* trained;  // null until trained from key frames
  const RunComparison& last_run;  // what the last propagation did to this frame's earlier fit
};

Requests draw_fit_panel(const FitPanelState& state, const Session& session, const FitPanelInfo& info);

}  // namespace candide::gui
