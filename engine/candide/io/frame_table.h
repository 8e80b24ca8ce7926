#pragma once
// The per-frame table (engine/README.md, "The frame table"), one row a frame, in the spirit of
// OpenFace's output:
//   frame, status, source, error, evaluations, ms, review, rx, ry, rz, tx, ty, scale,
//   one column per free AU (headed by the unit's code, e.g. AUV11), then x0, y0 … x112, y112
// (projected vertices in pixels).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "candide/core/frame_record.h"
#include "candide/model/shape_basis.h"

namespace candide {

struct FrameTable {
  std::vector<std::string> au_codes;  // the free AUs, in column order
  std::vector<FrameRecord> rows;      // in frame order
  // Each row's vertex columns as a file holds them (2×0 for a row without a fit), filled by
  // the reader: a table may come from another tool, so they are the file's, not re-derived.
  // A table of fits made in memory leaves this empty; its writer projects each row's b.
  std::vector<Eigen::Matrix2Xd> vertices;
};

// The vertex columns are each row's fit projected over `basis` (geometry/record_vertices.h;
// its free units are au_codes, its σ the video's); table.vertices is not used.
void write_frame_table(const std::string& path, const FrameTable& table, const ShapeBasis& basis);
// The vertex columns from table.vertices, one entry a row (a table read from a file).
void write_frame_table(const std::string& path, const FrameTable& table);
// Checks the header, column counts, numbers; rows with status none may have empty values.
FrameTable read_frame_table(const std::string& path);
// The same from text in memory; `name` stands for the file in messages (the fuzz target).
FrameTable parse_frame_table(const std::string& text, const std::string& name);

}  // namespace candide
