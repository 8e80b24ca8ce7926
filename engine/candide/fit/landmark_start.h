#pragma once
// A start from landmark files: the points of one file (or of K files, one per frame) fitted
// as the person's shape units σ with each frame's pose and animation units
// (fit/shape_from_landmarks.h), or, with the shape held, the pose and AUs alone under the
// basis' σ. This is what `--init-landmarks`, `candide fit-shape` and the GUI's landmark import
// call; each file is checked first so a file that cannot give a shape is one sentence
// naming it.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "candide/fit/shape_from_landmarks.h"
#include "candide/geometry/fit.h"

namespace candide {

enum class ShapeMode { fit, fixed };  // --shape fit (the default) | fixed
// "fit" / "fixed"; throws InputError naming --shape for other text.
ShapeMode shape_mode_from_string(const std::string& text);

struct LandmarkStart {
  std::vector<Fit> fits;             // one per file; each fit's `su` is the σ used
  Eigen::VectorXd sigma;             // σ for all of them (the basis' when held)
  std::vector<int> solved_units;     // empty when held
  std::vector<std::string> warnings; // one sentence per solved unit that ended at its bound
  double rms = 0;                    // px, over all the files' points
};

// Fits the files. With ShapeMode::fit, σ is solved on the units the points see (all with
// 113 points; with 68, all but "Cheeks z") starting from — and weakly pulled toward — the
// basis' σ, each within [−1, 1]; the other units keep the basis' values. All files must be
// of one kind (all 113 or all 68 points); a mix is one sentence naming the first file that
// differs. `basis` is left unchanged.
LandmarkStart start_from_landmark_files(const ShapeBasis& basis, const std::vector<std::string>& paths, ShapeMode mode);

}  // namespace candide
