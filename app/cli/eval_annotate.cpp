#include "cli/eval_annotate.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "candide/eval/annotate_loop.h"
#include "candide/eval/annotate_report.h"
#include "candide/eval/interpolation_baseline.h"
#include "candide/io/wfm_reader.h"
#include "candide/util/input_error.h"

namespace candide::cli {

namespace {

void say(const AnnotationRun& run, int counted) {
  const AnnotationStep& e = run.last();
  std::fprintf(stderr, "eval --annotate: %-13s %-7s %s: %d corrections (%.1f per 1000 frames), %d looks, worst %.4f d, "
               "mean %.4f d, %.1f s CPU, %ld frames re-fitted; %s\n",
               run.tool.c_str(), to_string(run.pick), run.reached ? "reached" : "NOT reached", e.corrections,
               per_thousand(e.corrections, counted), e.looks, e.errors.worst, e.errors.mean, e.cpu_seconds, e.frames_tracked,
               run.ended.c_str());
}

}  // namespace

int run_annotate(const AnnotateOptions& o) {
  const std::vector<AnnotationPick> picks = parse_annotation_picks(o.picks);
  if (!(o.limits.target > 0)) throw InputError("--target must be a number above 0 (eye-centre distances).");
  if (o.limits.budget < 1) throw InputError("--budget must be at least 1 correction.");
  if (o.limits.every < 1) throw InputError("--every must be at least 1 frame.");
  const Model model = read_model_file(resolve_model_path(o.model));
  const GroundTruthSequence sequence = read_ground_truth_sequence(o.sequence, model);
  const AnnotationTruth truth = annotation_truth(sequence);
  if (sequence.frame_count() < 2) throw InputError("The sequence '" + o.sequence + "' has one frame only: there is nothing to track.");

  CandideAnnotationSettings settings;
  settings.tracker = o.tracker;
  settings.shape_frames = o.shape_frames;
  auto source = open_frame_source(sequence.frames_dir);
  std::cerr << "eval --annotate: " << sequence.frame_count() << " frames (" << truth.counted_frames()
            << " counted); the start (track --detect, no trained model) and the first propagation…\n";
  const FirstTrack first = first_track(model, sequence, settings, *source);

  AnnotationReport report;
  report.sequence = std::filesystem::path(o.sequence).filename().string();
  report.frames = sequence.frame_count();
  report.counted_frames = truth.counted_frames();
  report.limits = o.limits;
  report.detector = first.detector;
  report.first_track_cpu_seconds = first.cpu_seconds;
  report.first_track_frames = first.frames_tracked;
  const auto progress = [](const AnnotationStep& s) {
    if (s.corrected)
      std::fprintf(stderr, "  correction %d at frame %d: worst %.4f d (frame %d), mean %.4f d, %d above, %.0f s CPU\n",
                   s.corrections, s.frame, s.errors.worst, s.errors.worst_frame, s.errors.mean, s.errors.above, s.cpu_seconds);
  };
  for (AnnotationPick pick : picks) {
    CandideTool tool(model, sequence, truth, settings, *source, first);
    report.runs.push_back(simulate_annotation(tool, "candide", truth, pick, o.limits, progress));
    say(report.runs.back(), truth.counted_frames());
  }
  // The baseline costs next to nothing, so it runs to the target whatever the budget.
  AnnotationLimits unbounded = o.limits;
  unbounded.budget = sequence.frame_count();
  for (AnnotationPick pick : picks) {
    InterpolationTool tool(truth);
    report.runs.push_back(simulate_annotation(tool, "interpolation", truth, pick, unbounded));
    say(report.runs.back(), truth.counted_frames());
  }
  const PlotOutcome plot = write_annotation_report(o.output, report, o.gnuplot);
  if (!plot.note.empty()) std::cerr << "eval --annotate: " << plot.note << "\n";
  std::cout << "wrote " << o.output << "/{annotate.csv,annotate_summary.json,annotate_summary.md,annotate_curve.tsv,annotate_curve.gp";
  for (const auto& f : plot.figures) std::cout << "," << f;
  std::cout << "}\n";
  return 0;
}

}  // namespace candide::cli
