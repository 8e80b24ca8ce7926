// `candide eval DIR`: the paper's synthetic-sequence experiment (its Figure 6) for our
// adapters. Trains the texture model and the AAM on the sequence's first K frames at their
// true fits, tracks the whole sequence with each method from the --start (by default the true
// fit of frame 0) as `candide track` tracks, and writes the per-frame errors, the summary
// tables and the figures into REPORT/.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "candide/adapt/exhaustive_search_names.h"
#include "candide/eval/error_plot.h"
#include "candide/eval/evaluation_report.h"
#include "candide/eval/sequence_evaluation.h"
#include "candide/eval/start_errors.h"
#include "candide/io/wfm_reader.h"
#include "candide/track/video_shape_start.h"
#include "candide/util/input_error.h"
#include "candide/util/text.h"
#include "cli/cli_support.h"
#include "cli/eval_annotate.h"
#include "cli/commands.h"

namespace candide::cli {

namespace {

std::vector<Method> parse_methods(const std::string& text) {
  std::vector<Method> methods;
  std::stringstream in(text);
  for (std::string m; std::getline(in, m, ',');) {
    const std::string name(trim(m));
    if (name.empty()) continue;
    const Method method = method_from_string(name, "--methods");
    if (std::find(methods.begin(), methods.end(), method) != methods.end())
      throw InputError("--methods names '" + name + "' twice.");
    methods.push_back(method);
  }
  if (methods.empty()) throw InputError("--methods is empty: give some of aam, exhaustive, decoupled.");
  return methods;
}

struct EvalOptions {
  std::string dir, output, methods = "aam,exhaustive,decoupled", error = "previous", model, gnuplot = "gnuplot";
  std::string search = "default", start = "truth";
  int train_frames = EvaluationSettings{}.train_frames;
  int shape_frames = kShapeFrames;
  bool annotate = false;
  std::string picks = "review,oracle,uniform";
  AnnotationLimits limits;
};

// The options of `candide eval`, into `o`.
CLI::App* add_eval_options(CLI::App& app, EvalOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "eval", "Track a synthetic sequence (from `candide synth`) with each adapter and measure the errors against its truth.");
  cmd->add_option("DIR", o.dir, "Sequence folder: frames/, truth.csv, synth.json")->required();
  cmd->add_option("--methods", o.methods, "Adapters to evaluate, comma-separated")->capture_default_str();
  cmd->add_option("--error", o.error, "What the exhaustive search minimises: pca (Eq. 4) or previous (Eq. 7)")
      ->check(CLI::IsMember({"pca", "previous"}))
      ->capture_default_str();
  add_search_option(cmd, o.search);
  cmd->add_option("--start", o.start,
                  "Where the tracks start: truth (frame 0's true fit and shape), landmarks (frame 0's true vertices "
                  "as a .pts through --init-landmarks, which fits the shape units), detect (the start of track --detect: "
                  "dlib's 68 landmarks fit the pose, AUs and shape units) or haar (the Haar box with the mean shape)")
      ->check(CLI::IsMember({"truth", "landmarks", "detect", "haar"}))
      ->capture_default_str();
  cmd->add_option("--shape-frames", o.shape_frames,
                  "--start detect: fit the shape units to the landmarks of K frames over the first 2 s, as "
                  "track --shape-frames does (1: frame 0 alone)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--train-frames", o.train_frames,
                  "K: train the texture model and the AAM on frames 0 … K−1 at their true fits")
      ->capture_default_str();
  cmd->add_option("--model", o.model, "Candide-3 .wfm file (default: $CANDIDE_MODEL or assets/candide3.wfm)");
  cmd->add_option("--gnuplot", o.gnuplot, "The gnuplot program that draws the figures")->capture_default_str();
  cmd->add_flag("--annotate", o.annotate,
               "Simulate a person correcting the track in the GUI until every frame is within --target (issue 27): "
               "the start of track --detect with no trained model, the GUI's propagation, corrections to the truth as "
               "key frames and the GUI's re-propagation around them; beside it, the key frames linearly interpolated");
  cmd->add_option("--pick", o.picks,
                  "--annotate: which frame the person corrects next, review (the tool's review queue, then its worst "
                  "frame), oracle (the truly worst) or uniform (every --every-th frame, then halving), comma-separated")
      ->capture_default_str();
  cmd->add_option("--every", o.limits.every, "--annotate --pick uniform: the first pass's spacing in frames")
      ->capture_default_str();
  cmd->add_option("--target", o.limits.target,
                  "--annotate: every frame's mean vertex error at most this many eye-centre distances")
      ->capture_default_str();
  cmd->add_option("--budget", o.limits.budget, "--annotate: corrections at most")->capture_default_str();
  cmd->add_option("-o,--output", o.output, "Report folder to write")->required();
  return cmd;
}

// --annotate: the simulated person correcting the track (eval_annotate.h).
int run_annotate_eval(const EvalOptions& o, const CLI::App& cmd) {
  if (cmd.count("--start") || cmd.count("--train-frames"))
    throw InputError("--annotate starts as a user starts (track --detect, no trained model): leave out --start and "
                     "--train-frames.");
  AnnotateOptions a;
  a.sequence = o.dir;
  a.output = o.output;
  a.model = o.model;
  a.gnuplot = o.gnuplot;
  a.picks = o.picks;
  a.limits = o.limits;
  a.shape_frames = o.shape_frames;
  a.tracker.error = error_kind_from_string(o.error);
  a.tracker.exhaustive = exhaustive_settings_named(o.search);
  if (cmd.count("--methods")) {
    const std::vector<Method> methods = parse_methods(o.methods);
    if (methods.size() != 1) throw InputError("--annotate runs one adapter, as the GUI does: give --methods one of them.");
    a.tracker.method = methods[0];
  }
  return run_annotate(a);
}

// What the start made of frame 0, on stderr: its error, and the shape units' when not the truth.
void report_start(const EvalOptions& o, const SequenceEvaluation& evaluation, const GroundTruthSequence& sequence,
                  const Model& model, const EvaluationSettings& settings) {
  std::cerr << "eval: " << evaluation.training().text() << "\n";
  std::cerr << "eval: start " << o.start << ", frame 0 as made: "
            << start_error_text(start_error(sequence, model, settings.start.b, settings.start.sigma), sequence.truth.au_codes)
            << "\n";
  if (settings.start.kind != StartKind::truth) {
    const Eigen::VectorXd sigma_error = (evaluation.start_sigma() - sequence.sigma).cwiseAbs();
    std::fprintf(stderr, "eval: start %s: shape units off by %.4f on average (max %.4f; depth-only units included)\n",
                 o.start.c_str(), sigma_error.mean(), sigma_error.maxCoeff());
  }
}

// Each method's track of the sequence, with a progress bar, its summary on stderr.
MethodRun run_method(SequenceEvaluation& evaluation, Method method, const std::string& start) {
  MethodRun run;
  {
    ProgressBar bar(std::string("eval ") + to_string(method));
    run = evaluation.run(method, [&](const PropagationProgress& p) { bar.update(p.done, p.total, p.frames_per_second); });
  }
  const MethodSummary& m = run.summary;
  std::fprintf(stderr,
               "eval: %-10s %d frames, %zu lost, %.0f evaluations and %.2f ms per frame; mean error rx %.2f ry %.2f rz "
               "%.2f deg, vertices %.2f px; start %s: frame 0 %.3f px (%.4f d), track %.4f d mean, %.1f %% of frames "
               "above 0.1 d (d: eye-centre distance)\n",
               to_string(method), m.frames, m.lost_frames.size(), m.evaluations_per_frame, m.ms_per_frame,
               m.parameters[0].mean, m.parameters[1].mean, m.parameters[2].mean, m.vertex_px.mean, start.c_str(),
               run.relative.frame0_px, run.relative.frame0_fraction, run.relative.fraction.mean,
               100 * run.relative.share_above);
  return run;
}

// REPORT/: the figures (when gnuplot draws them) and the tables, and what was written on stdout.
void write_eval_report(const EvalOptions& o, EvaluationReport& report, int frames) {
  std::error_code ec;
  std::filesystem::create_directories(o.output, ec);
  if (ec) throw InputError("Cannot create the report folder '" + o.output + "': " + ec.message() + ".");
  const std::string title = std::filesystem::path(o.dir).filename().string() + " (" + std::to_string(frames) + " frames)";
  PlotOutcome plots = plot_error_curves(o.output, report.runs, *report.model, report.sequence->truth.au_codes, title, o.gnuplot);
  report.figures = plots.figures;
  report.figure_note = plots.note;
  if (!plots.note.empty()) std::cerr << "eval: " << plots.note << "\n";
  write_report_tables(o.output, report);
  std::cout << "wrote " << o.output << "/{errors.csv,summary.json,summary.md";
  for (const auto& f : report.figures) std::cout << "," << f;
  std::cout << "}\n";
}

// The Figure 6 experiment: every method's track of the sequence, measured against its truth.
int run_eval(const EvalOptions& o, const CLI::App& cmd) {
  for (const char* option : {"--pick", "--every", "--target", "--budget"})
    if (cmd.count(option)) throw InputError(std::string(option) + " belongs to --annotate: give --annotate with it.");
  EvaluationSettings settings;
  settings.methods = parse_methods(o.methods);
  settings.tracker.error = error_kind_from_string(o.error);
  settings.tracker.exhaustive = exhaustive_settings_named(o.search);
  settings.train_frames = o.train_frames;
  const Model model = read_model_file(resolve_model_path(o.model));
  const GroundTruthSequence sequence = read_ground_truth_sequence(o.dir, model);
  const int n = sequence.frame_count();
  if (o.train_frames < 1 || o.train_frames > n)
    throw InputError("--train-frames " + std::to_string(o.train_frames) + " is not within 1 and the " +
                     std::to_string(n) + " frames of '" + o.dir + "'.");
  if (n < 2) throw InputError("The sequence '" + o.dir + "' has one frame only: there is nothing to track.");

  settings.start = make_evaluation_start(start_kind_from_string(o.start), sequence, model, o.output, o.shape_frames);
  std::cerr << "eval: " << n << " frames in " << o.dir << "; training on frames 0-" << o.train_frames - 1 << "\n";
  SequenceEvaluation evaluation(model, sequence, settings);
  report_start(o, evaluation, sequence, model, settings);

  EvaluationReport report;
  report.sequence = &sequence;
  report.settings = &evaluation.settings();
  report.training = &evaluation.training();
  report.model = &model;
  for (const Method method : settings.methods) report.runs.push_back(run_method(evaluation, method, o.start));
  write_eval_report(o, report, n);
  return 0;
}

}  // namespace

Runner add_eval_command(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = add_eval_options(app, *o);
  return [o, cmd]() { return o->annotate ? run_annotate_eval(*o, *cmd) : run_eval(*o, *cmd); };
}

}  // namespace candide::cli
