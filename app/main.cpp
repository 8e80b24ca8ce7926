// candide: the Candide Studio command line. Every subcommand lives in cli/; bad input of any
// kind ends here as one sentence on stderr and a non-zero exit, never a crash.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <map>

#include "cli/commands.h"
#include "candide/util/input_error.h"
#include "candide/util/quiet_libraries.h"
#include "candide/util/serial_library_loops.h"

int main(int argc, char** argv) {
  using namespace candide;
  quiet_libraries();  // before any library runs: their warnings would precede our one sentence
  run_library_loops_serially();
  CLI::App app{"Candide Studio: fits the Candide-3 face model to images and video, frame by frame "
               "(Dornaika & Ahlberg, Face Model Adaptation for Tracking and AAM Training)."};
  app.set_version_flag("--version", std::string("candide ") + CANDIDE_VERSION);
  app.require_subcommand(1);
  std::map<std::string, cli::Runner> runners;
  runners["model"] = cli::add_model_command(app);
  runners["fit"] = cli::add_fit_command(app);
  runners["fit-shape"] = cli::add_fit_shape_command(app);
  runners["track"] = cli::add_track_command(app);
  runners["train"] = cli::add_train_command(app);
  runners["render"] = cli::add_render_command(app);
  runners["compare"] = cli::add_compare_command(app);
  runners["export"] = cli::add_export_command(app);
  runners["gui"] = cli::add_gui_command(app);
  runners["eval"] = cli::add_eval_command(app);
  runners["synth"] = cli::add_synth_command(app);
  runners["bench"] = cli::add_bench_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (CLI::App* sub : app.get_subcommands()) return runners.at(sub->get_name())();
  } catch (const InputError& e) {
    // One line even when the sentence quotes text from the file (a JSON key with a newline).
    std::string line = e.what();
    for (char& c : line) c = static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
    std::cerr << "candide: " << line << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "candide: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
