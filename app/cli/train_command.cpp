// `candide train`: the texture model (PCA) and the AAM gradient from the accepted frames of
// a per-frame table, written into a model folder for `track --model-dir`.
#include <iostream>
#include "candide/export/frame_choice.h"

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "candide/io/frame_table.h"
#include "candide/io/output_guard.h"
#include "candide/io/shape_sidecar.h"
#include "candide/io/wfm_reader.h"
#include "candide/texture/gray_image.h"
#include "candide/track/frame_source.h"
#include "candide/track/propagation.h"
#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide::cli {

Runner add_train_command(CLI::App& app) {
  struct Options {
    std::string media, fits, status = "key,adapted", output, model;
    double variance = 0.95;
    FrameChoice choice;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("train", "Train the texture model and the AAM gradient from fitted frames.");
  cmd->add_option("--media", o->media, "Video file or folder of images")->required();
  cmd->add_option("--fits", o->fits, "Per-frame CSV (from `candide track` or an export)")->required();
  cmd->add_option("--status", o->status,
                  "Which rows to train on (comma-separated statuses; the word unflagged leaves out the rows the review "
                  "check flagged)")
      ->capture_default_str();
  cmd->add_option("--review-flag", o->choice.review_flag, "With unflagged: the review distance above which a row is flagged")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--variance", o->variance, "Fraction of texture variance the PCA keeps")
      ->check(CLI::Range(0.5, 1.0))->capture_default_str();
  cmd->add_option("--model", o->model, "Candide-3 .wfm file");
  cmd->add_option("-o,--output", o->output, "Model folder to write")->required();
  return [o]() {
    choose_statuses(o->status, o->choice);
    const FrameTable table = read_frame_table(o->fits);
    const Model model = read_model_file(resolve_model_path(o->model));
    TrackerSettings settings;
    settings.free_units = table.au_codes;
    settings.variance_fraction = o->variance;
    TrackingModels models(model, settings);
    // The CSV's vertices were made under the person's σ (FITS.shape.json); train under it too.
    if (auto sigma = read_shape_sidecar(o->fits, model)) models.basis.set_shape_parameters(*sigma);
    auto source = open_frame_source(o->media);
    // Checked before any frame is decoded, so a table made for other media fails at once.
    const int frame_count = source->frame_count();
    check_fits_match_media(table, o->fits, frame_count, o->media);
    check_output(o->output, {o->media, o->fits}, "-o", OutputKind::folder);
    std::vector<cv::Mat> frames;
    std::vector<Eigen::VectorXd> fits;
    for (const auto& row : table.rows) {
      if (!o->choice.takes(row.status, row.frame, row.review) || row.b.size() == 0) continue;
      cv::Mat bgr;
      if (!source->read(row.frame, bgr)) {
        // An image of the folder that is damaged or of another size is named by the source.
        if (!source->read_problem().empty()) throw InputError(source->read_problem());
        throw InputError("Frame " + std::to_string(row.frame) + " of '" + o->media + "', named in '" + o->fits +
                         "', cannot be decoded.");
      }
      frames.push_back(to_gray(bgr));
      fits.push_back(row.b);
    }
    if (frames.empty()) throw InputError("No row of '" + o->fits + "' has the status " + o->status + ".");
    models.train(frames, fits);
    models.save(o->output);
    std::printf("trained on %s: %s, %.1f %% of the variance kept; AAM gradient %dx%d\n",
                counted(long(frames.size()), "frame").c_str(), counted(models.texture.mode_count(), "texture mode").c_str(),
                100 * models.texture.variance_kept(),
                int(models.gradient.G().rows()), int(models.gradient.G().cols()));
    std::cout << "wrote " << o->output << "/{texture.bin,aam.bin,models.json}\n";
    return 0;
  };
}

}  // namespace candide::cli
