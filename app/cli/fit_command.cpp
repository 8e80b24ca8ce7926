// `candide fit`: one image. The initial fit (a detection, landmarks, or a given fit) is
// refined by the chosen adapter with Eq. 4 against a trained texture model; without one
// there is nothing to score a fit by, so the initial fit is written as it is, and said so.
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "io/fit_json.h"
#include "io/wfm_reader.h"
#include "track/frame_source.h"
#include "texture/gray_image.h"
#include "util/input_error.h"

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
    const Model model = read_model_file(resolve_model_path(o->tracker.model));
    TrackerSettings settings = o->tracker.settings();
    settings.error = ErrorKind::pca;  // one image: no previous frame for Eq. 7
    TrackingModels models(model, settings);
    std::string origin;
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
      std::cerr << "candide: no --model-dir, so the " << origin << " fit is written unrefined.\n";
    }
    write_fit_file(o->output, parameters_to_fit(b, models.basis));
    if (!o->overlay.empty()) write_overlay_png(o->overlay, bgr, model, project_parameters(b, models.basis));
    std::cout << "wrote " << o->output << "\n";
    return 0;
  };
}

}  // namespace candide::cli
