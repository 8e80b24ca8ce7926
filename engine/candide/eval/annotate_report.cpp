#include "candide/eval/annotate_report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "candide/io/atomic_file.h"
#include "candide/util/input_error.h"

namespace candide {

namespace {

// A finite number for JSON (null when not), rounded for reading.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(std::round(v * 1e6) / 1e6) : nlohmann::json(nullptr); }

std::string text(double v, const char* format = "%.4f") {
  if (!std::isfinite(v)) return "none";
  char buf[40];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

const AnnotationRun* find_run(const AnnotationReport& r, const std::string& tool, AnnotationPick pick) {
  for (const AnnotationRun& run : r.runs)
    if (run.tool == tool && run.pick == pick) return &run;
  return nullptr;
}

std::string csv(const AnnotationReport& report) {
  std::string out = "tool,pick,corrections,looks,frame,corrected,worst_d,mean_d,above_target,unannotated,cpu_seconds,frames_tracked\n";
  char row[320];
  for (const AnnotationRun& run : report.runs)
    for (const AnnotationStep& s : run.steps) {
      std::snprintf(row, sizeof row, "%s,%s,%d,%d,%d,%d,%s,%s,%d,%d,%.3f,%ld\n", run.tool.c_str(), to_string(run.pick),
                    s.corrections, s.looks, s.frame, s.corrected ? 1 : 0, text(s.errors.worst, "%.6g").c_str(),
                    text(s.errors.mean, "%.6g").c_str(), s.errors.above, s.errors.unannotated, s.cpu_seconds, s.frames_tracked);
      out += row;
    }
  return out;
}

// One block per run (gnuplot's `index`): corrections, worst, mean, after each correction
// (the looks between two corrections move nothing on this axis: the last state is kept).
std::string curve_data(const AnnotationReport& report) {
  std::string out;
  char row[120];
  for (const AnnotationRun& run : report.runs) {
    out += "# " + run.tool + " " + to_string(run.pick) + "\n";
    for (size_t i = 0; i < run.steps.size(); ++i) {
      const AnnotationStep& s = run.steps[i];
      if (i + 1 < run.steps.size() && run.steps[i + 1].corrections == s.corrections) continue;
      std::snprintf(row, sizeof row, "%d\t%s\t%s\n", s.corrections, text(s.errors.worst, "%.6g").c_str(),
                    text(s.errors.mean, "%.6g").c_str());
      out += row;
    }
    out += "\n\n";
  }
  return out;
}

std::string curve_script(const std::string& dir, const AnnotationReport& report) {
  const std::string data = gnuplot_string(dir + "/annotate_curve.tsv");
  std::string s = "# Drawn by candide eval --annotate; redraw with: gnuplot annotate_curve.gp\n";
  s += "set terminal pngcairo noenhanced size 1200,500\n";
  s += "set output " + gnuplot_string(dir + "/annotate_curve.png") + "\n";
  s += "set datafile separator '\\t'\nset datafile missing 'none'\nset grid\nset key top right\nset logscale y\n";
  s += "set xlabel 'corrections'\nset ylabel 'error (eye-centre distances d)'\n";
  char line[200];
  std::snprintf(line, sizeof line, "set multiplot layout 1,2 title %s\n",
                gnuplot_string(report.sequence + " (" + std::to_string(report.frames) + " frames)").c_str());
  s += line;
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c"};  // review, oracle, uniform
  for (int column : {2, 3}) {
    s += std::string("set title '") + (column == 2 ? "worst frame" : "mean over the frames") + "'\n";
    std::snprintf(line, sizeof line, "plot %g with lines lc rgb 'black' dt 3 title 'target'", report.limits.target);
    s += line;
    for (size_t k = 0; k < report.runs.size(); ++k) {
      const AnnotationRun& run = report.runs[k];
      std::snprintf(line, sizeof line, ", \\\n     %s index %zu using 1:%d with steps lw 1.5 lc rgb '%s' dt %d title %s",
                    data.c_str(), k, column, colours[static_cast<int>(run.pick)], run.tool == "candide" ? 1 : 2,
                    gnuplot_string(run.tool + " " + to_string(run.pick)).c_str());
      s += line;
    }
    s += "\n";
  }
  s += "unset multiplot\nunset output\n";
  return s;
}

nlohmann::json run_json(const AnnotationRun& run, int counted) {
  const AnnotationStep& end = run.last();
  return {{"tool", run.tool},
          {"pick", to_string(run.pick)},
          {"reached", run.reached},
          {"ended", run.ended},
          {"corrections", end.corrections},
          {"corrections_per_1000_frames", number(per_thousand(end.corrections, counted))},
          {"looks", end.looks},
          {"worst_d", number(end.errors.worst)},
          {"mean_d", number(end.errors.mean)},
          {"above_target", end.errors.above},
          {"start_worst_d", number(run.steps.front().errors.worst)},
          {"start_mean_d", number(run.steps.front().errors.mean)},
          {"cpu_seconds", number(end.cpu_seconds)},
          {"frames_tracked", end.frames_tracked}};
}

// Issue 27's two targets for the review pick, where the runs to judge them were made.
struct TargetCheck {
  std::string name, verdict;
  bool met = false;
};

std::vector<TargetCheck> target_checks(const AnnotationReport& r) {
  std::vector<TargetCheck> out;
  const AnnotationRun* review = find_run(r, "candide", AnnotationPick::review);
  if (!review) return out;
  const int ours = review->last().corrections;
  char buf[300];
  // The strictest baseline: the interpolation's fewest corrections over the picks run.
  const AnnotationRun* best = nullptr;
  for (AnnotationPick p : {AnnotationPick::review, AnnotationPick::oracle, AnnotationPick::uniform})
    if (const AnnotationRun* b = find_run(r, "interpolation", p))
      if (b->reached && (!best || b->last().corrections < best->last().corrections)) best = b;
  if (best) {
    TargetCheck c;
    c.name = "review ≤ 1/5 of the interpolation's corrections";
    c.met = review->reached && 5 * ours <= best->last().corrections;
    std::snprintf(buf, sizeof buf, "%s%d against the interpolation's %d (%s pick, its fewest): ratio %.3f", review->reached ? "" : "not reached after ",
                  ours, best->last().corrections, to_string(best->pick), double(ours) / std::max(1, best->last().corrections));
    c.verdict = buf;
    out.push_back(c);
  }
  if (const AnnotationRun* oracle = find_run(r, "candide", AnnotationPick::oracle)) {
    TargetCheck c;
    c.name = "review ≤ 1.5 × the oracle's corrections";
    const int o = oracle->last().corrections;
    c.met = review->reached && oracle->reached && 2 * ours <= 3 * o;
    std::snprintf(buf, sizeof buf, "%s%d against the oracle's %s%d: ratio %.3f", review->reached ? "" : "not reached after ", ours,
                  oracle->reached ? "" : "not reached after ", o, double(ours) / std::max(1, o));
    c.verdict = buf;
    out.push_back(c);
  }
  return out;
}

}  // namespace

double per_thousand(int corrections, int counted_frames) {
  return counted_frames > 0 ? 1000.0 * corrections / counted_frames : 0;
}

std::string annotation_summary_json(const AnnotationReport& r) {
  nlohmann::json j;
  j["sequence"] = r.sequence;
  j["frames"] = r.frames;
  j["counted_frames"] = r.counted_frames;
  j["target_d"] = r.limits.target;
  j["budget"] = r.limits.budget;
  j["uniform_every"] = r.limits.every;
  j["start"] = {{"how", "track --detect without a trained model, then the GUI's propagation over the whole sequence"},
                {"detector", to_string(r.detector)},
                {"cpu_seconds", number(r.first_track_cpu_seconds)},
                {"frames_tracked", r.first_track_frames}};
  j["runs"] = nlohmann::json::array();
  for (const AnnotationRun& run : r.runs) j["runs"].push_back(run_json(run, r.counted_frames));
  j["targets"] = nlohmann::json::array();
  for (const TargetCheck& c : target_checks(r)) j["targets"].push_back({{"target", c.name}, {"met", c.met}, {"figures", c.verdict}});
  return j.dump(2) + "\n";
}

std::string annotation_summary_markdown(const AnnotationReport& r) {
  char line[600];
  std::string md = "# The correction loop simulated: " + r.sequence + "\n\n";
  std::snprintf(line, sizeof line,
                "%d frames, %d counted (black frames left out); target: every counted frame's mean vertex error at most "
                "%.3f eye-centre distances; budget %d corrections; uniform from every %d-th frame. The start (%s, no "
                "trained model) and the first propagation took %.1f s of CPU over %ld frames.\n\n",
                r.frames, r.counted_frames, r.limits.target, r.limits.budget, r.limits.every, to_string(r.detector),
                r.first_track_cpu_seconds, r.first_track_frames);
  md += line;
  md += "| tool | pick | reached | corrections | per 1000 frames | looks | worst (d) | mean (d) | CPU s | frames re-fitted |\n";
  md += "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const AnnotationRun& run : r.runs) {
    const AnnotationStep& e = run.last();
    std::snprintf(line, sizeof line, "| %s | %s | %s | %d | %.1f | %d | %s | %s | %.1f | %ld |\n", run.tool.c_str(),
                  to_string(run.pick), run.reached ? "yes" : "no", e.corrections, per_thousand(e.corrections, r.counted_frames),
                  e.looks, text(e.errors.worst).c_str(), text(e.errors.mean).c_str(), e.cpu_seconds, e.frames_tracked);
    md += line;
  }
  md += "\nA look is a frame the pick showed that was already within the target (accepted as it was, K) or black.\n";
  const std::vector<TargetCheck> checks = target_checks(r);
  if (!checks.empty()) md += "\n| issue 27 target | met | figures |\n| --- | --- | --- |\n";
  for (const TargetCheck& c : checks) md += "| " + c.name + " | " + (c.met ? "yes" : "no") + " | " + c.verdict + " |\n";
  return md;
}

PlotOutcome write_annotation_report(const std::string& dir, const AnnotationReport& report, const std::string& gnuplot) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("Cannot create the report folder '" + dir + "': " + ec.message() + ".");
  const std::string abs_dir = std::filesystem::absolute(dir).string();
  write_file_atomically(abs_dir + "/annotate.csv", csv(report));
  write_file_atomically(abs_dir + "/annotate_summary.json", annotation_summary_json(report));
  write_file_atomically(abs_dir + "/annotate_summary.md", annotation_summary_markdown(report));
  write_file_atomically(abs_dir + "/annotate_curve.tsv", curve_data(report));
  write_file_atomically(abs_dir + "/annotate_curve.gp", curve_script(abs_dir, report));
  return run_gnuplot(abs_dir, "annotate_curve.gp", {"annotate_curve.png"}, gnuplot);
}

}  // namespace candide
