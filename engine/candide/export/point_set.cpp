#include "candide/export/point_set.h"

#include <set>

#include "candide/model/ibug68_mapping.h"
#include "candide/util/input_error.h"

namespace candide {

PointSetKind point_set_kind_from_string(const std::string& text) {
  if (text == "meshed") return PointSetKind::meshed;
  if (text == "all") return PointSetKind::all;
  if (text == "ibug68") return PointSetKind::ibug68;
  throw InputError("--points wants meshed, all or ibug68, got '" + text + "'.");
}

const char* to_string(PointSetKind kind) {
  switch (kind) {
    case PointSetKind::meshed: return "meshed";
    case PointSetKind::all: return "all";
    case PointSetKind::ibug68: return "ibug68";
  }
  return "?";
}

PointSet make_point_set(const Model& model, PointSetKind kind) {
  PointSet set;
  set.kind = kind;
  if (kind == PointSetKind::ibug68) {
    set.name = "ibug68";
    ibug68_blend_matrix(model.vertex_count());  // refuses a model that is not Candide-3
    for (const Ibug68Point& p : ibug68_points()) set.points.push_back({p.v, p.w});
    return set;
  }
  set.name = "candide3";
  const int n = model.vertex_count();
  std::vector<int> index(n, -1);  // a vertex's place in the set, or −1
  std::set<int> used;
  for (const auto& t : model.triangles) used.insert(t.begin(), t.end());
  for (int v = 0; v < n; ++v)
    if (kind == PointSetKind::all || used.count(v)) {
      index[v] = static_cast<int>(set.points.size());
      set.points.push_back({{v, v, v}, {1, 0, 0}});
    }
  for (const auto& t : model.triangles) set.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
  return set;
}

Eigen::Matrix2Xd set_points(const PointSet& set, const Eigen::Matrix2Xd& vertices) {
  Eigen::Matrix2Xd out(2, static_cast<Eigen::Index>(set.points.size()));
  for (size_t k = 0; k < set.points.size(); ++k) {
    const SetPoint& p = set.points[k];
    // A vertex is copied, not blended, so a vertex set's files hold the vertices bit for bit.
    out.col(k) = p.is_vertex() ? Eigen::Vector2d(vertices.col(p.v[0]))
                               : Eigen::Vector2d(p.w[0] * vertices.col(p.v[0]) + p.w[1] * vertices.col(p.v[1]) +
                                                 p.w[2] * vertices.col(p.v[2]));
  }
  return out;
}

std::string point_set_table(const PointSet& set) {
  std::string out = "point,vertex_a,weight_a,vertex_b,weight_b,vertex_c,weight_c\n";
  for (size_t k = 0; k < set.points.size(); ++k) {
    const SetPoint& p = set.points[k];
    out += std::to_string(k);
    for (int j = 0; j < 3; ++j) {
      char weight[32];
      std::snprintf(weight, sizeof weight, "%.9g", p.w[j]);
      out += "," + std::to_string(p.v[j]) + "," + weight;
    }
    out += "\n";
  }
  return out;
}

std::string point_set_triangles(const PointSet& set) {
  std::string out;
  for (const auto& t : set.triangles)
    out += std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return out;
}

}  // namespace candide
