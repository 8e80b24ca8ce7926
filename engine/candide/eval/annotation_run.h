#pragma once
// A simulated person annotating a sequence with ground truth (`candide eval --annotate`, issue
// 27), with any tool: look at the frame the pick names; when it is within the target, leave it as
// it is (a look, no correction); when not, correct it — its points become the truth's, a key
// frame, as a person's drags would leave it — and let the tool carry the correction to the other
// frames; repeat until every counted frame is within the target or the budget of corrections is
// spent. A frame looked at is not offered again until the tool changes its points (a later
// re-propagation or re-interpolation: the person sees it move). A black frame picked is looked
// at and left (nothing to annotate). The person's picks:
//   review   what the tool offers a person to look at next from its own signals (the tool's own
//            rule: AnnotationTool::review_pick);
//   oracle   the frame truly worst against the truth: the lower bound of any pick;
//   uniform  every N-th frame (0, N, 2N, …), then the frames halfway between (N/2, 3N/2, …),
//            halving down to every frame: coarse to fine; then again from the start, over the
//            frames whose points changed since.
#include <functional>
#include <string>
#include <vector>

#include "candide/eval/annotation_truth.h"

namespace candide {

enum class AnnotationPick { review, oracle, uniform };
const char* to_string(AnnotationPick p);
// "review,oracle,uniform" (any of them, each once); InputError naming --pick otherwise.
std::vector<AnnotationPick> parse_annotation_picks(const std::string& text);

struct AnnotationLimits {
  double target = 0.05;  // every counted frame's error at most this, in eye-centre distances d
  int budget = 200;      // corrections at most
  int every = 50;        // uniform: the first pass's spacing N
};

// The order `uniform` looks at the frames in (see above); every frame appears once.
std::vector<int> uniform_order(int frame_count, int every);

// One row of the loop: the state after `corrections` corrections and `looks` frames looked at
// and left as they were.
struct AnnotationStep {
  int corrections = 0, looks = 0;
  int frame = -1;          // the frame looked at last (-1: none yet)
  bool corrected = false;  // …and corrected (false: left as it was)
  ErrorSummary errors;
  double cpu_seconds = 0;  // since the loop began
  long frames_tracked = 0; // frames the tool re-fitted since the loop began
};

struct AnnotationRun {
  std::string tool;  // "candide", "interpolation"
  AnnotationPick pick = AnnotationPick::review;
  std::vector<AnnotationStep> steps;  // steps[0]: before any correction
  bool reached = false;               // every counted frame within the target
  std::string ended;                  // why the loop stopped
  const AnnotationStep& last() const { return steps.back(); }
};

// A tool the simulated person works with. `errors` are the current ones of every frame against
// the truth (infinite: no points); `correct` makes frame f a key frame at the truth.
class AnnotationTool {
 public:
  virtual ~AnnotationTool() = default;
  virtual std::vector<double> errors() const = 0;
  // The frame the tool would show the person next after `current`, passing over the frames f
  // with skip[f] (looked at, unchanged since); -1 when it has nothing to offer.
  virtual int review_pick(int current, const std::vector<bool>& skip) const = 0;
  virtual void correct(int f) = 0;
  virtual long frames_tracked() const { return 0; }
};

using AnnotationProgress = std::function<void(const AnnotationStep&)>;

AnnotationRun simulate_annotation(AnnotationTool& tool, const std::string& tool_name, const AnnotationTruth& truth,
                                  AnnotationPick pick, const AnnotationLimits& limits,
                                  const AnnotationProgress& progress = {});

}  // namespace candide
