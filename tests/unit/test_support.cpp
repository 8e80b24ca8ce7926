#include "test_support.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "candide/io/wfm_reader.h"
#include "candide/util/input_error.h"

extern char** environ;

namespace candide::test {

std::string model_path() { return std::string(CANDIDE_ASSETS_DIR) + "/candide3.wfm"; }

const Model& real_model() {
  static const Model model = [] {
    if (!std::filesystem::exists(model_path()))
      throw std::runtime_error("The real model is missing at " + model_path() + ": run `bash .ci/setup test`.");
    return read_model_file(model_path());
  }();
  return model;
}

std::string temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("candide_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double printed(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return std::strtod(buf, nullptr);
}

void expect_input_error(const std::function<void()>& read, const std::string& path, const std::string& expected) {
  try {
    read();
    ADD_FAILURE() << "no error for " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(expected), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(msg.back(), '.') << msg;
  }
}

bool gui_built() { return CANDIDE_WITH_GUI; }

CommandResult run_candide(const std::string& args) { return run_program(CANDIDE_BINARY, args); }

CommandResult run_program(const std::string& program, const std::string& args) {
  static int counter = 0;
  const std::string dir = temp_dir("run_" + std::to_string(counter++));
  const std::string out = dir + "/out", err = dir + "/err";
  const std::string cmd = "'" + program + "' " + args + " >'" + out + "' 2>'" + err + "'";
  int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

void make_random_shape_sequence(const std::string& dir, int frames, int seed) {
  const std::string audrey = std::string(CANDIDE_ASSETS_DIR) + "/media/audrey.jpg";
  CommandResult r = run_candide("fit " + audrey + " --detect -o " + dir + "/fit.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_candide("synth --image " + audrey + " --fit " + dir + "/fit.json --frames " + std::to_string(frames) +
                  " --random-shape " + std::to_string(seed) + " --renderer cpu -o " + dir + "/seq");
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

double shape_free_correlation(const NormalizedImage& ni, const cv::Mat& a, const Eigen::Matrix2Xd& pa, const cv::Mat& b,
                              const Eigen::Matrix2Xd& pb) {
  Eigen::VectorXf xa, xb;
  EXPECT_TRUE(ni.warp(a, pa, xa));
  EXPECT_TRUE(ni.warp(b, pb, xb));
  return xa.dot(xb) / xa.size();
}

const ProjectFrame* project_frame(const Project& p, int f) {
  for (const auto& pf : p.frames)
    if (pf.frame == f) return &pf;
  return nullptr;
}

Project key_frames_project(const Project& tracked, const std::vector<int>& keys, const std::vector<int>& fit_from) {
  Project p = tracked;
  p.frames.clear();
  for (size_t i = 0; i < keys.size(); ++i) {
    const ProjectFrame* src = project_frame(tracked, fit_from[i]);
    EXPECT_TRUE(src && src->has_fit) << "the seed track has no fit on frame " << fit_from[i];
    if (!src || !src->has_fit) continue;
    ProjectFrame k = *src;
    k.frame = keys[i];
    k.status = FrameStatus::key;
    k.source = RecordSource::person;
    k.error = k.review = k.lost_threshold = std::numeric_limits<double>::quiet_NaN();
    p.frames.push_back(k);
  }
  return p;
}

Project project_after_gui_steps(const std::string& dir, const std::string& name, const Project& project,
                                const std::string& steps) {
  save_project(dir + "/" + name + ".json", project);
  const std::string script = dir + "/" + name + "_script.json";
  write_text(script, "{\"steps\":[{\"frames\":2}," + steps + ",{\"frames\":2},{\"save\":\"project.json\"}]}");
  const CommandResult r = run_candide("gui --headless --script " + script + " --out " + dir + "/" + name + "_out " + dir +
                                      "/" + name + ".json");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  return load_project(dir + "/" + name + "_out/project.json");
}

void expect_one_sentence_exit_1(const std::string& args, const std::string& expected) {
  SCOPED_TRACE(args);
  const auto r = run_candide(args);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
}

pid_t spawn_candide(const std::vector<std::string>& args) {
  std::vector<std::string> all = {CANDIDE_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

}  // namespace candide::test
