#pragma once
// Which points a training set carries for each frame (`export --points`), and how each is
// made of Candide vertices:
//   meshed  the 104 vertices some triangle uses, in model order (the default). Candide-3
//           lists nine vertices on no triangle (4, 35–39, 41–43): twins of meshed vertices
//           that follow other units (41–43 do not follow Jaw drop, so they part from the chin
//           and lips they twin) or that coincide with them (2 and 35), which a reader's
//           Delaunay triangulation would then drop;
//   all     the 113 vertices in model order;
//   ibug68  the 68 iBUG points in iBUG order, each a blend of up to three nearby vertices
//           (model/ibug68_mapping.h), so menpo's face_ibug_68 labellers take them.
// A vertex set carries the model's triangles in its own numbering (the ones that use only its
// points), so a reader can build its triangle mesh; the iBUG set has none of its own (menpo's
// face_ibug_68_to_face_ibug_68_trimesh labeller builds one).
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "candide/model/model.h"

namespace candide {

enum class PointSetKind { meshed, all, ibug68 };

// "meshed" | "all" | "ibug68", and back; other text is one InputError sentence naming --points.
PointSetKind point_set_kind_from_string(const std::string& text);
const char* to_string(PointSetKind kind);

// Point k of a set is w[0]·v[0] + w[1]·v[1] + w[2]·v[2] of the projected vertices (a vertex
// of the model: v = {i, i, i}, w = {1, 0, 0}).
struct SetPoint {
  std::array<int, 3> v{};
  std::array<double, 3> w{1, 0, 0};
  bool is_vertex() const { return w[0] == 1 && w[1] == 0 && w[2] == 0; }
};

struct PointSet {
  PointSetKind kind = PointSetKind::meshed;
  std::string name;                              // the LJSON group: "candide3" or "ibug68"
  std::vector<SetPoint> points;
  std::vector<std::array<int, 3>> triangles;     // in the set's numbering; empty for ibug68
};

// Throws InputError when the model is not one the set is made for (ibug68 needs Candide-3's
// 113 vertices).
PointSet make_point_set(const Model& model, PointSetKind kind);

// The set's image points (2×m) of a frame's projected vertices (2×n).
Eigen::Matrix2Xd set_points(const PointSet& set, const Eigen::Matrix2Xd& vertices);

// The text of `points.csv`: a header, then one row a point,
// "point,vertex_a,weight_a,vertex_b,weight_b,vertex_c,weight_c" (0-based vertices; the point is
// the weighted sum of the three, the weights summing to 1; a vertex is itself with weight 1).
std::string point_set_table(const PointSet& set);

// The text of `triangles.txt`: one triangle a line, three 0-based point indices separated by
// a space, as numpy.loadtxt(path, dtype=int) reads a (t, 3) array; empty for a set without
// triangles.
std::string point_set_triangles(const PointSet& set);

}  // namespace candide
