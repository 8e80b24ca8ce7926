#pragma once
// What the last run did to the frames that had a fit before it (issue: after a
// re-propagation nothing showed whether a frame got better): how far each fit moved (the
// mean distance of its vertices, image px) and its error before and after on the run's one
// scale (Eq. 4 under the run's texture model over the run's lost threshold, 1 = lost:
// previous_fit_scores.h). Shown while the frame still holds the fit the run left.
#include <Eigen/Core>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "gui/previous_fit_scores.h"
#include "gui/undo_history.h"

namespace candide::gui {

class Session;

struct FitChange {
  Eigen::VectorXd fit;  // the fit the run left on the frame
  double moved_px = 0;  // 0: the frame kept its earlier fit
  double before = std::numeric_limits<double>::quiet_NaN(), after = std::numeric_limits<double>::quiet_NaN();
  bool kept_earlier = false;
  bool better() const { return after < before; }
};

struct RunComparison {
  std::string run;  // the run's undo label, "propagate 0→50"
  double lost_threshold = std::numeric_limits<double>::quiet_NaN();  // the run's
  std::map<int, FitChange> frames;

  // Frame f's change, while f still holds the fit the run left; null otherwise.
  const FitChange* of(const Session& session, int f) const;
  // One clause for the run's closing status line: how many got better or worse, how far
  // the fits moved; empty when the run met no earlier fit.
  std::string summary() const;
};

// From the run's step (each frame's record before and after), the frames that kept an
// earlier fit instead of the run's, and the earlier fits' scores on the run's scale.
RunComparison compare_run(const Session& session, const UndoStep& step, const std::vector<int>& kept_earlier,
                          const std::vector<PreviousFitScore>& scores);

}  // namespace candide::gui
