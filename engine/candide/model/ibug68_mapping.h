#pragma once
// The 68 iBUG (300-W / Multi-PIE) face landmarks in terms of Candide-3 vertices, so a .pts of
// 68 points — what dlib, menpo and most face-alignment tools write — can start a fit.
//
// Each iBUG point is a fixed affine blend w₀·v_a + w₁·v_b + w₂·v_c of three nearby model
// vertices (the weights sum to 1). A blend of vertices projects to the same blend of their
// image points, since the weak-perspective projection is affine (Eq. 2), so a landmark fit to
// the 68 points is the vertex fit with each residual taken on a blend. The first vertex is
// the point's anatomical anchor (the vertex iBUG's point names, or one end of the mesh edge it
// lies on); the blend places the point where dlib puts it on real frontal faces, on average,
// relative to the mean shape (ibug68_mapping.cpp says how it was measured).
#include <Eigen/Core>
#include <array>

namespace candide {

struct Ibug68Point {
  std::array<int, 3> v;     // Candide-3 vertices, the anchor first
  std::array<double, 3> w;  // their weights, summing to 1
  const char* what;         // the iBUG point, in words
};

constexpr int kIbug68Count = 68;

// Index k is iBUG point k in the usual 0-based order (0–16 jaw from the subject's right ear,
// 17–21 right brow, 22–26 left brow, 27–35 nose, 36–41 right eye, 42–47 left eye, 48–59
// outer lips, 60–67 inner lips). "Right" is the subject's right: the image's left in a
// frontal view, the model's −x side.
const std::array<Ibug68Point, kIbug68Count>& ibug68_points();

// The 68×n matrix B of blend weights (each row sums to 1), so that the iBUG points are
// vertices · Bᵀ. `vertex_count` must be the Candide-3 count (113); throws InputError else.
Eigen::MatrixXd ibug68_blend_matrix(int vertex_count);

// The 68 iBUG image points (2×68) of projected Candide vertices (2×113).
Eigen::Matrix2Xd ibug68_from_vertices(const Eigen::Matrix2Xd& vertices);

}  // namespace candide
