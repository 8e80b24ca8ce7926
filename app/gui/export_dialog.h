#pragma once
// File → Export…: the training set of the open session, by the engine's one export path
// (engine/candide/export/training_set.h, what `candide export` runs). The person chooses the
// format, the point set, the statuses (as --status, "unflagged" included), the frame range
// and the folder; the export runs on its own thread (export_job.h) with a progress bar, and
// Esc or Cancel stops it without writing anything. Drawn by the app each frame; the app only
// opens it, hands it Esc, and shows the sentence it returns.
#include <memory>
#include <optional>
#include <string>

#include "gui/export_job.h"
#include "gui/session.h"

namespace candide::gui {

class ExportDialog {
 public:
  // Shows the dialog; the folder field starts beside the project, named after its media.
  void open(const Session& session);
  // Draws the dialog when shown, and starts the export when asked; returns the sentence for
  // the status line when an export was started or has ended.
  std::optional<std::string> draw(const Session& session);
  bool running() const { return job_ != nullptr; }
  // Esc: cancels a running export, else closes the dialog. False when the dialog is not shown
  // (the key is someone else's).
  bool take_escape();

 private:
  std::optional<std::string> start(const Session& session);
  ExportSettings settings(const Session& session) const;
  // The dialog's parts, top to bottom: the format and point set; the statuses, frames and
  // folder; the progress with its Cancel (a run) or Close (`open` false when clicked).
  void draw_format_choices();
  void draw_frame_choices();
  void draw_progress_or_close(bool& open);

  bool shown_ = false, focus_ = false;  // focus_: on the frame it opens
  int format_ = 1;  // ExportFormat: pts
  int points_ = 0;  // PointSetKind: meshed
  bool images_ = true, jpeg_ = false;
  int jpeg_quality_ = 95;
  // key, adapted, propagated, redetected, lost, none (core/frame_record.h), as --status
  bool status_[6] = {true, true, true, true, false, true};
  bool unflagged_ = false;
  int from_ = 0, to_ = 0;  // frames [from, to), the video's numbers
  char folder_[1024] = "";
  std::string folder_for_;  // the project the folder field was proposed for
  std::unique_ptr<ExportJob> job_;
};

}  // namespace candide::gui
