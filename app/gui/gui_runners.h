#pragma once
// The two ways the GUI runs: in a GLFW window, or headless on OSMesa playing a script.
#include <memory>
#include <string>

#include "gui/session.h"

namespace candide::gui {

// A window until it is closed; returns the exit code. With frame_times_path, writes one row
// per drawn UI frame there at exit (what the window's frames cost, measured under Xvfb).
int run_window(std::unique_ptr<Session> session, cv::Size size, double autosave_seconds = 60,
               const std::string& frame_times_path = {});

// The same GUI at a fixed size on OSMesa, fed by the script; writes the screenshots, any
// saved projects and frame_times.csv (one row per UI frame) into out_dir.
int run_headless(std::unique_ptr<Session> session, const std::string& script_path, const std::string& out_dir,
                 cv::Size size, double autosave_seconds = 60);

}  // namespace candide::gui
