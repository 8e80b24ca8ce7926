#include "candide/track/tracking_models.h"

#include <algorithm>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/io/atomic_file.h"
#include "candide/io/gradient_file.h"
#include "candide/io/texture_model_file.h"
#include "candide/util/input_error.h"

namespace candide {

// Defined with the decoupled adapter; returns null when it is not built in.
std::unique_ptr<Adapter> make_decoupled_adapter(TextureError& error, const TrackerSettings& settings);

TrackingModels::TrackingModels(const Model& model, const TrackerSettings& s)
    : basis(model, s.free_units), image(model, s.texture), settings(s) {}

void TrackingModels::train(const std::vector<cv::Mat>& gray_frames, const std::vector<Eigen::VectorXd>& fits,
                           int max_gradient_frames) {
  if (gray_frames.empty() || gray_frames.size() != fits.size())
    throw InputError("Training needs at least one frame with its fit.");
  std::vector<Eigen::VectorXf> samples;
  samples.reserve(fits.size());
  for (size_t k = 0; k < fits.size(); ++k) {
    Eigen::VectorXf x;
    Eigen::Matrix2Xd points = project_parameters(fits[k], basis);
    if (image.warp(gray_frames[k], points, x)) samples.push_back(x);
  }
  if (samples.empty()) throw InputError("None of the training frames has texture under its fit.");
  texture = TextureModel::train(samples, settings.variance_fraction);
  texture.settings = settings.texture;
  std::vector<cv::Mat> g_frames;
  std::vector<Eigen::VectorXd> g_fits;
  const size_t n = fits.size(), m = std::min<size_t>(n, size_t(std::max(1, max_gradient_frames)));
  for (size_t k = 0; k < m; ++k) {
    const size_t i = (k * n) / m;
    g_frames.push_back(gray_frames[i]);
    g_fits.push_back(fits[i]);
  }
  TextureError error(basis, image, texture);
  gradient = GradientMatrix::train(error, g_frames, g_fits);
}

void TrackingModels::save(const std::string& dir) const {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("Cannot create the model folder '" + dir + "': " + ec.message() + ".");
  save_texture_model(dir + "/texture.bin", texture);
  save_gradient_matrix(dir + "/aam.bin", gradient.G());
  nlohmann::json j = {{"format", "candide-tracking-models"},
                      {"version", 1},
                      {"free_units", basis.unit_codes()},
                      {"texture_width", settings.texture.width},
                      {"texture_height", settings.texture.height},
                      {"photometric_normalization", settings.texture.photometric_normalization},
                      {"texture_modes", texture.mode_count()},
                      {"variance_kept", texture.variance_kept()},
                      {"training_size", texture.training_size()}};
  write_file_atomically(dir + "/models.json", j.dump(2) + "\n");
}

void TrackingModels::load(const std::string& dir) {
  const std::string meta_path = dir + "/models.json";
  nlohmann::json j = nlohmann::json::parse(read_text_file(meta_path, "model description"), nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != "candide-tracking-models")
    throw InputError("'" + meta_path + "' is not a Candide model description.");
  std::vector<std::string> units;
  if (j.contains("free_units") && j["free_units"].is_array())
    for (const auto& u : j["free_units"])
      if (u.is_string()) units.push_back(u.get<std::string>());
  // Units are matched by name, not by position: a table whose AU columns came in another
  // order trains the same units, and its gradient's columns are put in this run's order.
  const std::vector<std::string>& ours = basis.unit_codes();
  std::vector<int> column_of(ours.size(), -1);
  for (size_t i = 0; i < ours.size(); ++i)
    for (size_t k = 0; k < units.size(); ++k)
      if (same_unit_name(ours[i], units[k])) column_of[i] = static_cast<int>(k);
  const bool same_set = units.size() == ours.size() &&
                        std::find(column_of.begin(), column_of.end(), -1) == column_of.end();
  if (!same_set)
    throw InputError("The models in '" + dir + "' were trained for other free units than this run's.");
  TextureModel t = load_texture_model(dir + "/texture.bin");
  if (t.size() != image.pixel_count() || t.settings.width != image.settings().width ||
      t.settings.height != image.settings().height)
    throw InputError("The texture model in '" + dir + "' was trained for another normalised-image size.");
  const Eigen::MatrixXf G = load_gradient_matrix(dir + "/aam.bin");
  if (G.rows() != t.size() || G.cols() != kPoseParams + basis.free_count())
    throw InputError("The AAM gradient in '" + dir + "' does not match its texture model.");
  Eigen::MatrixXf reordered = G;
  for (size_t i = 0; i < column_of.size(); ++i)
    reordered.col(kPoseParams + static_cast<int>(i)) = G.col(kPoseParams + column_of[i]);
  GradientMatrix g;
  g.set(reordered);
  texture = std::move(t);
  gradient = std::move(g);
}

std::unique_ptr<Adapter> TrackingModels::make_adapter(TextureError& error) const {
  switch (settings.method) {
    case Method::exhaustive: {
      ExhaustiveSettings s = settings.exhaustive;
      s.error = settings.error;
      return std::make_unique<ExhaustiveSearch>(error, s);
    }
    case Method::aam: return std::make_unique<DirectedSearch>(error, gradient, settings.directed);
    case Method::decoupled:
      if (auto a = make_decoupled_adapter(error, settings)) return a;
      throw InputError("The decoupled adapter is not available in this build.");
  }
  throw InputError("Unknown adapter.");
}

}  // namespace candide
