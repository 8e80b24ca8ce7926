#pragma once
// One frame's points of a point set (export/point_set.h) as a landmark file: iBUG .pts
// (io/pts_file.h) or menpo LJSON v3 (io/ljson_file.h) with the set's triangle sides as
// connectivity and one label over every point (menpo wants every point labelled). Every
// per-frame landmark file the tools write (`export`, `track --pts-dir`) comes from here.
#include <Eigen/Core>
#include <string>

#include "candide/export/point_set.h"
#include "candide/io/ljson_file.h"

namespace candide {

enum class LandmarkFormat { pts, ljson };

// ".pts" or ".ljson".
const char* landmark_extension(LandmarkFormat format);

// The set's LJSON of a frame's projected vertices (2×n): group and label named as the set.
LjsonLandmarks set_ljson(const PointSet& set, const Eigen::Matrix2Xd& vertices);

// Writes the set's points of a frame's projected vertices (2×n) atomically.
void write_set_landmarks(const std::string& path, const PointSet& set, const Eigen::Matrix2Xd& vertices,
                         LandmarkFormat format);

}  // namespace candide
