// `candide gui [MEDIA | PROJECT.json]`: the annotation GUI in a window, or with --headless
// the same GUI on OSMesa playing a script (how the GUI is tested).
#include <filesystem>

#include "cli/commands.h"
#include "gui/gui_runners.h"
#include "candide/io/output_guard.h"
#include "candide/util/input_error.h"

namespace candide::cli {

Runner add_gui_command(CLI::App& app) {
  struct Options {
    std::string input, model, script, out, frame_times, size = "1280x800";
    bool headless = false;
    int cache_mb = 512;
    double autosave_seconds = 60;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("gui", "Open the annotation GUI (or run it headless with a script).");
  cmd->add_option("INPUT", o->input, "Video, image folder or project .json (default: the sample video)");
  cmd->add_option("--model", o->model, "Candide model file (default: $CANDIDE_MODEL or the set-up's copy)");
  cmd->add_flag("--headless", o->headless, "Run on OSMesa without a display, playing --script");
  cmd->add_option("--script", o->script, "GUI script (JSON) for --headless");
  cmd->add_option("--out", o->out, "Folder for screenshots, saved projects and frame_times.csv (--headless)");
  cmd->add_option("--frame-times", o->frame_times,
                  "In a window: write each drawn UI frame's cost to this CSV when the window closes");
  cmd->add_option("--size", o->size, "Window size WxH")->capture_default_str();
  cmd->add_option("--cache-mb", o->cache_mb, "Memory bound of the decoded-frame cache, in MB")->capture_default_str();
  cmd->add_option("--autosave-seconds", o->autosave_seconds, "Autosave unsaved work this often")->capture_default_str();
  return [o]() {
    int w = 0, h = 0;
    // Bounded above too: the headless frame buffer is w×h×4 bytes (8192×8192 is 256 MB).
    char rest = 0;
    if (std::sscanf(o->size.c_str(), "%dx%d%c", &w, &h, &rest) != 2 || w < 640 || h < 480 || w > 8192 || h > 8192)
      throw InputError("--size must be WxH from 640x480 to 8192x8192, like 1280x800; got '" + o->size + "'.");
    if (o->headless && (o->script.empty() || o->out.empty()))
      throw InputError("--headless needs --script SCRIPT.json and --out DIR.");
    if (!(o->autosave_seconds >= 0.1)) throw InputError("--autosave-seconds must be at least 0.1.");
    if (o->cache_mb < 16) throw InputError("--cache-mb must be at least 16.");
    const std::string input =
        o->input.empty() ? std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4" : o->input;
    if (!o->frame_times.empty()) check_output(o->frame_times, {}, "--frame-times");
    auto session = gui::Session::open(input, resolve_model_path(o->model), size_t(o->cache_mb) << 20);
    if (o->headless) return gui::run_headless(std::move(session), o->script, o->out, cv::Size(w, h), o->autosave_seconds);
    return gui::run_window(std::move(session), cv::Size(w, h), o->autosave_seconds, o->frame_times);
  };
}

}  // namespace candide::cli
