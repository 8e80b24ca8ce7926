#pragma once
// The adapters, as an enum the code switches on and by the names that options, project files
// and reports use for them: "aam" (the directed search, paper §4), "exhaustive" (§5.1) and
// "decoupled" (§5.2). These functions are the one conversion between the two.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace candide {

enum class Method { aam, exhaustive, decoupled };

const char* to_string(Method m);
// Nothing for a word that names no adapter.
std::optional<Method> parse_method(std::string_view name);
// Throws InputError naming `what` (an option, a file's key) and the three names.
Method method_from_string(const std::string& name, const std::string& what);

// In the order help texts and `candide eval` list them.
const std::vector<Method>& all_methods();
const std::vector<std::string>& adapter_names();

}  // namespace candide
