#pragma once
// A synthetic sequence with its ground truth, as `candide synth -o DIR` writes it:
//   DIR/frames/000000.png …   one image a frame
//   DIR/truth.csv             the per-frame table (engine/README.md, "The frame table"): true b
//                             and projected vertices
//   DIR/synth.json            the settings, among them the person's shape units σ
// Read once, checked whole: a truth that does not describe its frames would make every
// error figure of an evaluation meaningless, so every defect is one InputError here.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "candide/io/frame_table.h"
#include "candide/model/model.h"

namespace candide {

struct GroundTruthSequence {
  std::string dir;
  std::string frames_dir;        // DIR/frames
  FrameTable truth;              // rows 0 … n−1 in order, each with b and its vertices
  Eigen::VectorXd sigma;         // σ, one value per model shape unit (model order)
  nlohmann::json settings;       // synth.json as written
  int frame_count() const { return static_cast<int>(truth.rows.size()); }
};

// Reads and checks DIR: the three parts exist, truth.csv has one complete row per image, in
// frame order from 0, its units are the model's, and its vertices are the projection of its
// parameters under synth.json's σ (within `vertex_tolerance_px`).
GroundTruthSequence read_ground_truth_sequence(const std::string& dir, const Model& model,
                                          double vertex_tolerance_px = 0.05);

// σ from synth.json: the shape units of its "fit" object (engine/README.md, "The fit file"), or of
// a top-level "su"; zero for units it does not name. Throws InputError naming `where`.
Eigen::VectorXd shape_units_from_settings(const nlohmann::json& settings, const Model& model, const std::string& where);

}  // namespace candide
