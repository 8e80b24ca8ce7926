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

std::vector<const ProjectFrame*> chosen_frames(const Project& project, const FrameChoice& choice) {
  std::vector<const ProjectFrame*> chosen;
  for (const auto& f : project.frames)
    if (choice.statuses.count(f.status) && f.frame >= choice.begin && (choice.end < 0 || f.frame < choice.end) &&
        !(choice.unflagged && f.review > choice.review_flag))
      chosen.push_back(&f);
  return chosen;
}

}  // namespace candide
