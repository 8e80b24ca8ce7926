#pragma once
// Reading a face's landmarks from a file, whatever its format: menpo LJSON or iBUG .pts.
// Fitting them is fit/landmark_fit.h's.
#include <Eigen/Core>
#include <string>

namespace candide {

// The points of a landmark file — LJSON when the name ends in .ljson, else .pts — checked to
// be either one per model vertex or the 68 iBUG points; any other count is one sentence
// naming the file ("… has 67 points; expected 113 (Candide-3) or 68 (iBUG).").
Eigen::Matrix2Xd read_face_landmarks(const std::string& path, int vertex_count);

}  // namespace candide
