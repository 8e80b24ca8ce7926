#include "candide/eval/ground_truth_sequence.h"

#include <filesystem>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/io/atomic_file.h"
#include "candide/track/frame_source.h"
#include "candide/util/input_error.h"

namespace candide {

namespace fs = std::filesystem;

Eigen::VectorXd shape_units_from_settings(const nlohmann::json& settings, const Model& model, const std::string& where) {
  const nlohmann::json* su = nullptr;
  if (settings.contains("fit") && settings["fit"].is_object() && settings["fit"].contains("su"))
    su = &settings["fit"]["su"];
  else if (settings.contains("su"))
    su = &settings["su"];
  Fit fit;
  if (su) {
    if (!su->is_object()) throw InputError("The shape units in '" + where + "' are not an object of unit names and values.");
    for (const auto& [name, value] : su->items()) {
      if (!value.is_number())
        throw InputError("The shape unit '" + name + "' in '" + where + "' does not have a number as its value.");
      fit.su[name] = value.get<double>();
    }
  }
  try {
    return shape_parameters_of(fit, model);
  } catch (const InputError& e) {
    throw InputError("'" + where + "': " + e.what());
  }
}

GroundTruthSequence read_ground_truth_sequence(const std::string& dir, const Model& model, double vertex_tolerance_px) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError("The sequence folder '" + dir + "' does not exist.");
  GroundTruthSequence s;
  s.dir = dir;
  s.frames_dir = (fs::path(dir) / "frames").string();
  const std::string truth_path = (fs::path(dir) / "truth.csv").string();
  const std::string settings_path = (fs::path(dir) / "synth.json").string();
  if (!fs::is_directory(s.frames_dir, ec))
    throw InputError("The sequence folder '" + dir + "' has no frames/ folder (make it with candide synth).");
  if (!fs::exists(truth_path, ec))
    throw InputError("The sequence folder '" + dir + "' has no truth.csv (make it with candide synth).");
  if (!fs::exists(settings_path, ec))
    throw InputError("The sequence folder '" + dir + "' has no synth.json (make it with candide synth).");

  s.settings = nlohmann::json::parse(read_text_file(settings_path, "sequence settings"), nullptr, false);
  if (s.settings.is_discarded() || !s.settings.is_object())
    throw InputError("The settings file '" + settings_path + "' is not a JSON object.");
  s.sigma = shape_units_from_settings(s.settings, model, settings_path);

  s.truth = read_frame_table(truth_path);
  const auto fail = [&](const std::string& what) { throw InputError("The ground truth '" + truth_path + "' " + what + "."); };
  if (s.truth.rows.empty()) fail("has no frames");
  std::unique_ptr<ShapeBasis> basis;
  try {
    basis = std::make_unique<ShapeBasis>(model, s.truth.au_codes);
  } catch (const InputError& e) {
    fail(std::string("names animation units the model cannot give: ") + e.what());
  }
  basis->set_shape_parameters(s.sigma);
  const int dim = kPoseParams + basis->free_count();
  for (int f = 0; f < s.frame_count(); ++f) {
    const FrameRecord& row = s.truth.rows[f];
    if (row.frame != f)
      fail("skips from frame " + std::to_string(f - 1) + " to frame " + std::to_string(row.frame) +
           "; it needs one row per frame from 0");
    if (row.status == FrameStatus::none || row.b.size() != dim || s.truth.vertices[f].cols() != model.vertex_count())
      fail("has no complete fit for frame " + std::to_string(f));
    const double off = (project_parameters(row.b, *basis) - s.truth.vertices[f]).colwise().norm().maxCoeff();
    if (!(off <= vertex_tolerance_px)) {
      char num[32];
      std::snprintf(num, sizeof num, "%.3g", off);
      fail("has vertices at frame " + std::to_string(f) + " up to " + num +
           " px from the projection of its parameters under the shape units of synth.json, so the two do not belong together");
    }
  }
  auto source = open_frame_source(s.frames_dir);
  if (source->frame_count() != s.frame_count())
    throw InputError("The sequence folder '" + dir + "' has " + std::to_string(source->frame_count()) +
                     " images in frames/ but truth.csv describes " + std::to_string(s.frame_count()) + " frames.");
  return s;
}

}  // namespace candide
