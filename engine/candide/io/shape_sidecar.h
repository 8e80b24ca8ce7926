#pragma once
// The person's shape units σ beside a per-frame CSV: the CSV (io/frame_table.h) holds each
// frame's pose and AUs and its vertices, which were projected under one σ for the whole
// video; FITS.shape.json (for FITS.csv) holds that σ as a fit file's "su" object
// ({"su": {"Eyes, width": 0.12, …}}), so `train` on the CSV rebuilds the same shapes.
// A CSV without a sidecar was made under the mean shape (σ = 0), as before σ was fitted.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "candide/io/frame_table.h"
#include "candide/model/model.h"
#include "candide/model/shape_basis.h"

namespace candide {

// FITS.csv → FITS.shape.json (a name without .csv gets .shape.json appended).
std::string shape_sidecar_path(const std::string& csv_path);

// Writes σ (all model units, model order) atomically; refuses values that are not finite.
void write_shape_sidecar(const std::string& csv_path, const Eigen::VectorXd& sigma, const Model& model);

// The per-frame CSV of fits over `basis` (io/frame_table.h) and beside it the basis' σ: what
// every CSV of fits a tool writes (track, export, the GUI) consists of.
void write_frame_table_with_shape(const std::string& csv_path, const FrameTable& table, const ShapeBasis& basis);

// σ from the sidecar of `csv_path`, or none when there is no sidecar. A sidecar that is not
// such a file, or names a unit the model lacks, is one sentence naming it.
std::optional<Eigen::VectorXd> read_shape_sidecar(const std::string& csv_path, const Model& model);

}  // namespace candide
