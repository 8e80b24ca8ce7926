#include "candide/adapt/mesh_backprojection.h"

#include <algorithm>
#include <cmath>

#include "candide/geometry/projection.h"

namespace candide {

namespace {
// Edges count as inside up to rounding, so a projected vertex finds its own triangles.
constexpr double kEdge = 1e-9;
}  // namespace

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
    if (!(det < 0) || !std::isfinite(det)) continue;
    faces_.push_back({t, std::min({a.x(), b.x(), c.x()}), std::min({a.y(), b.y(), c.y()}),
                      std::max({a.x(), b.x(), c.x()}), std::max({a.y(), b.y(), c.y()}), det});
    front_.push_back(t);
  }
  build_grid();
}

// Monotone in x, so a box [a, b] covers the cells cell_x(a)..cell_x(b) and any x inside it
// falls in one of them.
int MeshBackprojection::cell_x(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - grid_x0_) / cell_w_)), 0, kCells - 1);
}

int MeshBackprojection::cell_y(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - grid_y0_) / cell_h_)), 0, kCells - 1);
}

void MeshBackprojection::build_grid() {
  cell_start_.assign(kCells * kCells + 1, 0);
  cell_faces_.clear();
  if (faces_.empty()) return;
  grid_x0_ = grid_y0_ = HUGE_VAL;
  grid_x1_ = grid_y1_ = -HUGE_VAL;
  for (const Face& f : faces_) {
    grid_x0_ = std::min(grid_x0_, f.x0 - kEdge);
    grid_y0_ = std::min(grid_y0_, f.y0 - kEdge);
    grid_x1_ = std::max(grid_x1_, f.x1 + kEdge);
    grid_y1_ = std::max(grid_y1_, f.y1 + kEdge);
  }
  cell_w_ = std::max((grid_x1_ - grid_x0_) / kCells, 1e-6);
  cell_h_ = std::max((grid_y1_ - grid_y0_) / kCells, 1e-6);
  // Counting pass, then the lists filled in face order (a counting sort by cell).
  auto each_cell = [&](const Face& f, auto&& visit) {
    for (int cy = cell_y(f.y0 - kEdge); cy <= cell_y(f.y1 + kEdge); ++cy)
      for (int cx = cell_x(f.x0 - kEdge); cx <= cell_x(f.x1 + kEdge); ++cx) visit(cy * kCells + cx);
  };
  for (const Face& f : faces_) each_cell(f, [&](int c) { ++cell_start_[c + 1]; });
  for (int c = 0; c < kCells * kCells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_faces_.resize(cell_start_.back());
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int k = 0; k < static_cast<int>(faces_.size()); ++k) each_cell(faces_[k], [&](int c) { cell_faces_[fill[c]++] = k; });
}

bool MeshBackprojection::locate(const Eigen::Vector2d& p, SurfacePoint& out) const {
  // Off every face's box (or not a number): off the mesh.
  if (faces_.empty() || !(p.x() >= grid_x0_ && p.x() <= grid_x1_ && p.y() >= grid_y0_ && p.y() <= grid_y1_))
    return false;
  const int cell = cell_y(p.y()) * kCells + cell_x(p.x());
  bool found = false;
  for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
    const Face& f = faces_[cell_faces_[k]];
    if (p.x() < f.x0 - kEdge || p.x() > f.x1 + kEdge || p.y() < f.y0 - kEdge || p.y() > f.y1 + kEdge) continue;
    const auto& v = model_.triangles[f.tri];
    const Eigen::Vector2d a = projected_.col(v[0]), b = projected_.col(v[1]), c = projected_.col(v[2]);
    const double wb = ((p.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (p.y() - a.y())) / f.det;
    const double wc = ((b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y())) / f.det;
    const double wa = 1 - wb - wc;
    if (wa < -kEdge || wb < -kEdge || wc < -kEdge) continue;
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
