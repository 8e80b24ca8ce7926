// The headless runner's rule for how a script ends (issue: a session that quit early passed
// with its remaining checks unplayed): all its steps played, or a quit at its last step. A
// quit with steps left fails the run in one sentence naming the first unplayed step and the
// UI frame it stopped at. Real GUI, OSMesa, franck.mp4; a fresh session quits at File → Quit
// without a prompt (nothing to save).
#include <gtest/gtest.h>

#include "gui_script_run.h"
#include "test_support.h"

namespace candide::test {
namespace {

const std::string kQuit = R"({"frames":2},{"click":"File"},{"click":"Quit"})";

CommandResult play(const std::string& name, const std::string& steps) {
  const std::string dir = temp_dir("gui_script_runner_" + name);
  write_text(dir + "/s.json", "{\"steps\":[" + steps + "]}");
  return play_gui_script(dir + "/s.json", dir + "/out");
}

TEST(GuiScriptRunner, AQuitWithAStepLeftFailsNamingTheStepAndTheFrame) {
  const CommandResult r = play("step_after_quit", kQuit + R"(,{"expect_status":"never checked"})");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("step 4 {\"expect_status\":\"never checked\"}"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("quit at UI frame "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
}

TEST(GuiScriptRunner, TheSameScriptEndingAtTheQuitPasses) {
  const CommandResult r = play("ends_at_quit", kQuit);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(GuiScriptRunner, ExpectQuitPassesOnlyWhenTheSessionQuits) {
  const CommandResult quits = play("expect_quit", kQuit + R"(,{"expect_quit":true})");
  EXPECT_EQ(quits.exit_code, 0) << quits.err;
  const CommandResult stays = play("expect_quit_stays", R"({"frames":2},{"expect_quit":true})");
  EXPECT_EQ(stays.exit_code, 1);
  EXPECT_NE(stays.err.find("did not quit"), std::string::npos) << stays.err;
}

TEST(GuiScriptRunner, ExpectQuitBeforeTheLastStepIsRefusedBeforeAnyStepIsPlayed) {
  const CommandResult r = play("expect_quit_early", R"({"expect_quit":true},{"frames":2})");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("must be the last"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace candide::test
