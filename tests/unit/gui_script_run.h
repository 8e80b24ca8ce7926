#pragma once
// The one way the tests play a GUI script (issue: a second harness, 557 lines of CMake with
// its checks in fixed-point arithmetic, ran beside the C++ tests): `candide gui --headless`
// on the real GUI (OSMesa, llvmpipe on one thread), then the files it left are read in C++.
// The GUI's settings go into the test's own home (test_home.cpp).
#include <string>
#include <vector>

#include "test_support.h"

namespace candide::test {

struct GuiRunOptions {
  std::string media = std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4";  // or a project
  std::string size;   // "WxH"; empty: the GUI's default 1280x800
  std::string extra;  // more options, e.g. "--autosave-seconds 1"
};

// assets/gui/NAME.json, with @MEDIA_DIR@ (assets/media) and @DATA_DIR@ (tests/data) filled in
// (into a copy beside `out` when it names them): the path to play.
std::string gui_script(const std::string& name, const std::string& out);

// Plays the script at `script` into `out`; a run that exits 0 has written frame_times.csv.
CommandResult play_gui_script(const std::string& script, const std::string& out, const GuiRunOptions& options = {});

// frame_times.csv, one row per UI frame (headless_runner.cpp); its header checked.
struct UiFrame {
  int index = 0;
  bool job = false;
  int current = 0, shown = 0, mesh = -1;  // the current frame, the picture drawn, the mesh drawn (-1: none)
};
std::vector<UiFrame> read_frame_times(const std::string& out);

// `candide compare A B`: 0 the same, 1 they differ; a file it cannot read fails the test.
int compare_images(const std::string& a, const std::string& b, const std::string& diff = "");

}  // namespace candide::test
