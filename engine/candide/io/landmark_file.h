#pragma once
// Reading a face's landmarks from a file, whatever its format (menpo LJSON v2/v3 or iBUG
// .pts), with the one set of checks every landmark start relies on. Fitting them is fit/'s.
#include <Eigen/Core>
#include <string>

namespace candide {

struct FaceLandmarks {
  Eigen::Matrix2Xd points;  // (x, y), 0-based pixel centres
  bool ibug68 = false;      // the 68 iBUG points (model/ibug68_mapping.h); else one per model vertex
};

// The points of a landmark file — LJSON when the name ends in .ljson, else .pts — checked to
// be either one per model vertex or the 68 iBUG points, and to span a face: one sentence
// naming the file for any other count ("… has 67 points; expected 113 (Candide-3) or 68
// (iBUG)."), a point that is not finite, points all at one place, or points on (or within
// 2 % of their spread from) one line, which give no face, let alone its proportions.
FaceLandmarks read_face_landmarks(const std::string& path, int vertex_count);

}  // namespace candide
