#include "candide/io/pts_file.h"

#include <charconv>
#include <cmath>
#include <vector>

#include "candide/io/atomic_file.h"
#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide {
namespace {

// A .pts with more points than this is damage, not a landmark file; it must not drive an
// allocation.
constexpr long kMaxPoints = 1000000;

struct Line {
  int number;
  std::string_view text;
};

std::string quoted(std::string_view s) { return "'" + to_utf8(s.substr(0, 40)) + "'"; }

class PtsReader {
 public:
  explicit PtsReader(std::string path) : path_(std::move(path)), content_(read_text_file(path_, "landmark file")) {
    const std::string_view all = without_bom(content_);  // a mark from a Windows editor is not text
    int number = 1;
    for (size_t start = 0; start < all.size(); ++number) {
      size_t end = all.find('\n', start);
      if (end == std::string_view::npos) end = all.size();
      std::string_view t = trim(all.substr(start, end - start));
      if (!t.empty()) lines_.push_back({number, t});  // blank lines carry nothing
      start = end + 1;
    }
    last_line_ = number - 1;
  }

  Eigen::Matrix2Xd read() {
    if (content_.find('\0') != std::string::npos) fail_file("is not a .pts landmark file (it contains binary data)");
    if (lines_.empty()) fail_file("is empty; expected 'version: 1'");
    expect_field(0, "version");
    auto version = parse_double(value_of(0));
    if (!version || *version != 1) fail(lines_[0].number, "expected 'version: 1', found " + quoted(lines_[0].text));
    if (lines_.size() < 2) fail(last_line_, "the file ends before 'n_points: N'");
    expect_field(1, "n_points");
    auto declared = parse_int(value_of(1));
    if (!declared || *declared < 0 || *declared > kMaxPoints)
      fail(lines_[1].number, "expected 'n_points: N' with a point count, found " + quoted(lines_[1].text));
    if (lines_.size() < 3 || lines_[2].text != "{")
      fail(lines_.size() < 3 ? last_line_ : lines_[2].number, "expected '{' after the n_points line");

    std::vector<double> xy;
    size_t k = 3;
    for (; k < lines_.size() && lines_[k].text != "}"; ++k) {
      const Line& l = lines_[k];
      auto tokens = split_tokens(l.text);
      if (tokens.size() != 2)
        fail(l.number, "point " + std::to_string(xy.size() / 2 + 1) + " needs 2 coordinates 'x y', found " +
                           std::to_string(tokens.size()) + " values");
      for (auto tok : tokens) {
        auto v = parse_double(tok);
        if (!v) fail(l.number, quoted(tok) + " is not a finite number");
        xy.push_back(*v - 1.0);  // 1-based file coordinates to 0-based pixel centres
      }
      if (static_cast<long>(xy.size() / 2) > *declared) break;  // reported below, without reading on
    }
    const long listed = static_cast<long>(xy.size() / 2);
    if (listed != *declared)
      fail_file("declares n_points: " + std::to_string(*declared) + " but lists " +
                (listed > *declared ? "more points" : std::to_string(listed) + (listed == 1 ? " point" : " points")));
    if (k >= lines_.size()) fail(last_line_, "the file ends without the closing '}'");
    if (k + 1 < lines_.size()) fail(lines_[k + 1].number, "unexpected text " + quoted(lines_[k + 1].text) + " after the closing '}'");
    return Eigen::Map<Eigen::Matrix2Xd>(xy.data(), 2, static_cast<Eigen::Index>(listed));
  }

 private:
  [[noreturn]] void fail_file(const std::string& what) const {
    throw InputError("Landmark file '" + path_ + "' " + what + ".");
  }
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError("Landmark file '" + path_ + "', line " + std::to_string(line) + ": " + what + ".");
  }

  void expect_field(size_t k, const char* name) const {
    const std::string_view t = lines_[k].text;
    const size_t colon = t.find(':');
    if (colon == std::string_view::npos || trim(t.substr(0, colon)) != name)
      fail(lines_[k].number, std::string("expected '") + name + ": …', found " + quoted(t));
  }
  std::string_view value_of(size_t k) const {
    const std::string_view t = lines_[k].text;
    return trim(t.substr(t.find(':') + 1));
  }

  std::string path_;
  std::string content_;
  std::vector<Line> lines_;
  int last_line_ = 1;
};

void append_number(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9);  // locale-free
  out.append(buf, r.ptr);
}

}  // namespace

Eigen::Matrix2Xd read_pts(const std::string& path) { return PtsReader(path).read(); }

void write_pts(const std::string& path, const Eigen::Matrix2Xd& landmarks) {
  if (!landmarks.allFinite())
    throw InputError("Cannot write the landmark file '" + path + "': a coordinate is not finite.");
  std::string out = "version: 1\nn_points: " + std::to_string(landmarks.cols()) + "\n{\n";
  for (Eigen::Index i = 0; i < landmarks.cols(); ++i) {
    append_number(out, landmarks(0, i) + 1.0);
    out.push_back(' ');
    append_number(out, landmarks(1, i) + 1.0);
    out.push_back('\n');
  }
  out.append("}\n");
  write_file_atomically(path, out);
}

}  // namespace candide
