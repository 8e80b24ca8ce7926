#include "candide/project/project_frames.h"

#include <cstdio>

#include "candide/adapt/exhaustive_search_names.h"
#include "candide/geometry/fit.h"

namespace candide {

FrameRecord record_from_project_frame(const ProjectFrame& pf, const ShapeBasis& basis) {
  FrameRecord r;
  r.frame = pf.frame;
  r.status = pf.status;
  r.source = pf.source;
  r.error = pf.error;
  r.review = pf.review;
  r.lost_threshold = pf.lost_threshold;
  if (pf.has_fit) r.b = fit_to_parameters(pf.fit, basis);
  return r;
}

ProjectFrame project_frame_from_record(const FrameRecord& r, const ShapeBasis& basis) {
  ProjectFrame pf;
  pf.frame = r.frame;
  pf.status = r.status;
  pf.source = r.source;
  pf.error = r.error;
  pf.review = r.review;
  pf.lost_threshold = r.lost_threshold;
  pf.has_fit = r.b.size() > 0;
  if (!pf.has_fit) return pf;  // a lost frame the track gave no fit
  pf.fit = parameters_to_fit(r.b, basis);
  pf.fit.su.clear();  // project-wide (Project::sigma)
  return pf;
}

std::map<std::string, double> project_sigma(const ShapeBasis& basis) {
  std::map<std::string, double> out;
  const Eigen::VectorXd& sigma = basis.shape_parameters();
  for (int j = 0; j < sigma.size(); ++j)
    if (sigma[j] != 0) out[basis.model().shape_units[j].name] = sigma[j];
  return out;
}

ProjectAdapter project_adapter(const TrackerSettings& settings) {
  ProjectAdapter a;
  a.method = settings.method;
  a.error = to_string(settings.error);
  a.search = exhaustive_settings_name(settings.exhaustive);
  a.free_units = settings.free_units;
  a.features = settings.decoupled.features;
  a.ransac_iterations = settings.decoupled.ransac_iterations;
  a.ransac_threshold_px = settings.decoupled.threshold_px;
  a.texture_term = settings.decoupled.texture_term;
  return a;
}

void apply_project_adapter(const ProjectAdapter& adapter, TrackerSettings& settings) {
  settings.method = adapter.method;
  settings.error = error_kind_from_string(adapter.error);
  settings.exhaustive = exhaustive_settings_named(adapter.search);
  settings.decoupled.features = adapter.features;
  settings.decoupled.ransac_iterations = adapter.ransac_iterations;
  settings.decoupled.threshold_px = adapter.ransac_threshold_px;
  settings.decoupled.texture_term = adapter.texture_term;
  if (!adapter.free_units.empty()) settings.free_units = adapter.free_units;
}

std::string frame_file_name(int frame, const std::string& extension) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d", frame);
  return name + extension;
}

}  // namespace candide
