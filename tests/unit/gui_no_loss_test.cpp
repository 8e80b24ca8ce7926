// Nothing a person did is lost, through the real GUI (headless, OSMesa) on franck.mp4:
// the reported loss of a 3207-frame autosave when the video was reopened and auto-fitted,
// the save prompt on quit (also during a run, whose frames are kept), and a key tap shorter
// than a UI frame. Each test checks the files the session left behind.
#include <gtest/gtest.h>

#include <filesystem>

#include "candide/io/project_file.h"
#include "candide/io/project_lock.h"
#include "gui_script_run.h"
#include "test_support.h"

namespace candide::test {
namespace {

namespace fs = std::filesystem;

CommandResult run_script(const std::string& script, const std::string& out, const std::string& extra = "") {
  GuiRunOptions o;
  o.extra = extra;
  return play_gui_script(gui_script(script, out), out, o);
}

int frames_in(const std::string& path) {
  if (!fs::exists(path)) return -1;
  return static_cast<int>(load_project(path).frames.size());
}

// A project like the one franck.mp4's autosave held: 3207 frames fitted by a propagation
// (each a copy of a real auto-fit of frame 0, which is all the test needs of them).
Project franck_autosave(int fitted) {
  const std::string out = temp_dir("gui_no_loss_seed");
  const CommandResult r = run_script("autofit", out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  Project p = load_project(out + "/project.json");
  EXPECT_EQ(p.frames.size(), 1u);
  const ProjectFrame first = p.frames.at(0);
  p.frames.clear();
  for (int f = 0; f < fitted; ++f) {
    ProjectFrame pf = first;
    pf.frame = f;
    pf.status = FrameStatus::propagated;
    pf.source = RecordSource::exhaustive;
    p.frames.push_back(pf);
  }
  return p;
}

constexpr int kFitted = 3207;

TEST(GuiNoLoss, ReopeningTheVideoAndAutoFittingKeepsTheFullerAutosave) {
  // The report: the autosave held 3207 frames; reopening showed an empty session, and after
  // one Auto-fit the next autosave replaced them with 1 (and the .bak too). Here the offer
  // appears (the script's "Not now" click needs it), the person declines, auto-fits and
  // waits past the autosave interval (1 s here), then quits.
  const std::string out = temp_dir("gui_no_loss_decline");
  save_project(out + "/project.autosave.json", franck_autosave(kFitted));
  const CommandResult r = run_script("reopen_decline", out, "--autosave-seconds 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(frames_in(out + "/project.autosave.json"), kFitted);
  if (fs::exists(out + "/project.autosave.json.bak")) {
    EXPECT_GE(frames_in(out + "/project.autosave.json.bak"), kFitted);
  }
  // The new session's own work went beside it.
  EXPECT_EQ(frames_in(out + "/project.autosave-2.json"), 1);
}

TEST(GuiNoLoss, ASaveNeverRemovesAFullerAutosaveItDidNotWrite) {
  // The person declines the 3207-frame autosave, auto-fits one frame and saves: the save
  // supersedes this session's own autosaves only, never the fuller one it declined (a save
  // once removed PROJECT.autosave.json whatever it held).
  const std::string out = temp_dir("gui_no_loss_save_beside_fuller");
  save_project(out + "/project.autosave.json", franck_autosave(kFitted));
  write_text(out + "/s.json", R"({"steps":[{"frames":3}, {"click":"Not now"}, {"frames":2},
    {"click":"Auto-fit"}, {"wait_job":true}, {"frames":2},
    {"key":"Ctrl+S"}, {"frames":2}, {"click":"save as: Save"}, {"frames":2}]})");
  const CommandResult r = play_gui_script(out + "/s.json", out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(frames_in(out + "/project.json"), 1);
  EXPECT_EQ(frames_in(out + "/project.autosave.json"), kFitted);
}

TEST(GuiNoLoss, RestoringTheAutosaveKeepsEveryFrame) {
  const std::string out = temp_dir("gui_no_loss_restore");
  save_project(out + "/project.autosave.json", franck_autosave(kFitted));
  const CommandResult r = run_script("reopen_restore", out, "--autosave-seconds 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project p = load_project(out + "/project.autosave.json");
  ASSERT_EQ(static_cast<int>(p.frames.size()), kFitted);
  EXPECT_EQ(p.frames.at(0).source, RecordSource::dlib68);  // the auto-fit (the landmark start) is in it
  EXPECT_EQ(frames_in(out + "/project.autosave.json.bak"), kFitted);
}

TEST(GuiNoLoss, QuitWithUnsavedChangesAsks) {
  // File → Quit after an auto-fit: the prompt appears; Cancel keeps the session running;
  // then Ctrl+Q asks the same, and its Save writes the project and quits (the script's
  // expect_quit).
  const std::string out = temp_dir("gui_no_loss_quit");
  const CommandResult r = run_script("quit_prompt", out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(frames_in(out + "/project.json"), 1);
}

TEST(GuiNoLoss, QuitDuringARunCancelsItAndKeepsItsFrames) {
  // A run "to the end" of franck.mp4's 4800 frames is still going when File → Quit is
  // clicked; the prompt's Save stops it and writes what it had fitted. The prompt keeps its
  // size while the run ends under it (its Save once moved away from the pointer and the
  // session quit unsaved, on a loaded machine).
  const std::string out = temp_dir("gui_no_loss_quit_run");
  const CommandResult r = run_script("quit_during_run", out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project p = load_project(out + "/project.json");
  EXPECT_GE(static_cast<int>(p.frames.size()), 11);  // frame 0 and the ≥ 10 the run had fitted
  EXPECT_LT(static_cast<int>(p.frames.size()), 4800);  // the run was stopped, not finished
  for (size_t i = 0; i < p.frames.size(); ++i) EXPECT_EQ(p.frames[i].frame, static_cast<int>(i));
}

TEST(GuiNoLoss, AFailedSaveAtQuitKeepsTheSessionOpen) {
  // While another writer (here this test) holds the project's lock, the prompt's Save is
  // refused: the session must not quit (the runner fails a script whose session quits
  // before its last step), the prompt stays up, and the script's last step saves everything
  // elsewhere.
  const std::string out = temp_dir("gui_no_loss_quit_refused");
  const ProjectLock held(out + "/project.json");
  const CommandResult r = run_script("quit_refused_save", out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out + "/project.json"));
  EXPECT_GE(frames_in(out + "/kept.json"), 11);
}

TEST(GuiNoLoss, AFileThatCannotBeOpenedIsRefusedBeforeThePromptAndTheWorkStaysUnsaved) {
  // The report: 51 unsaved frames, File → Open of a .txt asked "Save before opening
  // notes.txt?"; after Discard the open failed, the fits stayed on screen but the unsaved
  // mark was gone, and Quit then closed with no prompt and wrote nothing. Now the file is
  // opened before any prompt: it is refused in one sentence, the mark stays, and Quit asks.
  const std::string dir = temp_dir("gui_no_loss_open_txt");
  write_text(dir + "/notes.txt", "not a video\n");
  write_text(dir + "/s.json", R"({"steps":[
    {"click":"Auto-fit"}, {"wait_job":true}, {"frames":2},
    {"click":"Propagate →"}, {"wait_job":true}, {"frames":2},
    {"expect_shown":"unsaved mark"},
    {"click":"File"}, {"click":"open path"}, {"frames":1}, {"key":"Ctrl+A"}, {"type":")" + dir + R"(/notes.txt"}, {"click":"Open"}, {"frames":3},
    {"expect_hidden":"prompt: Discard"},
    {"expect_status":"neither a video that can be decoded nor an image"},
    {"expect_shown":"unsaved mark"},
    {"click":"File"}, {"click":"Quit"}, {"frames":2},
    {"expect_shown":"prompt: Save"}, {"click":"prompt: Save"}, {"expect_quit":true}]})");
  const CommandResult r = play_gui_script(dir + "/s.json", dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(frames_in(dir + "/out/project.json"), 51);  // the auto-fit and the 50 frames propagated
}

TEST(GuiNoLoss, AChangedMethodOrErrorIsUnsavedWorkAndIsSaved) {
  // Found in a trial: the Adapter section's method and error are the project's (saved with it),
  // yet changing them left the title's unsaved mark off (the range and stop-at-lost set it),
  // so Quit closed without asking and the change was lost.
  const std::string dir = temp_dir("gui_no_loss_method");
  write_text(dir + "/s.json", R"js({"steps":[
    {"frames":2}, {"expect_hidden":"unsaved mark"},
    {"click":"Texture"}, {"frames":2}, {"click":"Pose"}, {"frames":2}, {"click":"Animation units"}, {"frames":2},
    {"click":"method"}, {"frames":1}, {"click":"decoupled"}, {"frames":2},
    {"expect_shown":"unsaved mark"},
    {"click":"error"}, {"frames":1}, {"click":"Eq. 4 (texture model)"}, {"frames":2},
    {"click":"File"}, {"click":"Quit"}, {"frames":2},
    {"expect_shown":"prompt: Save"}, {"click":"prompt: Save"}, {"expect_quit":true}]})js");
  const CommandResult r = play_gui_script(dir + "/s.json", dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project saved = load_project(dir + "/out/project.json");
  EXPECT_EQ(saved.adapter.method, Method::decoupled);
  EXPECT_EQ(saved.adapter.error, "pca");
}

TEST(GuiNoLoss, AKeyTapWithinOneFrameStillSaves) {
  // Ctrl+S pressed and released between two UI frames (the script's "tap"): without the
  // key queue ImGui 1.86 never saw S down and nothing was saved.
  const std::string out = temp_dir("gui_no_loss_tap");
  const CommandResult r = run_script("tap_save", out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(frames_in(out + "/project.json"), 1);
}

TEST(GuiNoLoss, AHurriedTapThatLetsGoOfCtrlFirstStillSaves) {
  // Ctrl down, S down, Ctrl up, S up within one frame: the order xdotool sends and a hurried
  // hand types. The queue once gave one frame S down and Ctrl up together, which read as a
  // bare S, so nothing was saved.
  const std::string out = temp_dir("gui_no_loss_hurried_tap");
  const CommandResult r = run_script("hurried_tap_save", out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(frames_in(out + "/project.json"), 1);
}

TEST(GuiNoLoss, EscClosesTheTopmostOverlayBeforeItCancelsARun) {
  // The report: Esc with the help overlay open during a run cancelled the run ("fitted 1079
  // frames: cancelled") and left the overlay up. During a run to the end of the video, Esc
  // closes the help overlay, then the File menu, then the quit prompt (as its Cancel), the
  // run going on after each (the script's wait_done fails if it ended); only the next Esc
  // cancels it.
  const std::string out = temp_dir("gui_no_loss_escape");
  const CommandResult r = run_script("escape_order", out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(GuiNoLoss, AKeyPressedDuringARunSaysWhyItWasRefused) {
  // Ctrl+B while a run to the end of the video goes on cannot start a second one. It used to
  // be dropped without a word, so a press as a run ended looked like a lost key; the script
  // fails unless the status bar says so at once and again when the run ends. Ctrl+Z and K
  // during the run are refused in the same words as every other action: "was not done" (K
  // once said it "waits until the run ends", and nothing was queued).
  const std::string out = temp_dir("gui_no_loss_refused");
  const CommandResult r = run_script("refused_during_run", out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace candide::test
