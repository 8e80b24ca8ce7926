#include "candide/export/frame_choice.h"

#include <sstream>

#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide {

void choose_statuses(const std::string& text, FrameChoice& choice) {
  const FrameChoice defaults;
  std::set<FrameStatus> wanted;
  choice.unflagged = false;
  std::stringstream in(text);
  for (std::string w; std::getline(in, w, ',');) {
    if (trim(w) == "unflagged") {
      choice.unflagged = true;
    } else if (!trim(w).empty()) {
      wanted.insert(frame_status_from_string(std::string(trim(w))));
    }
  }
  if (wanted.empty() && !text.empty() && !choice.unflagged)
    throw InputError("--status wants a comma-separated list of key, adapted, propagated, redetected, lost, none (and unflagged).");
  choice.statuses = wanted.empty() ? defaults.statuses : wanted;
}

bool FrameChoice::takes(FrameStatus status, int frame, double review) const {
  // A frame never checked (NaN) is not flagged: NaN > review_flag is false.
  return statuses.count(status) && frame >= begin && (end < 0 || frame < end) && !(unflagged && review > review_flag);
}

std::vector<const ProjectFrame*> chosen_frames(const Project& project, const FrameChoice& choice) {
  std::vector<const ProjectFrame*> chosen;
  for (const auto& f : project.frames)
    if (choice.takes(f.status, f.frame, f.review)) chosen.push_back(&f);
  return chosen;
}

}  // namespace candide
