#pragma once
// The wireframe's edges: every triangle side once, as (lower, higher) vertex index pairs in
// sorted order, so the drawing order (and so every blended pixel) is the same on each run.
#include <array>
#include <vector>

namespace candide {

std::vector<std::array<int, 2>> mesh_edges(const std::vector<std::array<int, 3>>& triangles);

}  // namespace candide
