#include "candide/io/shape_sidecar.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "candide/geometry/fit.h"
#include "candide/io/atomic_file.h"
#include "candide/io/fit_json.h"
#include "candide/util/input_error.h"

namespace candide {

std::string shape_sidecar_path(const std::string& csv_path) {
  const std::string ext = ".csv";
  if (csv_path.size() > ext.size() && csv_path.compare(csv_path.size() - ext.size(), ext.size(), ext) == 0)
    return csv_path.substr(0, csv_path.size() - ext.size()) + ".shape.json";
  return csv_path + ".shape.json";
}

void write_shape_sidecar(const std::string& csv_path, const Eigen::VectorXd& sigma, const Model& model) {
  const std::string path = shape_sidecar_path(csv_path);
  nlohmann::json j;
  j["su"] = nlohmann::json::object();
  for (int k = 0; k < sigma.size(); ++k) {
    if (!std::isfinite(sigma[k]))
      throw InputError("Cannot write '" + path + "': the shape unit '" + model.shape_units[k].name + "' is not finite.");
    j["su"][model.shape_units[k].name] = sigma[k];
  }
  write_file_atomically(path, j.dump(2) + "\n");
}

void write_frame_table_with_shape(const std::string& csv_path, const FrameTable& table, const ShapeBasis& basis) {
  write_frame_table(csv_path, table, basis);
  write_shape_sidecar(csv_path, basis.shape_parameters(), basis.model());
}

std::optional<Eigen::VectorXd> read_shape_sidecar(const std::string& csv_path, const Model& model) {
  const std::string path = shape_sidecar_path(csv_path);
  if (!std::filesystem::exists(path)) return std::nullopt;
  const std::string text = read_text_file(path, "shape file");
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object() || !j.contains("su"))
    throw InputError("The shape file '" + path + "' is not a JSON object with an 'su' object of shape units.");
  // The fit reader checks the numbers; the units are checked against the model by name.
  nlohmann::json as_fit = {{"rotation_deg", {0, 0, 0}}, {"translation_px", {0, 0}}, {"scale", 1}, {"su", j.at("su")}};
  const Fit fit = fit_from_json(as_fit, path);
  return shape_parameters_of(fit.su, model, path);
}

}  // namespace candide
