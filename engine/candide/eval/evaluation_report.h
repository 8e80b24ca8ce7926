#pragma once
// The files of an evaluation report (`candide eval -o REPORT/`): errors.csv (per frame, method and
// parameter the absolute error against the truth), summary.json and summary.md (the start's own
// errors at frame 0, as made and as the tracks start from it (eval/start_errors.h); mean / median
// / max and the worst frame per parameter and method, lost frames, evaluations and ms per frame,
// and how the models were trained).
#include <string>
#include <vector>

#include "candide/eval/sequence_evaluation.h"

namespace candide {

struct EvaluationReport {
  const GroundTruthSequence* sequence = nullptr;
  const EvaluationSettings* settings = nullptr;
  const TrainingStatement* training = nullptr;
  const Model* model = nullptr;  // names the shape units of a start's σ error (may be null)
  std::vector<MethodRun> runs;
  std::vector<std::string> figures;  // PNG file names written beside the tables (may be empty)
  std::string figure_note;           // why there are none, when there are none
};

// errors.csv: columns frame, method, status, evaluations, ms, vertex_px, then one per
// parameter of b (rx … scale, the AU codes); one row per frame and method, frames in order,
// methods in the run's order within a frame.
void write_errors_csv(const std::string& path, const EvaluationReport& report);

// The summary as JSON (summary.json) and as Markdown tables (summary.md).
std::string summary_json(const EvaluationReport& report);
std::string summary_markdown(const EvaluationReport& report);

// Writes errors.csv, summary.json and summary.md into `dir` (created if needed).
void write_report_tables(const std::string& dir, const EvaluationReport& report);

}  // namespace candide
