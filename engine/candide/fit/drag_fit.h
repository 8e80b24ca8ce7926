#pragma once
// The least squares behind dragging one vertex of a fitted mesh in the GUI. It says what the
// hand said: the dragged vertex goes to the cursor, the vertices the person pinned stay, and
// everything else stays as close as it can to where it was when the drag began. Eq. 1's
// parameters move only as far as that needs: a pull toward their drag-start values, the
// rotations kept in a plausible range and every unit inside its range.
//
// Cost over q = [b | σ] (σ only when the shape units are solved), all terms in pixels²:
//   w_d ‖p_d(q) − cursor‖² + w_p Σ_pinned ‖p_i(q) − p_i⁰‖² + Σ_other w_i ‖p_i(q) − p_i⁰‖²
//   + Σ_j μ_j (q_j − q_j⁰)²
// where p⁰ are the drag-start vertices, q⁰ the drag-start parameters, and w_i grows with a
// vertex's distance from the dragged one (a far vertex is held harder: a drag is local).
//
// A vertex that no solved unit moves — an outer eye corner with the shape locked: none of
// Candide-3's animation units has an entry for it, only the eye shape units do — can follow
// the cursor only as the whole face moves: any pose change that brings it 7 px moves some
// vertex beyond a third of the face width by 6.9 px or more (tests/unit/drag_fit_test.cpp).
// With the paper's six AUs free, 75 of the 113 vertices are such vertices.
// The drag is for local corrections (the mesh tools move, turn and scale the whole face),
// so such a drag also holds the far face: each vertex farther than hold_reach face widths
// from the dragged one pays hold_weight·(‖p_i − p_i⁰‖ − hold_px)² for the part of its move
// beyond hold_px. The dragged vertex then goes only as far as that allows, and the result
// says so (held_by_face), for the GUI to tell the person to unlock the shape.
#include <Eigen/Core>
#include <vector>

#include "candide/model/shape_basis.h"

namespace candide {

struct DragFitSettings {
  double dragged_weight = 20.0;
  double pinned_weight = 1.0;
  // w_i = other_near + other_far · (d_i / face width)², d_i the vertex's drag-start distance
  // from the dragged vertex: a whisper near the hand, a firm hold across the face.
  double other_near = 2e-4, other_far = 0.02;
  // The pulls μ toward the drag-start parameters, in pixels² per unit²: per degree, per
  // pixel of translation, per percent of scale, per animation unit, per shape unit.
  double pull_angle = 1.0, pull_translation = 1e-4, pull_scale_percent = 1e-3, pull_au = 60.0, pull_su = 1.0;
  // θx (pitch) and θy (yaw) stay within ±max_tilt degrees (or within the drag-start value,
  // when the drag began beyond it), θz (roll) within ±max_roll.
  double max_tilt = 50.0, max_roll = 90.0;
  double su_lo = -1.0, su_hi = 1.0;  // the range of each shape unit
  // The hold on the far face when no solved unit moves the dragged vertex (see above).
  double hold_reach = 1.0 / 3, hold_px = 0.5, hold_weight = 1e4;
};

struct DragFitResult {
  Eigen::VectorXd b;      // [θx θy θz tx ty s α…] for the basis' free units
  Eigen::VectorXd sigma;  // with solve_shape: one value per model shape unit; else empty
  // Parameters that ended on a bound: index into q = [b | σ] (angles first, then the free
  // AUs, then σ). The GUI colours their sliders.
  std::vector<int> at_bound;
  double dragged_miss = 0;  // pixels from the dragged vertex to the cursor at the end
  // No solved unit moves the dragged vertex, so the far face was held (see above): a
  // dragged_miss well above 0 is then the model's, and only the shape units could close it.
  bool held_by_face = false;
  int iterations = 0;
};

// `start_b`: the drag-start parameters (the basis holds the drag-start σ); `pinned`: vertex
// indices held (the dragged one may be among them). Throws InputError for an out-of-range
// vertex or a start that is not a pose.
DragFitResult fit_vertex_drag(const ShapeBasis& basis, const Eigen::VectorXd& start_b, int dragged,
                              const Eigen::Vector2d& cursor, const std::vector<int>& pinned, bool solve_shape,
                              const DragFitSettings& settings = {});

}  // namespace candide
