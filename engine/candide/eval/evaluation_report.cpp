#include "candide/eval/evaluation_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "candide/eval/start_errors.h"
#include "candide/fit/shape_from_landmarks.h"
#include "candide/io/atomic_file.h"
#include "candide/util/input_error.h"

namespace candide {

namespace {

// Six significant digits: far below any error worth reading, short enough to diff. A value
// that is not finite is written as an empty cell (the run never produces one; see run()).
std::string number(double v, const char* format = "%.6g") {
  if (!std::isfinite(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

nlohmann::json stats_json(const Statistics& s) {
  return {{"mean", s.mean}, {"median", s.median}, {"max", s.max}, {"worst_frame", s.worst_frame}};
}

// The start's errors at frame 0: as its path made it (when the model is known) and as the
// tracks start from it (when a method ran), each with what it is.
struct NamedStartError {
  std::string key, label, statement;
  StartError error;
};
std::vector<NamedStartError> start_errors_of(const EvaluationReport& r) {
  std::vector<NamedStartError> out;
  const EvaluationStart& start = r.settings->start;
  if (r.model)
    out.push_back({"as_made", "as made", "the start as its path made it, before any refinement (track --detect without a trained model)",
                   start_error(*r.sequence, *r.model, start.b, start.sigma)});
  if (!r.runs.empty())
    out.push_back({"tracked_from", "tracked from",
                   start.refined ? "the fit every track starts from: the start refined by the exhaustive search (Eq. 4) "
                                  "against the texture model trained at the true fits"
                                : "the fit every track starts from (the start itself: nothing refines it)",
                   start_error(*r.sequence, r.runs.front().errors[0])});
  return out;
}

// "max (frame N)" of a statistic.
std::string max_at(const Statistics& s, const char* format) {
  return number(s.max, format) + (s.worst_frame >= 0 ? " (frame " + std::to_string(s.worst_frame) + ")" : "");
}

std::vector<std::string> names_of(const EvaluationReport& r) { return parameter_names(r.sequence->truth.au_codes); }

}  // namespace

void write_errors_csv(const std::string& path, const EvaluationReport& report) {
  const std::vector<std::string> names = names_of(report);
  std::string out = "frame,method,status,evaluations,ms,vertex_px";
  for (const auto& n : names) out += "," + n;
  out += "\n";
  const int n = report.sequence->frame_count();
  for (int f = 0; f < n; ++f)
    for (const MethodRun& run : report.runs) {
      const FrameErrors& e = run.errors[f];
      out += std::to_string(f) + "," + to_string(run.method) + "," + to_string(e.status) + "," + std::to_string(e.evaluations) +
             "," + number(e.ms, "%.4f") + "," + number(e.vertex_px);
      for (int i = 0; i < e.abs_error.size(); ++i) out += "," + number(e.abs_error[i]);
      out += "\n";
    }
  write_file_atomically(path, out);
}

// Which exhaustive search ran: §5.1 as the paper wrote it, or followed by our finer levels.
std::string search_text(const ExhaustiveSettings& s) {
  if (s.fine_levels <= 0) return "§5.1 as written, N = " + std::to_string(s.values);
  return "§5.1 with N = " + std::to_string(s.values) + ", then " + std::to_string(s.fine_levels) +
         " coarse-to-fine levels";
}

// The start, in one sentence for summary.md and summary.json.
std::string start_text(const EvaluationStart& s) {
  switch (s.kind) {
    case StartKind::truth: return "truth: every method starts from the true fit of frame 0, under the true shape units";
    case StartKind::landmarks:
      return "landmarks: frame 0's true 113 vertices written as '" + s.landmark_file +
             "' and read back through --init-landmarks, which fits the shape units with the pose and the AUs, "
             "refined by the exhaustive search with Eq. 4 against the trained texture model";
    case StartKind::detect:
      return "detect: the start of track --detect (" + std::string(to_string(s.detector)) + ") on frame 0 fits the pose, the AUs and the shape "
             "units (to the landmarks of " + std::to_string(s.shape_frames) + " frame" + (s.shape_frames == 1 ? "" : "s") +
             "), refined by the exhaustive search with Eq. 4 against the trained texture model";
    case StartKind::haar:
      return "haar: OpenCV's Haar face box on frame 0 places the mean shape (shape units 0), refined by the "
             "exhaustive search with Eq. 4 against the trained texture model";
  }
  return "";
}

std::string summary_json(const EvaluationReport& report) {
  const std::vector<std::string> names = names_of(report);
  const TrainingStatement& t = *report.training;
  nlohmann::json units = nlohmann::json::object();
  for (size_t i = 0; i < names.size(); ++i) units[names[i]] = parameter_unit(int(i));
  nlohmann::json sigma = nlohmann::json::object();
  for (size_t i = 0; i < t.shape_unit_names.size(); ++i) sigma[t.shape_unit_names[i]] = t.shape_unit_values[i];
  nlohmann::json j = {
      {"format", "candide-eval-summary"},
      {"version", 1},
      {"sequence", report.sequence->dir},
      {"frames", report.sequence->frame_count()},
      {"error_function", to_string(report.settings->tracker.error)},
      {"exhaustive_search", search_text(report.settings->tracker.exhaustive)},
      {"start", to_string(report.settings->start.kind)},
      {"start_statement", start_text(report.settings->start)},
      {"statistics_over", "the frames each method fitted: 1 to " + std::to_string(report.sequence->frame_count() - 1) +
                              " (frame 0 is the start)"},
      {"parameters", names},
      {"units", units},
      {"training",
       {{"frames", {0, t.frame_count - 1}},
        {"frame_count", t.frame_count},
        {"texture_modes", t.texture_modes},
        {"variance_fraction", t.variance_fraction},
        {"variance_kept", t.variance_kept},
        {"gradient_frames", t.gradient_frames},
        {"shape_units", sigma},
        {"statement", t.text()}}},
      {"figures", report.figures},
  };
  if (!report.figure_note.empty()) j["figure_note"] = report.figure_note;
  const Eigen::VectorXd& start_sigma = report.settings->start.sigma;
  if (report.model && start_sigma.size() == report.sequence->sigma.size() && start_sigma.size() > 0) {
    // The units a frontal start cannot see (depth only) are stated apart from the others.
    const Eigen::VectorXd e = (start_sigma - report.sequence->sigma).cwiseAbs();
    const Model& model = *report.model;
    const std::vector<int> depth = depth_only_shape_units(model);
    double sum = 0, max = 0;
    int count = 0;
    nlohmann::json depth_errors = nlohmann::json::object();
    for (int u = 0; u < e.size(); ++u) {
      if (std::find(depth.begin(), depth.end(), u) != depth.end()) {
        depth_errors[model.shape_units[u].name] = e[u];
        continue;
      }
      sum += e[u];
      max = std::max(max, e[u]);
      ++count;
    }
    j["start_shape_unit_error"] = {{"mean", count ? sum / count : 0.0}, {"max", max}, {"over", "the units that move points in the image plane"},
                                   {"depth_only_units", depth_errors}};
  }
  j["start_errors"] = nlohmann::json::object();
  for (const NamedStartError& s : start_errors_of(report)) {
    nlohmann::json errors = nlohmann::json::object();
    for (size_t i = 0; i < names.size(); ++i) errors[names[i]] = s.error.errors.abs_error[i];
    j["start_errors"][s.key] = {{"frame", 0},
                                {"statement", s.statement},
                                {"errors", errors},
                                {"vertex_px", s.error.errors.vertex_px},
                                {"vertex_fraction_of_eye_distance", s.error.vertex_fraction}};
  }
  j["method_order"] = nlohmann::json::array();
  j["methods"] = nlohmann::json::object();
  for (const MethodRun& run : report.runs) {
    const MethodSummary& m = run.summary;
    nlohmann::json errors = nlohmann::json::object();
    for (size_t i = 0; i < names.size(); ++i) errors[names[i]] = stats_json(m.parameters[i]);
    errors["vertex_px"] = stats_json(m.vertex_px);
    j["method_order"].push_back(to_string(run.method));
    j["methods"][to_string(run.method)] = {{"frames", m.frames},
                                {"lost_count", m.lost_frames.size()},
                                {"lost_frames", m.lost_frames},
                                {"evaluations_per_frame", m.evaluations_per_frame},
                                {"ms_per_frame", m.ms_per_frame},
                                {"stops", run.stops},
                                {"errors", errors},
                                {"frame0_vertex_px", run.relative.frame0_px},
                                {"frame0_vertex_fraction_of_eye_distance", run.relative.frame0_fraction},
                                {"vertex_fraction_of_eye_distance", stats_json(run.relative.fraction)},
                                {"share_of_frames_above_threshold", run.relative.share_above},
                                {"threshold_fraction_of_eye_distance", run.relative.threshold}};
  }
  return j.dump(2) + "\n";
}

std::string summary_markdown(const EvaluationReport& report) {
  const std::vector<std::string> names = names_of(report);
  const int n = report.sequence->frame_count();
  std::string md = "# Evaluation of `" + report.sequence->dir + "`\n\n";
  md += std::to_string(n) + " frames. Start: " + start_text(report.settings->start) + "; every method tracks frames 1–" +
        std::to_string(n - 1) + " and the statistics are over those frames. The exhaustive search minimises " +
        (report.settings->tracker.error == ErrorKind::pca ? std::string("Eq. 4") : std::string("Eq. 7")) + " (" +
        search_text(report.settings->tracker.exhaustive) + "); a lost frame is counted, and the track re-detects on the next frames and goes on from the first "
        "accepted detection, as `candide track` does (the frames between are lost with no fit, not measured).\n\n";
  md += "## Training\n\n" + report.training->text() + "\n\n";
  const std::vector<NamedStartError> starts = start_errors_of(report);
  if (!starts.empty()) {
    md += "## The start's errors at frame 0\n\n";
    for (const NamedStartError& s : starts) md += "- " + s.label + ": " + s.statement + ".\n";
    md += "\n| start |";
    for (const auto& name : names) md += " " + name + " |";
    md += " vertices (px) | vertices (d) |\n| --- |";
    for (size_t i = 0; i < names.size() + 2; ++i) md += " --- |";
    md += "\n";
    for (const NamedStartError& s : starts) {
      md += "| " + s.label + " |";
      for (int i = 0; i < s.error.errors.abs_error.size(); ++i) md += " " + number(s.error.errors.abs_error[i], "%.3f") + " |";
      md += " " + number(s.error.errors.vertex_px, "%.3f") + " | " + number(s.error.vertex_fraction, "%.4f") + " |\n";
    }
    md += "\n(Absolute errors: rotations in degrees, translations in px, the scale in px per model unit, AUs in "
          "their own units; d: frame 0's eye-centre distance.)\n\n";
  }
  md += "## Per method\n\n| method | frames fitted | lost frames | evaluations per frame | ms per frame | mean vertex error (px) |\n"
        "| --- | --- | --- | --- | --- | --- |\n";
  for (const MethodRun& run : report.runs) {
    const MethodSummary& m = run.summary;
    md += std::string("| ") + to_string(run.method) + " | " + std::to_string(m.frames) + " | " + std::to_string(m.lost_frames.size()) + " | " +
          number(m.evaluations_per_frame, "%.0f") + " | " + number(m.ms_per_frame, "%.2f") + " | " +
          number(m.vertex_px.mean, "%.3f") + " |\n";
  }
  md += "\n## Vertex errors from the start, against the eye-centre distance d (the mean of each eye's vertices)\n\n"
        "| method | frame 0 (px) | frame 0 (d) | mean (px) | mean (d) | median (d) | max (d) | worst frame | frames above 0.1 d |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const MethodRun& run : report.runs) {
    const RelativeErrors& r = run.relative;
    md += std::string("| ") + to_string(run.method) + " | " + number(r.frame0_px, "%.3f") + " | " + number(r.frame0_fraction, "%.4f") + " | " +
          number(r.px.mean, "%.3f") + " | " + number(r.fraction.mean, "%.4f") + " | " + number(r.fraction.median, "%.4f") +
          " | " + number(r.fraction.max, "%.4f") + " | " + std::to_string(r.fraction.worst_frame) + " | " +
          number(100 * r.share_above, "%.1f") + " % |\n";
  }
  md += "\n## Absolute error per parameter: mean / median / max (its frame)\n\n| parameter | unit |";
  for (const MethodRun& run : report.runs) md += std::string(" ") + to_string(run.method) + " |";
  md += "\n| --- | --- |";
  for (size_t k = 0; k < report.runs.size(); ++k) md += " --- |";
  md += "\n";
  const auto row = [&](const std::string& name, const std::string& unit, auto stats_of) {
    md += "| " + name + " | " + unit + " |";
    for (const MethodRun& run : report.runs) {
      const Statistics& s = stats_of(run.summary);
      md += " " + number(s.mean, "%.3f") + " / " + number(s.median, "%.3f") + " / " + max_at(s, "%.3f") + " |";
    }
    md += "\n";
  };
  for (size_t i = 0; i < names.size(); ++i)
    row(names[i], parameter_unit(int(i)), [i](const MethodSummary& m) -> const Statistics& { return m.parameters[i]; });
  row("vertices", "px", [](const MethodSummary& m) -> const Statistics& { return m.vertex_px; });
  md += "\n";
  if (!report.figures.empty()) {
    md += "## Figures\n\n";
    for (const auto& f : report.figures) md += "![" + f + "](" + f + ")\n\n";
  } else if (!report.figure_note.empty()) {
    md += "No figures: " + report.figure_note + "\n";
  }
  return md;
}

void write_report_tables(const std::string& dir, const EvaluationReport& report) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("Cannot create the report folder '" + dir + "': " + ec.message() + ".");
  write_errors_csv(dir + "/errors.csv", report);
  write_file_atomically(dir + "/summary.json", summary_json(report));
  write_file_atomically(dir + "/summary.md", summary_markdown(report));
}

}  // namespace candide
