#pragma once
// `candide eval SEQ --annotate`: the correction loop simulated (issue 27), for our tool and the
// interpolation baseline, each pick in turn (engine/candide/eval/annotation_run.h).
#include <string>

#include "candide/eval/annotation_run.h"
#include "candide/track/tracking_models.h"

namespace candide::cli {

struct AnnotateOptions {
  std::string sequence, output, model, gnuplot = "gnuplot", picks = "review,oracle,uniform";
  AnnotationLimits limits;
  TrackerSettings tracker;  // the GUI's adapter settings (its method, error, search)
  int shape_frames = 1;
};

// Throws InputError (one sentence) for bad input.
int run_annotate(const AnnotateOptions& o);

}  // namespace candide::cli
