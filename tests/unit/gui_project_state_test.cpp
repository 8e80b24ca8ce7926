// What a person set up in the GUI comes back when the project is reopened: the texture
// model and AAM they trained (kept in a folder beside the project, named relatively), the
// propagation range, the vertices they pinned and the frame they were on. Real GUI
// (headless, OSMesa) on franck.mp4, two sessions, the files on disk checked.
#include <gtest/gtest.h>

#include <filesystem>

#include "candide/io/project_file.h"
#include "gui_script_run.h"
#include "test_support.h"

namespace candide::test {
namespace {

namespace fs = std::filesystem;

const std::string kMedia = std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4";

CommandResult run_gui(const std::string& script, const std::string& out, const std::string& open) {
  GuiRunOptions o;
  o.media = open;
  return play_gui_script(gui_script(script, out), out, o);
}

TEST(GuiProjectState, TrainedModelsRangePinsAndFrameComeBackOnReopen) {
  const std::string out = temp_dir("gui_state_save");
  CommandResult r = run_gui("state_save", out, kMedia);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project saved = load_project(out + "/project.json");
  // The drag pinned vertex 65 on frame 0; the person then stepped three frames on.
  ASSERT_TRUE(saved.view.present);
  EXPECT_EQ(saved.view.current_frame, 3);
  EXPECT_EQ(saved.view.range, "next_key");
  ASSERT_EQ(saved.view.pins.count(0), 1u);
  EXPECT_EQ(saved.view.pins.at(0), std::vector<int>{65});
  // The models sit beside the project, named relatively, and hold what train writes.
  ASSERT_FALSE(saved.trained_models_dir.empty());
  EXPECT_FALSE(fs::path(saved.trained_models_dir).is_absolute()) << saved.trained_models_dir;
  const std::string models = trained_models_path(saved, out + "/project.json");
  EXPECT_TRUE(fs::exists(models + "/texture.bin")) << models;
  EXPECT_TRUE(fs::exists(models + "/aam.bin")) << models;

  // The folder moves with the project: reopen a copy elsewhere.
  const std::string moved = temp_dir("gui_state_moved");
  fs::copy(out, moved, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const std::string again = temp_dir("gui_state_reopen");
  r = run_gui("state_reopen", again, moved + "/project.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project reopened = load_project(again + "/reopened.json");
  EXPECT_EQ(reopened.view.current_frame, 3);
  EXPECT_EQ(reopened.view.range, "next_key");
  EXPECT_EQ(reopened.view.pins, saved.view.pins);
  // A models folder that could not be read is dropped on reopen (with a status line), so
  // naming it here means the reopened session tracks with the trained models.
  EXPECT_EQ(trained_models_path(reopened, again + "/reopened.json"),
            (fs::path(moved) / saved.trained_models_dir).lexically_normal().string());
}

TEST(GuiProjectState, UnreadableModelsFolderReopensWithoutThem) {
  const std::string out = temp_dir("gui_state_broken");
  CommandResult r = run_gui("state_save", out, kMedia);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project saved = load_project(out + "/project.json");
  const std::string models = trained_models_path(saved, out + "/project.json");
  ASSERT_FALSE(models.empty());
  write_text(models + "/texture.bin", "not a texture model");
  const std::string before = read_text(out + "/project.json");
  const std::string again = temp_dir("gui_state_broken_reopen");
  r = run_gui("state_reopen", again, out + "/project.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project reopened = load_project(again + "/reopened.json");
  EXPECT_TRUE(reopened.trained_models_dir.empty());
  EXPECT_EQ(reopened.frames.size(), saved.frames.size());  // the fits are all there
  EXPECT_EQ(read_text(out + "/project.json"), before);    // and the saved project untouched
}

}  // namespace
}  // namespace candide::test
