// `candide gui` in a build configured with -DCANDIDE_BUILD_GUI=OFF (no Dear ImGui): the
// subcommand is still there, so a script that calls it is told why it cannot run rather than
// meeting CLI11's "unknown subcommand". Compiled instead of gui_command.cpp (app/CMakeLists.txt).
#include "cli/commands.h"
#include "candide/util/input_error.h"

namespace candide::cli {

Runner add_gui_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("gui", "Open the annotation GUI (not in this build: CANDIDE_BUILD_GUI=OFF).");
  cmd->allow_extras();
  return [] () -> int {
    throw InputError("This candide was built without the GUI (CANDIDE_BUILD_GUI=OFF); configure with "
                     "-DCANDIDE_BUILD_GUI=ON and build again to use `candide gui`.");
  };
}

}  // namespace candide::cli
