// The codecs module (engine/candide/io/codecs_module.h): OpenCV's imgcodecs and videoio are
// opened only when an image is read or written, from beside the executable (issue 26). A copy
// of `candide` in a folder of its own starts without the module, and when asked for an image
// says in one sentence that the module is missing; a damaged module is one sentence too; the
// real module in the build tree's layout next to the copy makes the same command work.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"

namespace candide::test {
namespace {

namespace fs = std::filesystem;

// `candide` linked (or, across file systems, copied) to DIR/candide.
std::string binary_in(const std::string& dir) {
  const fs::path copy = fs::path(dir) / "candide";
  std::error_code ec;
  fs::create_hard_link(CANDIDE_BINARY, copy, ec);
  if (ec) fs::copy_file(CANDIDE_BINARY, copy);
  return copy.string();
}

void expect_one_sentence(const CommandResult& r, const std::string& expected) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
}

TEST(CodecsModule, OpenedOnFirstUseBesideTheExecutable) {
  if (fs::exists(CANDIDE_CODECS_INSTALLED))
    GTEST_SKIP() << "an installed module (" << CANDIDE_CODECS_INSTALLED << ") would be found by the copy";
  const std::string dir = temp_dir("codecs_module");
  const std::string candide = binary_in(dir);
  const std::string image = std::string(CANDIDE_ASSETS_DIR) + "/media/audrey.jpg";
  const std::string compare = "compare '" + image + "' '" + image + "'";

  // Starting needs no module: it is not a library the binary loads.
  EXPECT_EQ(run_program(candide, "--help").exit_code, 0);
  expect_one_sentence(run_program(candide, compare), "the codecs module");

  // Where the build tree keeps it, relative to its top (where `candide` is).
  const fs::path module = fs::path(dir) / fs::path(CANDIDE_CODECS_MODULE).lexically_relative(CANDIDE_BUILD_DIR);
  fs::create_directories(module.parent_path());
  write_text(module.string(), "not a shared library");
  expect_one_sentence(run_program(candide, compare), "Cannot load the image and video codecs module");

  fs::remove(module);
  fs::copy_file(CANDIDE_CODECS_MODULE, module);
  const CommandResult r = run_program(candide, compare);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("psnr inf"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace candide::test
