#pragma once
// From an image point to the 3D point of the fitted mesh seen there (paper §5.2: tracked
// features get their 3D coordinates from the previous adaptation). The point is located in
// the front-most projected triangle that contains it; its barycentric coordinates there,
// applied to the triangle's deformed 3D vertices, give the 3D point. Weak perspective maps
// a 3D triangle affinely onto its projection, so these coordinates are exact.
#include <Eigen/Core>
#include <vector>

#include "candide/geometry/pose.h"
#include "candide/model/model.h"

namespace candide {

struct SurfacePoint {
  int triangle = -1;
  double w[3] = {0, 0, 0};  // barycentric weights of the triangle's vertices
  double depth = 0;         // z of R·P (larger = nearer the viewer)
};

class MeshBackprojection {
 public:
  // `g`: the deformed shape (3n) of the fit; `pose` its pose. Only triangles facing the
  // viewer take part (as in the renderer), since a back face is never what the camera sees.
  MeshBackprojection(const Model& model, const Eigen::VectorXd& g, const Pose& pose);

  // The front-most triangle containing p (its edges included); false when p is off the mesh.
  bool locate(const Eigen::Vector2d& p, SurfacePoint& out) const;
  Eigen::Vector3d point(const SurfacePoint& s) const;  // the 3D point in model coordinates
  bool backproject(const Eigen::Vector2d& p, Eigen::Vector3d& out) const;

  const Eigen::Matrix2Xd& projected() const { return projected_; }
  // Indices into model.triangles of the triangles facing the viewer.
  const std::vector<int>& front_triangles() const { return front_; }

 private:
  struct Face {
    int tri;
    double x0, y0, x1, y1;  // bounding box, for a cheap rejection
    double det;             // twice the signed area (negative: facing the viewer)
  };
  // A coarse grid over the faces' bounding boxes: each cell lists, in the order of faces_,
  // the faces whose box (grown by locate's tolerance) reaches it, so that locate tests only
  // the faces of p's cell and finds what the scan of them all would (ties included).
  static constexpr int kCells = 8;
  int cell_x(double x) const;
  int cell_y(double y) const;
  void build_grid();

  const Model& model_;
  Eigen::VectorXd g_;
  Eigen::Matrix2Xd projected_;
  Eigen::VectorXd depth_;
  std::vector<Face> faces_;
  std::vector<int> front_;
  double grid_x0_ = 0, grid_y0_ = 0, grid_x1_ = 0, grid_y1_ = 0, cell_w_ = 1, cell_h_ = 1;
  std::vector<int> cell_start_;  // kCells² + 1 offsets into cell_faces_
  std::vector<int> cell_faces_;  // indices into faces_
};

}  // namespace candide
