#include "candide/model/model.h"

#include <cctype>

#include "candide/util/text.h"

namespace candide {

bool same_unit_name(std::string_view a, std::string_view b) {
  a = trim(a);
  b = trim(b);
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

static std::optional<int> find_unit(const std::vector<DeformationUnit>& units, std::string_view key) {
  for (size_t i = 0; i < units.size(); ++i) {
    const auto& u = units[i];
    if ((!u.code.empty() && same_unit_name(u.code, key)) || same_unit_name(u.name, key) ||
        same_unit_name(u.label, key))
      return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<int> Model::find_animation_unit(std::string_view key) const {
  return find_unit(animation_units, key);
}

std::optional<int> Model::find_shape_unit(std::string_view key) const {
  return find_unit(shape_units, key);
}

std::vector<int> Model::unused_vertices() const {
  std::vector<bool> used(vertex_count(), false);
  for (const auto& t : triangles)
    for (int v : t) used[v] = true;
  std::vector<int> out;
  for (int i = 0; i < vertex_count(); ++i)
    if (!used[i]) out.push_back(i);
  return out;
}

const std::vector<std::string>& default_animation_units() {
  // Jaw drop, lip stretcher, lip corner depressor, upper lip raiser, brow lowerer,
  // outer brow raiser: the α of the paper's §3.
  static const std::vector<std::string> units = {"AUV11", "AUV2", "AUV14", "AUV0", "AUV3", "AUV5"};
  return units;
}

}  // namespace candide
