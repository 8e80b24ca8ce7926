#pragma once
// The per-frame table (DESIGN §9), one row a frame, in the spirit of OpenFace's output:
//   frame, status, source, error, evaluations, ms, review, rx, ry, rz, tx, ty, scale,
//   one column per free AU (headed by the unit's code, e.g. AUV11), then x0, y0 … x112, y112
// (projected vertices in pixels).
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "model/model.h"

namespace candide {

// redetected: the track was lost before this frame and restarted here from a detection.
enum class FrameStatus { none, key, adapted, propagated, lost, redetected };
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
  // The review check's distance between the fit's iBUG points and the landmark detector's,
  // over the detector's outer-eye-corner distance; NaN where not checked.
  double review = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd b;           // [θx θy θz tx ty s α…] for FrameTable::au_codes
  Eigen::Matrix2Xd landmarks;  // 2×n projected vertices
};

struct FrameTable {
  std::vector<std::string> au_codes;  // the free AUs, in column order
  std::vector<FrameRecord> rows;      // in frame order
};

void write_frame_table(const std::string& path, const FrameTable& table);
// Checks the header, column counts, numbers; rows with status none may have empty values.
FrameTable read_frame_table(const std::string& path);
// The same from text in memory; `name` stands for the file in messages (the fuzz target).
FrameTable parse_frame_table(const std::string& text, const std::string& name);

}  // namespace candide
