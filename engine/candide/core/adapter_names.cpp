#include "candide/core/adapter_names.h"

#include "candide/util/input_error.h"

namespace candide {

const char* to_string(Method m) {
  switch (m) {
    case Method::aam: return "aam";
    case Method::exhaustive: return "exhaustive";
    case Method::decoupled: return "decoupled";
  }
  return "?";
}

std::optional<Method> parse_method(std::string_view name) {
  for (Method m : all_methods())
    if (name == to_string(m)) return m;
  return std::nullopt;
}

Method method_from_string(const std::string& name, const std::string& what) {
  if (const auto m = parse_method(name)) return *m;
  throw InputError("Unknown method '" + name + "' in " + what + ": use aam, exhaustive or decoupled.");
}

const std::vector<Method>& all_methods() {
  static const std::vector<Method> methods = {Method::aam, Method::exhaustive, Method::decoupled};
  return methods;
}

const std::vector<std::string>& adapter_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (Method m : all_methods()) n.push_back(to_string(m));
    return n;
  }();
  return names;
}

}  // namespace candide
