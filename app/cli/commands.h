#pragma once
// Each subcommand registers itself on the CLI11 app and returns the function that runs it.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "candide/model/model.h"

namespace candide::cli {

using Runner = std::function<int()>;

// Registration functions, one per subcommand file.
Runner add_model_command(CLI::App& app);
Runner add_fit_command(CLI::App& app);
Runner add_fit_shape_command(CLI::App& app);
Runner add_track_command(CLI::App& app);
Runner add_train_command(CLI::App& app);
Runner add_render_command(CLI::App& app);
Runner add_compare_command(CLI::App& app);
Runner add_export_command(CLI::App& app);
Runner add_gui_command(CLI::App& app);
Runner add_eval_command(CLI::App& app);
Runner add_synth_command(CLI::App& app);
Runner add_bench_command(CLI::App& app);

// The model path: --model if given, else $CANDIDE_MODEL, else the set-up's assets copy.
std::string resolve_model_path(const std::string& option);

// Writes `bgr` with the wireframe of `points` drawn over it (headless, the scene renderer).
void write_overlay_png(const std::string& path, const cv::Mat& bgr, const Model& model, const Eigen::Matrix2Xd& points);

}  // namespace candide::cli
