// `candide fit`: one image. The initial fit (a detection, landmarks, or a given fit) is the
// start a track of it would make (track/track_start.h), refined by the exhaustive search with
// Eq. 4 against a trained texture model; without one there is nothing to score a fit by, so
// the initial fit is written as it is, and said so.
#include <iostream>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "candide/io/fit_json.h"
#include "candide/io/image_file.h"
#include "candide/io/output_guard.h"
#include "candide/io/wfm_reader.h"
#include "candide/track/frame_source.h"
#include "candide/track/track_start.h"
#include "candide/util/input_error.h"

namespace candide::cli {

Runner add_fit_command(CLI::App& app) {
  struct Options {
    std::string image, output, overlay;
    InitialFitOptions init;
    TrackerOptions tracker;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("fit", "Fit the Candide-3 model to one image and write the fit as JSON.");
  cmd->add_option("IMAGE", o->image, "Image file")->required();
  o->init.add_to(cmd, true);
  o->tracker.add_model_options(cmd);
  cmd->add_option("-o,--output", o->output, "Fit JSON to write")->required();
  cmd->add_option("--overlay", o->overlay, "Also write the image with the fitted wireframe (PNG)");
  return [o]() {
    const cv::Mat bgr = read_image(o->image);  // one sentence for a missing, truncated or foreign file
    const std::string model_path = resolve_model_path(o->tracker.model);
    const Model model = read_model_file(model_path);
    const std::vector<std::string> inputs = {o->image, o->init.fit_json, o->init.landmarks, model_path};
    check_output(o->output, inputs, "-o", OutputKind::file, /*allow_device=*/true);
    if (!o->overlay.empty()) {
      check_output(o->overlay, inputs, "--overlay");
      check_image_extension(o->overlay, "the overlay");
    }
    // The start of a track on this one image (track/track_start.h): the same fit and σ as
    // `track --detect` gives its first frame; a given fit is refined too, as `fit` is asked to.
    TrackingModels models(model, o->tracker.settings());
    StartRequest request = o->init.request(models.basis);
    request.refine_given = true;
    request.review = false;
    const ModelSource trained =
        o->tracker.model_dir.empty() ? ModelSource{} : ModelSource::from_folder(o->tracker.model_dir);
    TrackStart start;
    try {
      start = make_track_start(request, bgr, 0, models, trained);
    } catch (const NoFaceFound& e) {
      throw no_face_at_start(e);
    }
    tell_start(start);
    const Eigen::VectorXd& b = start.b;
    if (start.refined)
      std::printf("exhaustive: error %.1f after %ld evaluations, %.1f ms\n", start.refinement.error,
                  start.refinement.evaluations, start.refinement.ms);
    else
      std::cerr << "candide: no --model-dir, so the " << to_string(start.source) << " fit is written unrefined.\n";
    // The overlay first: if it cannot be written, neither is the fit (all or nothing).
    if (!o->overlay.empty()) write_overlay_png(o->overlay, bgr, model, project_parameters(b, models.basis));
    write_fit_file(o->output, parameters_to_fit(b, models.basis));
    std::cout << "wrote " << o->output << "\n";
    return 0;
  };
}

}  // namespace candide::cli
