#pragma once
// Each subcommand registers itself on the CLI11 app and returns the function that runs it.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace candide::cli {

using Runner = std::function<int()>;

// Registration functions, one per subcommand file.
Runner add_model_command(CLI::App& app);

// The model path: --model if given, else $CANDIDE_MODEL, else the set-up's assets copy.
std::string resolve_model_path(const std::string& option);

}  // namespace candide::cli
