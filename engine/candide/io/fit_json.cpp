#include "candide/io/fit_json.h"

#include <cmath>
#include <cstdio>

#include "candide/io/atomic_file.h"
#include "candide/util/input_error.h"

namespace candide {

nlohmann::json fit_to_json(const Fit& fit) {
  nlohmann::json j;
  j["rotation_deg"] = {fit.pose.rx, fit.pose.ry, fit.pose.rz};
  j["translation_px"] = {fit.pose.tx, fit.pose.ty};
  j["scale"] = fit.pose.scale;
  j["au"] = nlohmann::json::object();
  for (const auto& [k, v] : fit.au) j["au"][k] = v;
  j["su"] = nlohmann::json::object();
  for (const auto& [k, v] : fit.su) j["su"][k] = v;
  return j;
}

// No fit value is anywhere near this (pixels, degrees, unit amounts); a larger one is damage,
// and would overflow to inf or NaN once projected (a scale of 1e300 times a vertex).
constexpr double kMaxMagnitude = 1e6;

static double number_at(const nlohmann::json& j, const std::string& where, const std::string& field) {
  if (!j.is_number()) throw InputError("In '" + where + "', '" + field + "' must be a number.");
  double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError("In '" + where + "', '" + field + "' is not finite.");
  if (std::abs(v) > kMaxMagnitude) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    throw InputError("In '" + where + "', '" + field + "' is " + text + ", beyond any fit (at most 1e6 in size).");
  }
  return v;
}

static void read_array(const nlohmann::json& j, const std::string& where, const char* field, size_t n, double* out) {
  if (!j.contains(field)) throw InputError("The fit '" + where + "' has no '" + field + "'.");
  const auto& a = j.at(field);
  if (!a.is_array() || a.size() != n)
    throw InputError("In '" + where + "', '" + field + "' must be an array of " + std::to_string(n) + " numbers.");
  for (size_t i = 0; i < n; ++i) out[i] = number_at(a[i], where, field);
}

static void read_units(const nlohmann::json& j, const std::string& where, const char* field,
                       std::map<std::string, double>& out) {
  if (!j.contains(field)) return;
  const auto& o = j.at(field);
  if (!o.is_object()) throw InputError("In '" + where + "', '" + field + "' must be an object of unit: value.");
  for (auto it = o.begin(); it != o.end(); ++it) out[it.key()] = number_at(it.value(), where, std::string(field) + "." + it.key());
}

Fit fit_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InputError("The fit '" + where + "' must be a JSON object.");
  Fit fit;
  double r[3], t[2];
  read_array(j, where, "rotation_deg", 3, r);
  read_array(j, where, "translation_px", 2, t);
  fit.pose = Pose{r[0], r[1], r[2], t[0], t[1], 1.0};
  if (!j.contains("scale")) throw InputError("The fit '" + where + "' has no 'scale'.");
  fit.pose.scale = number_at(j.at("scale"), where, "scale");
  if (fit.pose.scale <= 0) throw InputError("In '" + where + "', 'scale' must be positive.");
  read_units(j, where, "au", fit.au);
  read_units(j, where, "su", fit.su);
  return fit;
}

Fit read_fit_file(const std::string& path) {
  const std::string text = read_text_file(path, "fit file");
  nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError("The fit file '" + path + "' is not valid JSON.");
  return fit_from_json(j, path);
}

void write_fit_file(const std::string& path, const Fit& fit) {
  // nlohmann writes NaN and inf as null, which no reader takes back: refuse them here.
  auto refuse = [&](const std::string& what) {
    throw InputError("Cannot write the fit '" + path + "': " + what + " is not finite.");
  };
  const Pose& p = fit.pose;
  for (double v : {p.rx, p.ry, p.rz})
    if (!std::isfinite(v)) refuse("the rotation");
  for (double v : {p.tx, p.ty})
    if (!std::isfinite(v)) refuse("the translation");
  if (!std::isfinite(p.scale)) refuse("the scale");
  for (const auto* units : {&fit.au, &fit.su})
    for (const auto& [name, v] : *units)
      if (!std::isfinite(v)) refuse("the value of '" + name + "'");
  write_file_atomically(path, fit_to_json(fit).dump(2) + "\n");
}

}  // namespace candide
