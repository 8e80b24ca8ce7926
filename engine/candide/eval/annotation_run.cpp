#include "candide/eval/annotation_run.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "candide/util/cpu_time.h"
#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide {

const char* to_string(AnnotationPick p) {
  switch (p) {
    case AnnotationPick::review: return "review";
    case AnnotationPick::oracle: return "oracle";
    case AnnotationPick::uniform: return "uniform";
  }
  return "?";
}

std::vector<AnnotationPick> parse_annotation_picks(const std::string& text) {
  std::vector<AnnotationPick> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const std::string word(trim(item));
    bool known = false;
    for (AnnotationPick p : {AnnotationPick::review, AnnotationPick::oracle, AnnotationPick::uniform}) {
      if (word != to_string(p)) continue;
      if (std::find(out.begin(), out.end(), p) != out.end()) throw InputError("--pick names '" + word + "' twice.");
      out.push_back(p);
      known = true;
    }
    if (!known) throw InputError("--pick wants review, oracle or uniform (or several, comma-separated), got '" + word + "'.");
  }
  if (out.empty()) throw InputError("--pick is empty: give review, oracle or uniform.");
  return out;
}

std::vector<int> uniform_order(int frame_count, int every) {
  std::vector<int> order;
  std::vector<bool> taken(static_cast<size_t>(std::max(frame_count, 0)), false);
  for (int step = std::max(every, 1);; step /= 2) {
    for (int f = 0; f < frame_count; f += step)
      if (!taken[static_cast<size_t>(f)]) taken[static_cast<size_t>(f)] = true, order.push_back(f);
    if (step == 1) break;
  }
  return order;
}

namespace {

// Looked at, and its points unchanged since: not offered again.
std::vector<bool> frames_to_skip(const std::vector<double>& errors, const std::vector<double>& when_looked) {
  std::vector<bool> skip(errors.size());
  for (size_t f = 0; f < errors.size(); ++f) {
    const double then = when_looked[f];
    skip[f] = !std::isnan(then) && (then == errors[f] || std::abs(then - errors[f]) <= 1e-12);
  }
  return skip;
}

// The next frame of `order` after position `at` (wrapping round) not skipped; -1 when none is.
int next_in_order(const std::vector<int>& order, size_t& at, const std::vector<bool>& skip) {
  for (size_t tried = 0; tried < order.size(); ++tried, at = (at + 1) % order.size())
    if (!skip[static_cast<size_t>(order[at])]) return order[at];
  return -1;
}

}  // namespace

AnnotationRun simulate_annotation(AnnotationTool& tool, const std::string& tool_name, const AnnotationTruth& truth,
                                  AnnotationPick pick, const AnnotationLimits& limits, const AnnotationProgress& progress) {
  AnnotationRun run;
  run.tool = tool_name;
  run.pick = pick;
  const int n = truth.frame_count();
  const double cpu0 = process_cpu_seconds();
  const long tracked0 = tool.frames_tracked();
  // Each frame's error when the person last looked at it (NaN: never looked at).
  std::vector<double> when_looked(static_cast<size_t>(n), std::numeric_limits<double>::quiet_NaN());
  const std::vector<int> order = pick == AnnotationPick::uniform ? uniform_order(n, limits.every) : std::vector<int>{};
  size_t order_at = 0;
  AnnotationStep step;
  int current = 0;
  while (true) {
    const std::vector<double> errors = tool.errors();
    if (step.frame >= 0) when_looked[static_cast<size_t>(step.frame)] = errors[static_cast<size_t>(step.frame)];
    step.errors = summarize_errors(errors, truth, limits.target);
    step.cpu_seconds = process_cpu_seconds() - cpu0;
    step.frames_tracked = tool.frames_tracked() - tracked0;
    run.steps.push_back(step);
    if (progress) progress(step);
    if (step.errors.worst <= limits.target) {
      run.reached = true;
      run.ended = "every counted frame is within the target";
      break;
    }
    if (step.corrections >= limits.budget) {
      run.ended = "the budget of " + std::to_string(limits.budget) + " corrections is spent";
      break;
    }
    const std::vector<bool> skip = frames_to_skip(errors, when_looked);
    int f = -1;
    if (pick == AnnotationPick::oracle) f = step.errors.worst_frame;  // above the target, or the loop had ended
    if (pick == AnnotationPick::review) f = tool.review_pick(current, skip);
    if (pick == AnnotationPick::uniform) f = next_in_order(order, order_at, skip);
    if (f < 0) {
      run.ended = std::string("the ") + to_string(pick) + " pick has no frame left to offer";
      break;
    }
    current = step.frame = f;
    step.corrected = truth.counted[static_cast<size_t>(f)] && errors[static_cast<size_t>(f)] > limits.target;
    if (step.corrected) {
      tool.correct(f);
      ++step.corrections;
    } else {
      ++step.looks;  // within the target, or black (nothing to annotate): left as it is
    }
  }
  return run;
}

}  // namespace candide
