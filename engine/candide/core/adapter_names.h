#pragma once
// The adapters by the names that options, project files and reports use for them: "aam"
// (the directed search, paper §4), "exhaustive" (§5.1) and "decoupled" (§5.2).
#include <string>
#include <vector>

namespace candide {

// In the order help texts and `candide eval` list them.
const std::vector<std::string>& adapter_names();
bool is_adapter_name(const std::string& name);

}  // namespace candide
