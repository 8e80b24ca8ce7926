#pragma once
// What the engine knows about one frame of a sequence: its status in the annotation, where
// its fit came from, the fit and its projected vertices. The CSV table (io/frame_table.h),
// the project file (io/project_file.h), propagation and the GUI all speak in these.
#include <Eigen/Core>
#include <limits>
#include <string>

namespace candide {

enum class FrameStatus { none, key, adapted, propagated, lost };
const char* to_string(FrameStatus s);
// Throws InputError for an unknown word.
FrameStatus frame_status_from_string(const std::string& s);

struct FrameRecord {
  int frame = 0;
  FrameStatus status = FrameStatus::none;
  std::string source;  // "person", "detect", "exhaustive", "aam", "decoupled", "landmarks"
  double error = std::numeric_limits<double>::quiet_NaN();
  long evaluations = 0;
  double ms = 0;
  Eigen::VectorXd b;           // [θx θy θz tx ty s α…] for the basis' free units
  Eigen::Matrix2Xd landmarks;  // 2×n projected vertices
};

}  // namespace candide
