#pragma once
// The names of b's entries, [θx θy θz tx ty s α…] (paper Eq. 2 and §2.1), as CSV columns,
// JSON keys and table headers spell them.
#include <string>
#include <vector>

namespace candide {

// Column names of b: rx ry rz tx ty scale, then the AU codes.
std::vector<std::string> parameter_names(const std::vector<std::string>& au_codes);
// Their units, for tables and plots: "deg", "px", "px/unit" (the scale), "" (an AU).
std::string parameter_unit(int parameter);

}  // namespace candide
