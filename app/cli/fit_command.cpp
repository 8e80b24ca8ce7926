// `candide fit`: one image. The initial fit (a detection, landmarks, or a given fit) is
// refined by the chosen adapter with Eq. 4 against a trained texture model; without one
// there is nothing to score a fit by, so the initial fit is written as it is, and said so.
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "candide/io/fit_json.h"
#include "candide/io/image_file.h"
#include "candide/io/output_guard.h"
#include "candide/io/wfm_reader.h"
#include "candide/track/frame_source.h"
#include "candide/texture/gray_image.h"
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
  o->tracker.add_to(cmd);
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
    TrackerSettings settings = o->tracker.settings();
    settings.error = ErrorKind::pca;  // one image: no previous frame for Eq. 7
    TrackingModels models(model, settings);
    RecordSource origin = RecordSource::none;
    Fit fit = o->init.make(models.basis, bgr, origin);
    models.basis.set_shape_parameters(shape_parameters_of(fit, model));
    Eigen::VectorXd b = fit_to_parameters(fit, models.basis);
    if (!o->tracker.model_dir.empty()) {
      models.load(o->tracker.model_dir);
      const cv::Mat gray = to_gray(bgr);
      TextureError error(models.basis, models.image, models.texture);
      auto adapter = models.make_adapter(error);
      AdaptInput in;
      in.gray = &gray;
      in.start = b;
      AdaptResult r = adapter->adapt(in);
      b = r.b;
      std::printf("%s: error %.1f after %ld evaluations, %.1f ms\n", adapter->name().c_str(), r.error, r.evaluations, r.ms);
    } else {
      std::cerr << "candide: no --model-dir, so the " << to_string(origin) << " fit is written unrefined.\n";
    }
    // The overlay first: if it cannot be written, neither is the fit (all or nothing).
    if (!o->overlay.empty()) write_overlay_png(o->overlay, bgr, model, project_parameters(b, models.basis));
    write_fit_file(o->output, parameters_to_fit(b, models.basis));
    std::cout << "wrote " << o->output << "\n";
    return 0;
  };
}

}  // namespace candide::cli
