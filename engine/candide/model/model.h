#pragma once
// The Candide-3 model (paper §2.1, Eq. 1): the standard shape ḡ, the triangles, and the
// animation and shape units as dense 3n displacement vectors, addressed by name.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace candide {

// One animation or shape unit: the columns of A and S in Eq. 1.
struct DeformationUnit {
  std::string code;        // "AUV11", "FAP3"; empty for shape units
  std::string name;        // "Jaw drop", "open_jaw", "Head height"
  std::string label;       // the unit's whole first comment line, as UTF-8
  std::string mpeg4_unit;  // the optional second comment line ("MNS"), else empty
  std::vector<int> vertices;  // distinct vertices moved, in file order
  Eigen::VectorXd delta;      // 3n displacement; entries listed twice are summed
  int entry_count = 0;        // lines in the file, duplicates included
};

// Vertices are stored interleaved: g = [x0 y0 z0 x1 y1 z1 …]. Model axes: +x the face's
// left, +y up, +z toward the viewer (engine/README.md, "Coordinates and the pose").
class Model {
 public:
  Eigen::VectorXd mean;                       // ḡ, 3n
  std::vector<std::array<int, 3>> triangles;  // each wound so its normal points to +z at rest
  std::vector<DeformationUnit> animation_units;
  std::vector<DeformationUnit> shape_units;
  std::string source;  // path it was read from (for messages and project files)

  int vertex_count() const { return static_cast<int>(mean.size() / 3); }
  Eigen::Vector3d vertex(int i) const { return mean.segment<3>(3 * i); }

  // Finds a unit by its code ("AUV11"), name ("Jaw drop") or full label, ignoring case.
  std::optional<int> find_animation_unit(std::string_view key) const;
  std::optional<int> find_shape_unit(std::string_view key) const;

  // Vertices that belong to no triangle (the official file has nine).
  std::vector<int> unused_vertices() const;
};

// The paper's six animated units (§3), as codes, in the paper's order.
const std::vector<std::string>& default_animation_units();

// True when a and b name the same unit text, ignoring ASCII case and surrounding spaces.
bool same_unit_name(std::string_view a, std::string_view b);

}  // namespace candide
