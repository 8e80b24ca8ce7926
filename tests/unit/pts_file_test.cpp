// iBUG .pts files: 1-based in the file, 0-based pixel centres inside; damage gives one
// sentence naming the file and the line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "candide/io/pts_file.h"
#include "test_support.h"
#include "candide/util/input_error.h"

using namespace candide;

namespace {

Eigen::Matrix2Xd sample_points(int n) {
  Eigen::Matrix2Xd p(2, n);
  for (int i = 0; i < n; ++i) p.col(i) << 100.0 + i * 1.2345678901234, 50.0 + std::sin(i) * 33.3333333333;
  return p;
}

}  // namespace

TEST(PtsFile, RoundTripIsExactToPrintedPrecision) {
  const Eigen::Matrix2Xd p = sample_points(113);
  const std::string path = test::temp_dir("pts_round_trip") + "/face.pts";
  write_pts(path, p);
  const Eigen::Matrix2Xd back = read_pts(path);
  ASSERT_EQ(back.cols(), 113);
  for (int i = 0; i < 113; ++i)
    for (int k = 0; k < 2; ++k) EXPECT_EQ(back(k, i), test::printed(p(k, i) + 1.0) - 1.0) << i;
  EXPECT_LT((back - p).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(PtsFile, FileIsOneBased) {
  const std::string dir = test::temp_dir("pts_one_based");
  Eigen::Matrix2Xd p(2, 2);
  p << 0, 9.5, 0, 19;
  write_pts(dir + "/w.pts", p);
  EXPECT_EQ(test::read_text(dir + "/w.pts"), "version: 1\nn_points: 2\n{\n1 1\n10.5 20\n}\n");
  // As menpo writes them (two spaces after n_points:, CRLF, no final newline) they still read.
  test::write_text(dir + "/r.pts", "version: 1\r\nn_points:  2\r\n{\r\n1.0 1.0\r\n\r\n10.5 20.0\r\n}");
  const Eigen::Matrix2Xd r = read_pts(dir + "/r.pts");
  ASSERT_EQ(r.cols(), 2);
  EXPECT_EQ(r, p);
}

TEST(PtsFile, NonFiniteCoordinatesAreRefused) {
  Eigen::Matrix2Xd p = sample_points(5);
  p(1, 3) = std::nan("");
  EXPECT_THROW(write_pts(test::temp_dir("pts_nan") + "/x.pts", p), InputError);
}

TEST(PtsFile, BrokenFilesGiveOneSentence) {
  struct Broken {
    const char* name;
    std::string text;
    const char* expected;
  };
  const std::vector<Broken> cases = {
      {"empty", "", "is empty; expected 'version: 1'"},
      {"no_header", "3 4\n5 6\n", "line 1: expected 'version: …', found '3 4'"},
      {"version_2", "version: 2\nn_points: 1\n{\n1 1\n}\n", "line 1: expected 'version: 1', found 'version: 2'"},
      {"no_count", "version: 1\n{\n1 1\n}\n", "line 2: expected 'n_points: …', found '{'"},
      {"bad_count", "version: 1\nn_points: many\n{\n}\n", "line 2: expected 'n_points: N' with a point count"},
      {"no_open_brace", "version: 1\nn_points: 1\n1 1\n}\n", "line 3: expected '{' after the n_points line"},
      {"no_close_brace", "version: 1\nn_points: 2\n{\n1 1\n2 2\n", "line 5: the file ends without the closing '}'"},
      {"too_few", "version: 1\nn_points: 3\n{\n1 1\n2 2\n}\n", "declares n_points: 3 but lists 2 points"},
      {"too_many", "version: 1\nn_points: 1\n{\n1 1\n2 2\n}\n", "declares n_points: 1 but lists more points"},
      {"not_a_number", "version: 1\nn_points: 2\n{\n1 1\n2 2,5\n}\n", "line 5: '2,5' is not a finite number"},
      {"nan", "version: 1\nn_points: 1\n{\nnan 1\n}\n", "line 4: 'nan' is not a finite number"},
      {"three_values", "version: 1\nn_points: 1\n{\n1 2 3\n}\n", "line 4: point 1 needs 2 coordinates 'x y', found 3 values"},
      {"trailing_text", "version: 1\nn_points: 1\n{\n1 2\n}\nmore\n", "line 6: unexpected text 'more' after the closing '}'"},
  };
  const std::string dir = test::temp_dir("pts_broken");
  for (const auto& b : cases) {
    SCOPED_TRACE(b.name);
    const std::string path = dir + "/" + b.name + ".pts";
    test::write_text(path, b.text);
    test::expect_input_error([&] { read_pts(path); }, path, b.expected);
  }
  EXPECT_THROW(read_pts(dir + "/missing.pts"), InputError);
  EXPECT_THROW(read_pts(dir), InputError);  // a folder
}
