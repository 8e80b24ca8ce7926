#include "candide/adapt/mesh_backprojection.h"

#include <algorithm>

#include "candide/geometry/projection.h"

namespace candide {

MeshBackprojection::MeshBackprojection(const Model& model, const Eigen::VectorXd& g, const Pose& pose)
    : model_(model), g_(g) {
  project(pose, g, projected_);
  const Eigen::Vector3d r2 = rotation_matrix(pose).row(2).transpose();
  const int n = static_cast<int>(g.size() / 3);
  depth_.resize(n);
  for (int i = 0; i < n; ++i) depth_[i] = r2.dot(g.segment<3>(3 * i));
  for (int t = 0; t < static_cast<int>(model.triangles.size()); ++t) {
    const auto& v = model.triangles[t];
    const Eigen::Vector2d a = projected_.col(v[0]), b = projected_.col(v[1]), c = projected_.col(v[2]);
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    // Wound toward +z in the model, so with image rows growing down a visible face has a
    // negative signed area (the renderer's convention).
    if (!(det < 0)) continue;
    faces_.push_back({t, std::min({a.x(), b.x(), c.x()}), std::min({a.y(), b.y(), c.y()}),
                      std::max({a.x(), b.x(), c.x()}), std::max({a.y(), b.y(), c.y()}), det});
    front_.push_back(t);
  }
}

bool MeshBackprojection::locate(const Eigen::Vector2d& p, SurfacePoint& out) const {
  // Edges count as inside up to rounding, so a projected vertex finds its own triangles.
  constexpr double eps = 1e-9;
  bool found = false;
  for (const Face& f : faces_) {
    if (p.x() < f.x0 - eps || p.x() > f.x1 + eps || p.y() < f.y0 - eps || p.y() > f.y1 + eps) continue;
    const auto& v = model_.triangles[f.tri];
    const Eigen::Vector2d a = projected_.col(v[0]), b = projected_.col(v[1]), c = projected_.col(v[2]);
    const double wb = ((p.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (p.y() - a.y())) / f.det;
    const double wc = ((b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y())) / f.det;
    const double wa = 1 - wb - wc;
    if (wa < -eps || wb < -eps || wc < -eps) continue;
    const double z = wa * depth_[v[0]] + wb * depth_[v[1]] + wc * depth_[v[2]];
    if (found && z <= out.depth) continue;
    found = true;
    out.triangle = f.tri;
    out.w[0] = wa;
    out.w[1] = wb;
    out.w[2] = wc;
    out.depth = z;
  }
  return found;
}

Eigen::Vector3d MeshBackprojection::point(const SurfacePoint& s) const {
  const auto& v = model_.triangles[s.triangle];
  return s.w[0] * g_.segment<3>(3 * v[0]) + s.w[1] * g_.segment<3>(3 * v[1]) + s.w[2] * g_.segment<3>(3 * v[2]);
}

bool MeshBackprojection::backproject(const Eigen::Vector2d& p, Eigen::Vector3d& out) const {
  SurfacePoint s;
  if (!locate(p, s)) return false;
  out = point(s);
  return true;
}

}  // namespace candide
