#pragma once
// menpo's landmark JSON (LJSON), version 2, as menpo's importer (_parse_ljson_v2) reads it:
//   {"version": 2,
//    "landmarks": {"points": [[y, x], …], "connectivity": [[i, j], …]},
//    "labels": [{"label": "candide3", "mask": [0, 1, …]}]}
// menpo keeps image points in array order, row first, so each point is [y, x] — 0-based
// pixel coordinates, unlike the 1-based x-first .pts. "connectivity" (optional in menpo)
// lists undirected edges by point index; each label's "mask" lists the indices it covers.
// Inside Candide a landmark is (x, y), 0-based pixel centres, so only the order swaps.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "candide/model/model.h"

namespace candide {

struct LjsonLabel {
  std::string label;
  std::vector<int> mask;  // point indices
};

struct LjsonLandmarks {
  Eigen::Matrix2Xd points;                     // (x, y), 0-based pixel centres
  std::vector<std::array<int, 2>> connectivity;  // undirected edges
  std::vector<LjsonLabel> labels;
};

// The text of a version-2 file; throws InputError for a point that is not finite or an
// index out of range (never writes NaN, which JSON cannot hold).
std::string ljson_to_text(const LjsonLandmarks& landmarks);
// Atomic (engine/candide/io/atomic_file).
void write_ljson(const std::string& path, const LjsonLandmarks& landmarks);

// `where` names the source in messages. Checks the version (2), that points are pairs of
// finite numbers (a null, menpo's missing point, is refused: a fit needs every point), and
// that connectivity and label indices are in range; anything else is one InputError sentence.
LjsonLandmarks ljson_from_text(const std::string& text, const std::string& where);
LjsonLandmarks read_ljson(const std::string& path);

// True when the name ends in .ljson (any case).
bool is_ljson_path(const std::string& path);

// The Candide mesh as LJSON: the projected vertices (2×n), each triangle edge once (sorted),
// and one label "candide3" covering every vertex (menpo wants every point labelled).
LjsonLandmarks candide_ljson(const Model& model, const Eigen::Matrix2Xd& vertices);

}  // namespace candide
