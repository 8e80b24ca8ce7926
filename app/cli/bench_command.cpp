// `candide bench`: the speed of the warp, of one evaluation of Eq. 4 and Eq. 7 and of a frame
// of each adapter, beside the naive baselines measured in the same run and the paper's
// figures, on a real scene (the real model, franck.mp4 frames and their fits).
#include <fstream>
#include <iostream>
#include <string>

#include "cli/bench_cases.h"
#include "cli/bench_report.h"
#include "cli/commands.h"
#include "candide/util/input_error.h"

namespace candide::cli {

namespace {

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return in ? one + " " + five + " " + fifteen : "unknown";
}

}  // namespace

Runner add_bench_command(CLI::App& app) {
  struct Options {
    std::string model, media = std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4", filter;
    bool json = false;
    int repetitions = 10, first_frame = 0, frames = 25;
    double min_repetition_ms = 20;
  };
  auto o = std::make_shared<Options>();
  std::string names;
  for (const auto& n : bench_case_names()) names += (names.empty() ? "" : ", ") + n;
  CLI::App* cmd = app.add_subcommand(
      "bench", "Time the warp, the error evaluations and a frame of each adapter beside the naive baselines and the paper's figures.");
  cmd->add_flag("--json", o->json, "Print JSON instead of the table");
  cmd->add_option("--repetitions", o->repetitions, "Repetitions per case (median and spread are over these)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--filter", o->filter, "Only the cases whose name contains one of these comma-separated words: " + names);
  cmd->add_option("--min-time-ms", o->min_repetition_ms, "Least CPU time of one repetition of a warp or evaluation case")
      ->check(CLI::Range(0.1, 10000.0))
      ->capture_default_str();
  cmd->add_option("--model", o->model, "Candide-3 .wfm file (default: $CANDIDE_MODEL or assets/candide3.wfm)");
  cmd->add_option("--media", o->media, "Video with a detectable face in the first frame")->capture_default_str();
  cmd->add_option("--first-frame", o->first_frame, "First frame of the scene")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--frames", o->frames, "Consecutive frames fitted and adapted")->check(CLI::Range(2, 1000))->capture_default_str();
  return [o]() {
    check_bench_filter(o->filter);  // before the scene, which takes seconds to build
    const std::string load = load_average();
    BenchmarkSceneSettings ss;
    ss.model_path = resolve_model_path(o->model);
    ss.media_path = o->media;
    ss.first_frame = o->first_frame;
    ss.frames = o->frames;
    const BenchmarkScene scene(ss);
    TimingPlan micro, frames;
    micro.repetitions = frames.repetitions = o->repetitions;
    micro.min_repetition_us = o->min_repetition_ms * 1000;
    frames.min_repetition_us = 0;  // one sweep of the frames per repetition
    const std::vector<BenchCase> cases = run_bench_cases(scene, micro, frames, o->filter);
    const nlohmann::json context = {
        {"scene",
         {{"model", ss.model_path},
          {"media", ss.media_path},
          {"first_frame", ss.first_frame},
          {"frames", ss.frames},
          {"pixels", scene.models.image.pixel_count()},
          {"texture_modes", scene.models.texture.mode_count()},
          {"free_units", scene.models.basis.unit_codes()}}},
        {"clock", "CPU time of the measuring thread (one core), median over repetitions"},
        {"repetitions", o->repetitions},
        {"load_average", load}};
    if (o->json) std::cout << bench_json(cases, context).dump(2) << "\n";
    else print_bench_table(std::cout, cases, context);
    return 0;
  };
}

}  // namespace candide::cli
