// `candide track`: fit the first frame of a range, then propagate frame by frame (DESIGN §8)
// and write the per-frame table. Ctrl+C stops cleanly and still writes what was tracked.
#include <csignal>
#include <filesystem>
#include <iostream>

#include "adapt/exhaustive_search.h"
#include "cli/cli_support.h"
#include "cli/commands.h"
#include "io/frame_table.h"
#include "io/pts_file.h"
#include "model/wfm_reader.h"
#include "track/propagation.h"
#include "util/input_error.h"

namespace candide::cli {

namespace {
CancelToken g_interrupt;
extern "C" void on_interrupt(int) { g_interrupt.request(); }
}  // namespace

// The start frame's fit, refined by the exhaustive search with Eq. 4 when a trained texture
// model exists (a detection or landmark fit is only a placement); a person's fit is kept.
static Eigen::VectorXd refine_start(TrackingModels& models, const cv::Mat& gray, const Eigen::VectorXd& b,
                                    const std::string& source, bool have_trained_model, long& evaluations) {
  evaluations = 0;
  if (!have_trained_model || source == "person") return b;
  TextureError error(models.basis, models.image, models.texture);
  ExhaustiveSettings s = models.settings.exhaustive;
  s.error = ErrorKind::pca;
  ExhaustiveSearch search(error, s);
  AdaptInput in;
  in.gray = &gray;
  in.start = b;
  AdaptResult r = search.adapt(in);
  evaluations = r.evaluations;
  return r.b;
}

Runner add_track_command(CLI::App& app) {
  struct Options {
    std::string media, output, frames = "0:", pts_dir;
    bool backward = false;
    InitialFitOptions init;
    TrackerOptions tracker;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("track", "Fit a video (or image folder) frame by frame and write the per-frame CSV.");
  cmd->add_option("MEDIA", o->media, "Video file or folder of images")->required();
  o->init.add_to(cmd, false);
  o->tracker.add_to(cmd);
  cmd->add_option("--frames", o->frames, "Frames A:B to track (A included, B not; default all)")->capture_default_str();
  cmd->add_flag("--backward", o->backward, "Start at frame B−1 and propagate toward A");
  cmd->add_option("-o,--output", o->output, "Per-frame CSV to write")->required();
  cmd->add_option("--pts-dir", o->pts_dir, "Also write one .pts per fitted frame into this folder");
  return [o]() {
    auto source = open_frame_source(o->media);
    FrameRange range = clip(parse_frame_range(o->frames), source->frame_count());
    if (range.end < 0) throw InputError("The length of '" + o->media + "' is unknown; give --frames A:B.");
    const Model model = read_model_file(resolve_model_path(o->tracker.model));
    TrackingModels models(model, o->tracker.settings());
    const int start = o->backward ? range.end - 1 : range.begin;
    const int stop = o->backward ? range.begin : range.end - 1;
    cv::Mat bgr;
    if (!source->read(start, bgr)) throw InputError("Frame " + std::to_string(start) + " of '" + o->media + "' cannot be decoded.");
    const cv::Mat gray = to_gray(bgr);

    std::string origin;
    Fit fit = o->init.make(models.basis, bgr, origin);
    models.basis.set_shape_parameters(shape_parameters_of(fit, model));
    Eigen::VectorXd b = fit_to_parameters(fit, models.basis);
    const bool trained = !o->tracker.model_dir.empty();
    if (trained) models.load(o->tracker.model_dir);
    long start_evaluations = 0;
    b = refine_start(models, gray, b, origin, trained, start_evaluations);
    // Without trained models the start frame's texture is the template (the paper's
    // starting point for a new sequence), and the AAM gradient is learnt there.
    if (!trained) models.train({gray}, {b});

    TextureError scorer(models.basis, models.image, models.texture);
    TextureError adapter_error(models.basis, models.image, models.texture);
    auto adapter = models.make_adapter(adapter_error);
    const LostRule lost = LostRule::from_accepted(scorer, {gray}, {b});

    std::vector<FrameRecord> frames(range.end);
    for (int f = range.begin; f < range.end; ++f) frames[f].frame = f;
    FrameRecord& first = frames[start];
    first.b = b;
    first.status = origin == "person" ? FrameStatus::key : FrameStatus::adapted;
    first.source = origin;
    first.evaluations = start_evaluations;
    Eigen::VectorXf r;
    scorer.set_frame(gray);
    first.error = scorer.residual(b, r);
    first.landmarks = project_parameters(b, models.basis);

    std::signal(SIGINT, on_interrupt);
    PropagationSummary summary;
    {
      ProgressBar bar("tracking");
      PropagationContext ctx{*source, *adapter, scorer, lost};
      summary = propagate(ctx, frames, start, stop,
                          [&](const PropagationProgress& p) { bar.update(p.done, p.total, p.frames_per_second); },
                          &g_interrupt);
    }
    std::signal(SIGINT, SIG_DFL);

    FrameTable table;
    table.au_codes = models.basis.unit_codes();
    table.rows.assign(frames.begin() + range.begin, frames.end());
    write_frame_table(o->output, table);
    if (!o->pts_dir.empty()) {
      std::filesystem::create_directories(o->pts_dir);
      for (const auto& row : table.rows)
        if (row.landmarks.cols() > 0) {
          char name[32];
          std::snprintf(name, sizeof name, "/frame_%06d.pts", row.frame);
          write_pts(o->pts_dir + name, row.landmarks);
        }
    }
    std::cout << "tracked " << summary.adapted + 1 << " of " << range.end - range.begin << " frames with "
              << adapter->name() << " (error " << to_string(models.settings.error) << "): " << summary.stop_reason
              << "\n";
    std::printf("mean %.2f ms per frame, %.0f evaluations per frame\n", summary.mean_ms, summary.mean_evaluations);
    std::cout << "wrote " << o->output << "\n";
    return summary.cancelled ? 130 : 0;
  };
}

}  // namespace candide::cli
