#pragma once
// Which fitted frames an export or a training takes: by status (`--status`), leaving out the
// ones the review check flagged ("unflagged"), and within a frame range (`--frames A:B`).
// `candide export`, `candide train` and the GUI's Export dialog choose through this one rule.
#include <set>
#include <string>
#include <vector>

#include "candide/core/frame_record.h"
#include "candide/io/project_file.h"

namespace candide {

struct FrameChoice {
  // Default: every frame that has a fit and is not lost.
  std::set<FrameStatus> statuses = {FrameStatus::none, FrameStatus::key, FrameStatus::adapted, FrameStatus::propagated,
                                    FrameStatus::redetected};
  bool unflagged = false;     // leave out frames whose review distance exceeds review_flag
  double review_flag = 0.08;  // (track/review_check.h)
  int begin = 0, end = -1;    // frames [begin, end); end −1: to the last

  // Whether a frame of this status, number and review distance (NaN: not checked) is taken.
  bool takes(FrameStatus status, int frame, double review) const;
};

// `--status` text: comma-separated statuses, and the word "unflagged" among them; alone,
// "unflagged" means the default statuses, unflagged; empty text the defaults. Other words are
// one InputError sentence (frame_status_from_string's). `choice` keeps its range and flag.
void choose_statuses(const std::string& text, FrameChoice& choice);

// The project's frames the choice takes, in frame order.
std::vector<const ProjectFrame*> chosen_frames(const Project& project, const FrameChoice& choice);

}  // namespace candide
