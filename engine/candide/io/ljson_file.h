#pragma once
// menpo's landmark JSON (LJSON). menpo 0.11 writes version 3 only and reads 1–3, warning on
// every file older than 3. Version 3, as menpo's importer (_parse_ljson_v3) reads it, keeps
// each landmark group under its name:
//   {"version": 3,
//    "groups": {"candide3": {"landmarks": {"points": [[y, x], …], "connectivity": [[i, j], …]},
//                            "labels": [{"label": "face", "mask": [0, 1, …]}]}}}
// and version 2 is one unnamed group at the top level:
//   {"version": 2, "landmarks": {"points": …, "connectivity": …}, "labels": […]}
// menpo keeps image points in array order, row first, so each point is [y, x] — 0-based
// pixel coordinates, unlike the 1-based x-first .pts. "connectivity" (optional in menpo)
// lists undirected edges by point index; each label's "mask" lists the indices it covers.
// Inside Candide a landmark is (x, y), 0-based pixel centres, so only the order swaps.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace candide {

struct LjsonLabel {
  std::string label;
  std::vector<int> mask;  // point indices
};

struct LjsonLandmarks {
  std::string group;                            // version 3's group name (menpo's landmark group)
  Eigen::Matrix2Xd points;                      // (x, y), 0-based pixel centres
  std::vector<std::array<int, 2>> connectivity;  // undirected edges
  std::vector<LjsonLabel> labels;
};

// The text of a version-3 file holding the one group `landmarks.group`; throws InputError
// for a point that is not finite or an index out of range (never writes NaN, which JSON
// cannot hold). An empty connectivity is left out, as menpo leaves it out of a group that has
// none.
std::string ljson_to_text(const LjsonLandmarks& landmarks);
// Atomic (engine/candide/io/atomic_file).
void write_ljson(const std::string& path, const LjsonLandmarks& landmarks);

// `where` names the source in messages. Reads version 2 or 3 (a version-3 file must hold one
// group: a fit takes one face's points); checks that points are pairs of finite numbers (a
// null, menpo's missing point, is refused: a fit needs every point) and that connectivity and
// label indices are in range; anything else is one InputError sentence.
LjsonLandmarks ljson_from_text(const std::string& text, const std::string& where);
LjsonLandmarks read_ljson(const std::string& path);

// True when the name ends in .ljson (any case).
bool is_ljson_path(const std::string& path);

}  // namespace candide
