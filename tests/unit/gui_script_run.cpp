#include "gui_script_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

namespace candide::test {

namespace fs = std::filesystem;

namespace {
void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}
}  // namespace

std::string gui_script(const std::string& name, const std::string& out) {
  const std::string path = std::string(CANDIDE_ASSETS_DIR) + "/gui/" + name + ".json";
  std::string text = read_text(path);
  if (text.find("@MEDIA_DIR@") == std::string::npos && text.find("@DATA_DIR@") == std::string::npos) return path;
  replace_all(text, "@MEDIA_DIR@", std::string(CANDIDE_ASSETS_DIR) + "/media");
  replace_all(text, "@DATA_DIR@", CANDIDE_TEST_DATA);
  fs::create_directories(out);
  const std::string filled = out + "/filled_" + name + ".json";
  write_text(filled, text);
  return filled;
}

CommandResult play_gui_script(const std::string& script, const std::string& out, const GuiRunOptions& o) {
  const CommandResult r = run_candide("gui --headless " + (o.size.empty() ? "" : "--size " + o.size + " ") + o.extra +
                                      " --script '" + script + "' --out '" + out + "' '" + o.media + "'");
  if (r.exit_code == 0) {
    EXPECT_TRUE(fs::exists(out + "/frame_times.csv")) << "no frame_times.csv in " << out;
  }
  return r;
}

std::vector<UiFrame> read_frame_times(const std::string& out) {
  std::istringstream in(read_text(out + "/frame_times.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "ui_frame,ms,job_running,current_frame,shown_frame,mesh_frame");
  std::vector<UiFrame> rows;
  while (std::getline(in, line)) {
    UiFrame f;
    double ms = 0;
    int job = 0;
    if (std::sscanf(line.c_str(), "%d,%lf,%d,%d,%d,%d", &f.index, &ms, &job, &f.current, &f.shown, &f.mesh) != 6) {
      ADD_FAILURE() << "frame_times.csv row '" << line << "'";
      break;
    }
    f.job = job != 0;
    rows.push_back(f);
  }
  return rows;
}

int compare_images(const std::string& a, const std::string& b, const std::string& diff) {
  const CommandResult r = run_candide("compare '" + a + "' '" + b + "'" + (diff.empty() ? "" : " --diff '" + diff + "'"));
  // compare exits 1 for "differ" and for an unreadable image; only the first leaves stderr empty.
  EXPECT_TRUE(r.exit_code == 0 || (r.exit_code == 1 && r.err.empty())) << a << " vs " << b << ": " << r.out << r.err;
  return r.exit_code;
}

}  // namespace candide::test
