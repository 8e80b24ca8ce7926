// Tests never touch the user's configuration (the GUI's recent files list once filled with
// /tmp/candide_test_* projects): each unit test runs with a home of its own, set here as the
// test starts, so the programs it runs inherit it whether the tests run under ctest or by
// hand. HOME and XDG_CONFIG_HOME are the test's (tests/CMakeLists.txt gives every other test
// its own the same way); XDG_CACHE_HOME is shared by the unit tests, as caches may be.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "gui_script_run.h"
#include "test_support.h"

namespace candide::test {
namespace {

namespace fs = std::filesystem;

std::string home_of(const ::testing::TestInfo& t) {
  return std::string(CANDIDE_TEST_HOMES) + "/unit/" + t.test_suite_name() + "." + t.name();
}

class TestHomes : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo& t) override {
    const std::string home = home_of(t);
    fs::remove_all(home);  // what an earlier run of the test left
    fs::create_directories(home);
    ::setenv("HOME", home.c_str(), 1);
    ::setenv("XDG_CONFIG_HOME", (home + "/config").c_str(), 1);
    ::setenv("XDG_CACHE_HOME", (std::string(CANDIDE_TEST_HOMES) + "/cache").c_str(), 1);
  }
};

const bool installed = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new TestHomes);  // gtest owns it
  return true;
}();

TEST(TestHome, AGuiSessionWritesItsRecentFilesIntoTheTestsOwnHome) {
  const ::testing::TestInfo& me = *::testing::UnitTest::GetInstance()->current_test_info();
  const char* config = std::getenv("XDG_CONFIG_HOME");
  ASSERT_NE(config, nullptr);
  EXPECT_EQ(std::string(config), home_of(me) + "/config");
  EXPECT_EQ(std::string(std::getenv("HOME")), home_of(me));
  const std::string dir = temp_dir("test_home");
  write_text(dir + "/s.json", R"({"steps":[{"frames":2}]})");
  const CommandResult r = play_gui_script(dir + "/s.json", dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string recent = read_text(std::string(config) + "/candide-studio/recent.json");
  EXPECT_NE(recent.find("franck.mp4"), std::string::npos) << recent;
}

}  // namespace
}  // namespace candide::test
