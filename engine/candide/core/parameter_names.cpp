#include "candide/core/parameter_names.h"

namespace candide {

std::vector<std::string> parameter_names(const std::vector<std::string>& au_codes) {
  std::vector<std::string> names = {"rx", "ry", "rz", "tx", "ty", "scale"};
  names.insert(names.end(), au_codes.begin(), au_codes.end());
  return names;
}

std::string parameter_unit(int parameter) {
  if (parameter < 3) return "deg";
  if (parameter < 5) return "px";
  if (parameter == 5) return "px/unit";
  return "";
}

}  // namespace candide
