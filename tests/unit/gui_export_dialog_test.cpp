// File → Export… through the real GUI (headless, OSMesa) on a franck.mp4 project: the dialog's
// format, point set, statuses ("unflagged" included) and frame range decide what the folder
// holds, a CSV export carries its σ sidecar, and Esc during an export cancels it with nothing
// written. Each test checks the exported folder the session left behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "candide/io/project_file.h"
#include "candide/io/pts_file.h"
#include "candide/io/shape_sidecar.h"
#include "candide/io/wfm_reader.h"
#include "test_support.h"

namespace candide::test {
namespace {

namespace fs = std::filesystem;

const std::string kMedia = std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4";

// A project of franck.mp4 whose frames 0…n−1 carry a real auto-fit of frame 0 (all the test
// needs of them): 0 key, 6 lost, 7 propagated but flagged by the review check, 8 adapted, the
// others propagated; σ set, so the sidecar has something to say.
std::string franck_project(const std::string& dir, int n) {
  const CommandResult r = run_candide("gui --headless --script " + std::string(CANDIDE_ASSETS_DIR) +
                                      "/gui/autofit.json --out " + dir + "/seed " + kMedia);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  Project p = load_project(dir + "/seed/project.json");
  const ProjectFrame first = p.frames.at(0);
  p.frames.clear();
  for (int f = 0; f < n; ++f) {
    ProjectFrame pf = first;
    pf.frame = f;
    pf.status = f == 0 ? FrameStatus::key : f == 6 ? FrameStatus::lost : f == 8 ? FrameStatus::adapted : FrameStatus::propagated;
    pf.source = f == 0 ? RecordSource::person : RecordSource::exhaustive;
    if (f == 7) pf.review = 0.2;
    p.frames.push_back(pf);
  }
  p.sigma["Head height"] = 0.1;
  p.media_path = kMedia;
  p.view = {};
  const std::string path = dir + "/franck.candide.json";
  save_project(path, p);
  return path;
}

// Runs `steps` (a JSON array's text) on the project; returns the result.
CommandResult run_steps(const std::string& dir, const std::string& project, const std::string& steps) {
  write_text(dir + "/script.json", "{\"steps\":" + steps + "}");
  return run_candide("gui --headless --script " + dir + "/script.json --out " + dir + "/out --autosave-seconds 600 " + project);
}

// The steps that open the dialog and set its folder field to `folder`.
std::string open_dialog(const std::string& folder) {
  return R"({"frames":2}, {"click":"File"}, {"frames":2}, {"click":"Export…"}, {"frames":2},
            {"click":"export folder"}, {"frames":1}, {"key":"Ctrl+A"}, {"type":")" + folder + R"("}, {"frames":1})";
}

std::vector<int> index_frames(const std::string& folder) {
  std::istringstream in(read_text(folder + "/index.csv"));
  std::string line;
  std::getline(in, line);
  std::vector<int> frames;
  while (std::getline(in, line)) frames.push_back(std::stoi(line.substr(0, line.find(','))));
  return frames;
}

TEST(GuiExportDialog, ItsChoicesDecideTheFolderAndTheCsvCarriesItsShape) {
  const std::string dir = temp_dir("gui_export_dialog");
  const std::string project = franck_project(dir, 10);
  // iBUG-68 .pts of the key and propagated frames that are not flagged, frames 0 to 8 (8 not
  // included): 0–5 (6 is lost, 7 flagged, 8 adapted and outside). Then the CSV of frames 0–9.
  const std::string steps = "[" + open_dialog(dir + "/set") + R"(,
      {"click":"points: ibug68"}, {"click":"adapted"}, {"click":"redetected"}, {"click":"none"},
      {"click":"unflagged: leave out the frames flagged for review"},
      {"click":"export to"}, {"frames":1}, {"key":"Ctrl+A"}, {"type":"8"}, {"frames":1},
      {"click":"Export"}, {"wait_job":true}, {"frames":2}, {"expect_status":"Exported 6 frames as pts"},
      {"click":"format: csv"}, {"click":"adapted"},
      {"click":"export to"}, {"frames":1}, {"key":"Ctrl+A"}, {"type":"10"}, {"frames":1},
      {"click":"export folder"}, {"frames":1}, {"key":"Ctrl+A"}, {"type":")" + dir + R"(/csv"}, {"frames":1},
      {"click":"Export"}, {"wait_job":true}, {"frames":2}, {"expect_status":"Exported 8 frames as csv"}])";
  const CommandResult r = run_steps(dir, project, steps);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  EXPECT_EQ(index_frames(dir + "/set"), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir + "/set")) names.insert(e.path().filename().string());
  std::set<std::string> want = {"index.csv", "points.csv"};
  for (int f = 0; f < 6; ++f) {
    char stem[32];
    std::snprintf(stem, sizeof stem, "frame_%06d", f);
    want.insert(std::string(stem) + ".pts");
    want.insert(std::string(stem) + ".png");
    EXPECT_EQ(read_pts(dir + "/set/" + stem + ".pts").cols(), 68);
  }
  EXPECT_EQ(names, want);  // the iBUG set has no triangles of its own

  // Key, propagated and adapted again, unflagged still ticked, frames 0 to 10: 0–5, 8, 9.
  EXPECT_EQ(index_frames(dir + "/csv"), (std::vector<int>{0, 1, 2, 3, 4, 5, 8, 9}));
  const Project p = load_project(project);
  Model model = read_model_file(p.model_path);
  const auto sigma = read_shape_sidecar(dir + "/csv/fits.csv", model);
  ASSERT_TRUE(sigma.has_value()) << "no σ sidecar beside the GUI's CSV";
  EXPECT_DOUBLE_EQ((*sigma)[*model.find_shape_unit("Head height")], 0.1);
}

TEST(GuiExportDialog, EscCancelsARunningExportAndWritesNothing) {
  const std::string dir = temp_dir("gui_export_cancel");
  const std::string project = franck_project(dir, 3880);
  const std::string steps = "[" + open_dialog(dir + "/set") + R"(,
      {"click":"Export"}, {"frames":3}, {"expect_shown":"export progress"}, {"key":"Escape"},
      {"wait_job":true}, {"frames":2}, {"expect_status":"Export cancelled after"}])";
  const CommandResult r = run_steps(dir, project, steps);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/set")) << "a cancelled export left a folder";
}

}  // namespace
}  // namespace candide::test
