#pragma once
// The output of `candide bench`: a text table (ours, the baseline of the same run, their
// ratio, the paper's figure and its ratio to ours) or the same as JSON.
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "cli/bench_cases.h"

namespace candide::cli {

// `context`: the scene and the machine (printed above the table, kept whole in the JSON).
nlohmann::json bench_json(const std::vector<BenchCase>& cases, const nlohmann::json& context);
void print_bench_table(std::ostream& out, const std::vector<BenchCase>& cases, const nlohmann::json& context);

}  // namespace candide::cli
