#include "candide/fit/landmark_start.h"

#include <cmath>
#include <cstdio>

#include "candide/model/ibug68_mapping.h"
#include "candide/fit/landmark_fit.h"
#include "candide/io/landmark_file.h"
#include "candide/util/input_error.h"

namespace candide {

ShapeMode shape_mode_from_string(const std::string& text) {
  if (text == "fit") return ShapeMode::fit;
  if (text == "fixed") return ShapeMode::fixed;
  throw InputError("--shape wants fit or fixed, got '" + text + "'.");
}

LandmarkStart start_from_landmark_files(const ShapeBasis& basis, const std::vector<std::string>& paths, ShapeMode mode) {
  if (paths.empty()) throw InputError("No landmark file was given.");
  std::vector<LandmarkFrame> frames;
  bool ibug = false;
  for (size_t i = 0; i < paths.size(); ++i) {
    const FaceLandmarks f = read_face_landmarks(paths[i], basis.vertex_count());  // read and checked in io
    if (i == 0) ibug = f.ibug68;
    if (f.ibug68 != ibug)
      throw InputError("The landmark file '" + paths[i] + "' has " + std::to_string(f.points.cols()) + " points, but '" +
                       paths[0] + "' has " + std::to_string(frames[0].points.cols()) +
                       "; the files of one shape fit must all be of one kind.");
    LandmarkFrame frame;
    frame.points = f.points;
    frames.push_back(std::move(frame));
  }
  ShapeFitSettings settings;
  if (ibug) settings.blend = ibug68_blend_matrix(basis.vertex_count());
  LandmarkStart start;
  start.sigma = basis.shape_parameters();
  auto in_file = [&](size_t i, const InputError& e) {  // a fit's complaint, named by its file
    std::string why = e.what();
    if (!why.empty()) why[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(why[0])));
    return InputError("Fitting the landmark file '" + paths[i] + "': " + why);
  };
  if (mode == ShapeMode::fixed) {
    double sum = 0, weight = 0;
    for (size_t i = 0; i < frames.size(); ++i) {
      LandmarkFitResult r;
      try {
        r = ibug ? fit_blended_landmarks(basis, *settings.blend, frames[i].points) : fit_landmarks(basis, frames[i].points);
      } catch (const InputError& e) {
        throw in_file(i, e);
      }
      start.fits.push_back(parameters_to_fit(r.b, basis));
      sum += r.rms * r.rms * frames[i].points.cols();
      weight += frames[i].points.cols();
    }
    start.rms = std::sqrt(sum / weight);
    return start;
  }
  ShapeFitResult r;
  try {
    r = fit_shape_to_frames(basis, frames, settings);
  } catch (const InputError& e) {
    throw in_file(0, e);
  }
  ShapeBasis person = basis;
  person.set_shape_parameters(r.sigma);
  for (const Eigen::VectorXd& b : r.b) start.fits.push_back(parameters_to_fit(b, person));
  start.sigma = r.sigma;
  start.solved_units = r.solved_units;
  start.rms = r.rms;
  for (int j : r.units_at_bound) {
    char value[32];
    std::snprintf(value, sizeof value, "%g", r.sigma[j]);
    start.warnings.push_back("The shape unit '" + basis.model().shape_units[j].name + "' fitted to " +
                             (paths.size() == 1 ? "'" + paths[0] + "'" : std::to_string(paths.size()) + " landmark files") +
                             " ended at its bound " + value + ": the points may be misplaced or not of one face.");
  }
  return start;
}

}  // namespace candide
