#pragma once
// The files of `candide eval SEQ --annotate -o REPORT/` (issue 27):
//   annotate.csv           one row per step of every run: tool, pick, corrections, looks, the
//                          frame acted on, the worst and mean error (d), frames above the target,
//                          frames without points, CPU seconds and frames re-fitted so far;
//   annotate_summary.json  per tool and pick: reached or not, corrections (and per 1000 counted
//   annotate_summary.md    frames), looks, the final worst and mean, the CPU time; the targets
//                          of issue 27 checked (review at most a fifth of the interpolation's
//                          corrections, and within 1.5× of the oracle's);
//   annotate_curve.png     the worst and the mean error against the corrections made, every run
//                          (drawn from annotate_curve.tsv by annotate_curve.gp).
#include <string>
#include <vector>

#include "candide/eval/annotate_loop.h"
#include "candide/eval/annotation_run.h"
#include "candide/eval/gnuplot_run.h"

namespace candide {

struct AnnotationReport {
  std::string sequence;  // its folder, as named
  int frames = 0, counted_frames = 0;
  AnnotationLimits limits;
  RecordSource detector = RecordSource::none;  // the start's
  double first_track_cpu_seconds = 0;          // the start and the first propagation
  long first_track_frames = 0;
  std::vector<AnnotationRun> runs;             // candide and interpolation, each pick
};

// Corrections per 1000 counted frames.
double per_thousand(int corrections, int counted_frames);

std::string annotation_summary_json(const AnnotationReport& report);
std::string annotation_summary_markdown(const AnnotationReport& report);

// Writes the files above into `dir` (created if needed); the plot's outcome.
PlotOutcome write_annotation_report(const std::string& dir, const AnnotationReport& report,
                                    const std::string& gnuplot = "gnuplot");

}  // namespace candide
