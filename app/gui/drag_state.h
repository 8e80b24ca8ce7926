#pragma once
// One mouse edit in progress, in the frame view (a vertex drag, a move, a scale, a roll, a
// pan) or on a side-panel slider: what was there when it began, so that the whole edit is
// one undo step, and what the cursor hovers now.
#include <Eigen/Core>
#include <imgui.h>
#include <optional>

#include "candide/core/frame_record.h"
#include "candide/model/shape_basis.h"

namespace candide::gui {

enum class DragKind { none, vertex, move, scale, rotate, pan };

// The rotate/scale ring around the current fit, in screen coordinates.
struct MeshRing {
  bool valid = false;
  Eigen::Vector2d centre_image;
  ImVec2 centre, handle;
  float radius = 0;
};

struct DragState {
  DragKind kind = DragKind::none;
  DragKind hovered_handle = DragKind::none;  // rotate: the ring; scale: its square handle
  Eigen::Vector2d centre;                    // image point a rotate/scale drag turns about
  int vertex = -1, hovered_vertex = -1;
  int unpin_vertex = -1;  // the vertex a right press began on
  ImVec2 start_mouse, last_mouse;
  Eigen::Vector2d grab_offset;
  Eigen::Vector2d vertex_start;     // the dragged vertex when the drag began (image pixels)
  FrameRecord before;
  Eigen::VectorXd start_b;
  std::optional<ShapeBasis> basis;  // the basis (and σ) when a vertex drag began
  FrameRecord slider_before;        // the frame when a pose or AU slider began
  Eigen::VectorXd sigma_before;     // σ when a drag or shape-unit slider began
  bool shape_unlocked = false;      // vertex drags also solve the shape units

  // Another media replaces the session: an edit held across it would fit with a basis whose
  // model is gone and push the old frame into the new session's undo history.
  void forget() {
    kind = hovered_handle = DragKind::none;
    vertex = hovered_vertex = unpin_vertex = -1;
    basis.reset();
  }
};

}  // namespace candide::gui
