// Saving in the GUI (issue: the first Ctrl+S wrote franck.candide.json into the working
// directory without asking, there was no Save As, and .bak files, autosaves and one
// models-ID folder per Train piled up beside the project). Real GUI, headless, franck.mp4;
// a headless session's proposed place is its --out folder (a window's is beside the video).
#include <gtest/gtest.h>

#include <filesystem>

#include "candide/io/project_file.h"
#include "gui_script_run.h"
#include "test_support.h"

namespace candide::test {
namespace {

namespace fs = std::filesystem;

CommandResult play(const std::string& dir, const std::string& steps) {
  write_text(dir + "/s.json", "{\"steps\":[" + steps + "]}");
  return play_gui_script(dir + "/s.json", dir + "/out");
}

const std::string kAutoFit = R"({"click":"Auto-fit"}, {"wait_job":true}, {"frames":2})";
// A path typed into the field labelled `field`, replacing what it held.
std::string typed(const std::string& field, const std::string& path) {
  return R"({"click":")" + field + R"("}, {"frames":1}, {"key":"Ctrl+A"}, {"type":")" + path + R"("}, {"frames":1})";
}

std::vector<std::string> beside(const std::string& dir, const std::string& prefix) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(prefix, 0) == 0) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(GuiSave, TheFirstSaveAsksWhereAndSaysWhereItWrote) {
  const std::string dir = temp_dir("gui_save_first");
  const std::string project = dir + "/out/project.json";
  const CommandResult r = play(dir, kAutoFit + R"(, {"key":"Ctrl+S"}, {"frames":2},
    {"expect_shown":"save as: path"}, {"expect_status":"Auto-fit"}, {"click":"save as: Save"}, {"frames":2},
    {"expect_hidden":"save as: path"}, {"expect_status":"Saved 1 fitted frames to )" + project + R"(."})");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(load_project(project).frames.size(), 1u);
}

TEST(GuiSave, SaveAsWritesElsewhereAndReplacesAnotherFileOnlyWhenAskedTwice) {
  const std::string dir = temp_dir("gui_save_as");
  const std::string out = dir + "/out";
  const CommandResult r = play(dir, kAutoFit + R"(, {"key":"Ctrl+S"}, {"frames":2}, {"click":"save as: Save"}, {"frames":2},
    {"click":"File"}, {"click":"Save project as…"}, {"frames":2}, )" + typed("save as: path", out + "/other.json") + R"(,
    {"click":"save as: Save"}, {"frames":2}, {"expect_status":"Saved 1 fitted frames to )" + out + R"(/other.json."},
    {"key":"K"}, {"frames":1},
    {"click":"File"}, {"click":"Save project as…"}, {"frames":2}, )" + typed("save as: path", out + "/project.json") + R"(,
    {"click":"save as: Save"}, {"frames":2}, {"expect_shown":"save as: path"},
    {"click":"save as: Save"}, {"frames":2}, {"expect_hidden":"save as: path"},
    {"expect_status":"Saved 1 fitted frames to )" + out + R"(/project.json."})");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(load_project(out + "/other.json").frames.at(0).status, FrameStatus::adapted);
  // The second Save As replaced project.json with the session, frame 0 marked key since.
  EXPECT_EQ(load_project(out + "/project.json").frames.at(0).status, FrameStatus::key);
}

TEST(GuiSave, ASaveRemovesTheAutosavesAndModelsItSupersedes) {
  // Two Trains make two models folders; two adapts write the autosave twice (the second
  // leaves a .bak). The save names the second folder: the first is named by no project
  // beside it, and the autosaves hold this session's earlier work: all removed.
  const std::string dir = temp_dir("gui_save_tidy");
  const std::string out = dir + "/out";
  const CommandResult r = play(dir, kAutoFit + R"(, {"key":"K"}, {"frames":1}, {"click":"Train"}, {"wait_job":true},
    {"key":"Right"}, {"frames":2}, {"key":"A"}, {"wait_job":true}, {"frames":2}, {"key":"K"}, {"frames":1},
    {"key":"Right"}, {"frames":2}, {"key":"A"}, {"wait_job":true}, {"frames":2},
    {"click":"Train"}, {"wait_job":true}, {"frames":2},
    {"key":"Ctrl+S"}, {"frames":2}, {"click":"save as: Save"}, {"frames":2})");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project saved = load_project(out + "/project.json");
  ASSERT_FALSE(saved.trained_models_dir.empty());
  EXPECT_EQ(beside(out, "project.models"), std::vector<std::string>{saved.trained_models_dir});
  EXPECT_EQ(beside(out, "project.autosave"), std::vector<std::string>{});
  EXPECT_TRUE(fs::exists(trained_models_path(saved, out + "/project.json") + "/texture.bin"));
}

}  // namespace
}  // namespace candide::test
