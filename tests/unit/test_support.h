#pragma once
// Shared helpers for the tests: where the real model and media are, running the binary.
#include <gtest/gtest.h>

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

#include "candide/io/project_file.h"
#include "candide/model/model.h"
#include "candide/texture/normalized_image.h"

namespace candide::test {

// The real Candide-3 file that set-up copies into assets/ (tests never use a stand-in).
std::string model_path();
const Model& real_model();

// A fresh temporary directory for one test (removed by the OS's tmp cleaning, not by us,
// so a failing test leaves its files to look at).
std::string temp_dir(const std::string& name);

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};
// Runs `candide` with the given arguments (already shell-quoted where needed).
CommandResult run_candide(const std::string& args);
// The same for another executable (a copy of `candide` elsewhere, say).
CommandResult run_program(const std::string& program, const std::string& args);
// Starts `candide ARGS` (each argument one string, no shell) with its output thrown away and
// returns its pid without waiting, -1 if it could not start: for tests that watch a run.
pid_t spawn_candide(const std::vector<std::string>& args);

void write_text(const std::string& path, const std::string& text);

// Whether `candide` was built with the GUI (CANDIDE_BUILD_GUI). The tests that drive
// `candide gui` skip, saying so, in a build without it.
bool gui_built();
#define CANDIDE_SKIP_WITHOUT_GUI() \
  do {                             \
    if (!::candide::test::gui_built()) GTEST_SKIP() << "candide was built without the GUI (CANDIDE_BUILD_GUI=OFF)"; \
  } while (0)

// What a value becomes after the readers' 9-significant-digit printing and reading back.
double printed(double v);

// Expects `read` to throw an InputError that is one sentence (one line, ending in a full
// stop), names `path` and contains `expected`: what every reader must answer bad input with.
void expect_input_error(const std::function<void()>& read, const std::string& path, const std::string& expected);
std::string read_text(const std::string& path);

// The rendered sequence several tests measure on: audrey.jpg fitted from a detection into
// DIR/fit.json, then `frames` frames of `candide synth --random-shape SEED` (a person with
// shape units of her own) into DIR/seq. A failed command fails the test (call it inside
// ASSERT_NO_FATAL_FAILURE).
void make_random_shape_sequence(const std::string& dir, int frames, int seed);

// Correlation of image `a` warped shape-free at points `pa` with `b` at `pb` (each texture
// zero mean, unit variance): 1 when the two show the same texture at the same mesh places.
double shape_free_correlation(const NormalizedImage& ni, const cv::Mat& a, const Eigen::Matrix2Xd& pa, const cv::Mat& b,
                              const Eigen::Matrix2Xd& pb);
// `tracked`'s project (its media, model, settings) holding only a person's key frames: the fit
// of frame fit_from[i] of a track becomes key frame keys[i], its source person, unscored.
Project key_frames_project(const Project& tracked, const std::vector<int>& keys, const std::vector<int>& fit_from);
// Frame f of a project, or null.
const ProjectFrame* project_frame(const Project& p, int f);

// Opens `project` (saved as DIR/NAME.json) in the headless GUI, runs the script's `steps` (its
// step objects, comma-separated, between waiting for the window and saving), and returns the
// project the GUI saved (DIR/NAME_out/project.json). A GUI that fails fails the test.
Project project_after_gui_steps(const std::string& dir, const std::string& name, const Project& project,
                                const std::string& steps);

// `candide ARGS` refused as bad input should: exit 1 and one line on stderr holding `expected`.
void expect_one_sentence_exit_1(const std::string& args, const std::string& expected);

}  // namespace candide::test
