#pragma once
// What a person asked of the GUI in one UI frame. The panels are drawn Dear ImGui's way: each
// is a free function of its own state and the session (read-only) that draws its widgets and
// returns the requests its widgets received; StudioApp::apply (apply_requests.cpp) carries
// them out, all in one place and in the order they were made. A panel changes only its own
// state (a View toggle, the toolbar's rows, a text field); every change to the session, the
// undo history, a job or a file is a request.
#include <Eigen/Core>
#include <string>
#include <variant>
#include <vector>

#include "candide/core/frame_record.h"
#include "candide/track/tracking_models.h"
#include "gui/session.h"

namespace candide::gui::request {

// files (the File menu, the save prompt)
struct Open { std::string path; };  // a project, video or image folder
struct Save {};
struct SaveAs {};      // the Save As prompt
struct OpenExport {};  // the Export dialog
struct ImportLandmarks { std::string path; };
struct FitShapeFromKeys {};
struct Quit {};
struct RestoreAutosave {};  // the autosave on offer, over the opened project
// the history
struct Undo {};
struct Redo {};
// frames and jobs
struct GoTo { int frame; };
struct AutoFit {};
struct AdaptFrame {};
struct MarkKey { bool key; };  // true: key frame, false: not
struct Train {};
struct Propagate { bool forward; };
struct CancelJob {};
struct CheckFrame {};
struct NextToReview {};
struct JumpToWorst {};
struct ToggleHelp {};
// the frame list's actions on its selection
struct AcceptFrames { std::vector<int> frames; };
struct DeleteFits { std::vector<int> frames; };
struct Repropagate { std::vector<int> frames; };
// edits of the current frame, as the view's mouse and the Fit panel's sliders make them
struct SetFit { Eigen::VectorXd b; };  // no undo step of its own
struct SetSigma { Eigen::VectorXd sigma; };
struct PushStep { std::string label; FrameRecord before; };        // the current frame since `before`
struct PushSigmaStep { std::string label; Eigen::VectorXd before; };  // σ since `before`, with the key re-fits
struct EndVertexDrag { int vertex; };  // the drag's undo step and its pin
struct Unpin { int vertex; };          // of the current frame
struct ClearPins {};                   // of the current frame
struct Status { std::string text; };   // a sentence for the status bar
// the Fit panel's Adapter section: the project's settings (saved with it)
struct SetSettings { TrackerSettings settings; };  // the adapter's method, error and its settings
struct SetRange { Session::Range range; int frames; };  // the propagation's range
struct SetStopOnLost { bool stop; };  // a propagation ends at a lost frame

}  // namespace candide::gui::request

namespace candide::gui {

using Request = std::variant<request::Open, request::Save, request::SaveAs, request::OpenExport,
                             request::ImportLandmarks, request::FitShapeFromKeys, request::Quit, request::Undo,
                             request::Redo, request::GoTo, request::AutoFit, request::AdaptFrame, request::MarkKey,
                             request::Train, request::Propagate, request::CancelJob, request::CheckFrame,
                             request::NextToReview, request::JumpToWorst, request::ToggleHelp,
                             request::AcceptFrames, request::DeleteFits, request::Repropagate, request::SetFit,
                             request::SetSigma, request::PushStep, request::PushSigmaStep, request::EndVertexDrag,
                             request::Unpin, request::ClearPins, request::Status, request::SetSettings,
                             request::SetRange, request::SetStopOnLost, request::RestoreAutosave>;
using Requests = std::vector<Request>;

}  // namespace candide::gui
