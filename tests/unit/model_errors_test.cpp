// Broken model files: each gives one clear sentence naming the file and line, through the
// library (InputError) and through the command line (exit 1, one line on stderr).
#include <gtest/gtest.h>

#include <sstream>

#include "candide/io/wfm_reader.h"
#include "test_support.h"
#include "candide/util/input_error.h"

using namespace candide;

namespace {

std::string real_text() { return test::read_text(test::model_path()); }

std::string replace_line(const std::string& text, int line_number, const std::string& with) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) out << (n == line_number ? with : line) << "\n";
  return out.str();
}

struct Broken {
  const char* name;
  std::string text;
  const char* expected;  // a fragment the message must contain
};

std::vector<Broken> broken_files() {
  const std::string t = real_text();
  // Line numbers in the official file: 39 is the vertex count, 155 the face count, 156 the
  // first face, 40 the first vertex, 345 the first unit's vertex count.
  return {
      {"empty", "", "is empty"},
      {"binary", std::string("\x7f" "ELF\x02\x01\x01\0\0\0\0", 12) + t.substr(0, 100), "binary data"},
      {"not_a_model", "hello world\n1 2 3\n", "expected the '# VERTEX LIST:' section before any data"},
      {"truncated_in_vertices", t.substr(0, t.rfind('\n', t.find("# FACE LIST:") - 200) + 1), "the end of the file"},
      {"truncated_mid_line", t.substr(0, t.find("# FACE LIST:") - 200), "needs 3 coordinates 'x y z', found 1 value"},
      {"truncated_in_units", t.substr(0, t.find("# AUV3")), "the end of the file"},
      {"vertex_count_too_big", replace_line(t, 39, "114"), "line 154: expected vertex 113 of 114"},
      {"vertex_count_too_small", replace_line(t, 39, "112"), "line 152: expected the '# FACE LIST:' section, found more data"},
      {"face_index_out_of_range", replace_line(t, 163, "0 130 1"), "line 163: face 7 uses vertex 130, but the model has 113 vertices"},
      {"not_a_number", replace_line(t, 40, "0.000000 1.06x -0.371"), "line 40: vertex 0: '1.06x' is not a number"},
      {"nan_coordinate", replace_line(t, 40, "nan 0 0"), "is not a number"},
      {"negative_count", replace_line(t, 155, "-4"), "line 155: expected the number of faces"},
      {"huge_count", replace_line(t, 155, "99999999999"), "line 155: expected the number of faces"},
      {"short_face", replace_line(t, 156, "0 11"), "line 156: face 0 needs 3 vertex indices"},
      {"unit_vertex_out_of_range", replace_line(t, 346, "700 0 0.08 0.02"), "moves vertex 700"},
      {"no_face_section", replace_line(t, 154, "# FACES:"), "line 155: expected the '# FACE LIST:' section, found more data"},
      {"degenerate_face", replace_line(t, 156, "0 0 1"), "line 156: face 0 repeats a vertex"},
  };
}

}  // namespace

TEST(ModelErrors, LibraryReportsFileLineAndWhat) {
  for (const auto& b : broken_files()) {
    SCOPED_TRACE(b.name);
    std::istringstream in(b.text);
    try {
      parse_model(in, std::string(b.name) + ".wfm");
      ADD_FAILURE() << "no error for " << b.name;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(std::string(b.name) + ".wfm"), std::string::npos) << msg;
      EXPECT_NE(msg.find(b.expected), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << "one sentence, one line: " << msg;
    }
  }
}

TEST(ModelErrors, CommandLineExitsNonZeroWithOneLine) {
  const std::string dir = test::temp_dir("broken_models");
  for (const auto& b : broken_files()) {
    SCOPED_TRACE(b.name);
    const std::string path = dir + "/" + b.name + ".wfm";
    test::write_text(path, b.text);
    auto r = test::run_candide("model --model '" + path + "'");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_TRUE(r.out.empty());
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_NE(r.err.find(b.expected), std::string::npos) << r.err;
  }
  auto dir_result = test::run_candide("model --model '" + dir + "'");
  EXPECT_EQ(dir_result.exit_code, 1);
  EXPECT_NE(dir_result.err.find("is a folder"), std::string::npos) << dir_result.err;
}
