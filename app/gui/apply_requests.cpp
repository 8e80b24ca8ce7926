// StudioApp::apply: the one place where what the panels asked for (requests.h) is done, in
// the order it was asked.
#include <type_traits>

#include "gui/studio_app.h"

namespace candide::gui {

void StudioApp::apply(const Requests& requests) {
  namespace q = request;
  for (const Request& asked : requests) {
    std::visit(
        [this](const auto& r) {
          using R = std::decay_t<decltype(r)>;
          if constexpr (std::is_same_v<R, q::Open>) request_open(r.path);
          else if constexpr (std::is_same_v<R, q::Save>) save();
          else if constexpr (std::is_same_v<R, q::SaveAs>) open_save_as();
          else if constexpr (std::is_same_v<R, q::OpenExport>) export_.open(*session_);
          else if constexpr (std::is_same_v<R, q::ImportLandmarks>) import_landmarks(r.path);
          else if constexpr (std::is_same_v<R, q::FitShapeFromKeys>) fit_shape_from_key_frames();
          else if constexpr (std::is_same_v<R, q::Quit>) request_quit();
          else if constexpr (std::is_same_v<R, q::RestoreAutosave>) restore_autosave();
          else if constexpr (std::is_same_v<R, q::Undo>) undo();
          else if constexpr (std::is_same_v<R, q::Redo>) redo();
          else if constexpr (std::is_same_v<R, q::GoTo>) go_to(r.frame);
          else if constexpr (std::is_same_v<R, q::AutoFit>) auto_fit();
          else if constexpr (std::is_same_v<R, q::AdaptFrame>) adapt_frame();
          else if constexpr (std::is_same_v<R, q::MarkKey>) mark_key(r.key);
          else if constexpr (std::is_same_v<R, q::Train>) train_from_keys();
          else if constexpr (std::is_same_v<R, q::Propagate>) start_propagation(r.forward);
          else if constexpr (std::is_same_v<R, q::CancelJob>) { if (jobs_.job) jobs_.job->cancel(); }
          else if constexpr (std::is_same_v<R, q::CheckFrame>) check_frame();
          else if constexpr (std::is_same_v<R, q::NextToReview>) next_frame_to_review();
          else if constexpr (std::is_same_v<R, q::JumpToWorst>) jump_to_worst();
          else if constexpr (std::is_same_v<R, q::ToggleHelp>) show_help_ = !show_help_;
          else if constexpr (std::is_same_v<R, q::AcceptFrames>) accept_frames(r.frames);
          else if constexpr (std::is_same_v<R, q::DeleteFits>) delete_fits(r.frames);
          else if constexpr (std::is_same_v<R, q::Repropagate>) repropagate(r.frames);
          else if constexpr (std::is_same_v<R, q::SetFit>) set_fit(r.b);
          else if constexpr (std::is_same_v<R, q::SetSigma>) session_->set_sigma(r.sigma);
          else if constexpr (std::is_same_v<R, q::PushStep>) push_step(r.label, r.before);
          else if constexpr (std::is_same_v<R, q::PushSigmaStep>) push_sigma_step(r.label, r.before);
          else if constexpr (std::is_same_v<R, q::EndVertexDrag>) end_vertex_drag(r.vertex);
          else if constexpr (std::is_same_v<R, q::Unpin>) unpin(r.vertex);
          else if constexpr (std::is_same_v<R, q::ClearPins>) session_->pins.erase(session_->current);
          else if constexpr (std::is_same_v<R, q::Status>) set_status(r.text);
          else if constexpr (std::is_same_v<R, q::SetSettings>) session_->set_settings(r.settings);
          else if constexpr (std::is_same_v<R, q::SetRange>) {
            session_->range = r.range, session_->range_frames = r.frames;
            session_->mark_unsaved();
          } else if constexpr (std::is_same_v<R, q::SetStopOnLost>) {
            session_->stop_on_lost = r.stop;
            session_->mark_unsaved();
          }
          else static_assert(!std::is_same_v<R, R>, "a request apply() does not carry out");  // when R is new
        },
        asked);
  }
}

void StudioApp::jump_to_worst() {
  const int w = worst_frame();
  if (w >= 0) go_to(w), set_status(describe_worst(w));
  else set_status("No scored frame to jump to yet.");
}

void StudioApp::unpin(int vertex) {
  auto it = session_->pins.find(session_->current);
  if (it != session_->pins.end() && it->second.erase(vertex))
    set_status("Unpinned vertex " + std::to_string(vertex) + ".");
  else
    set_status("Vertex " + std::to_string(vertex) + " is not pinned (a drag pins the vertex it moves).");
}

}  // namespace candide::gui
