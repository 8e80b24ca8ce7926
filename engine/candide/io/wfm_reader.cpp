#include "candide/io/wfm_reader.h"

#include <Eigen/Geometry>
#include <cctype>
#include <sstream>

#include "candide/io/atomic_file.h"
#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide {
namespace {

// A count larger than this is a corrupt file, not a model (and must not drive an allocation).
constexpr long kMaxCount = 1000000;

const char* const kSections[] = {"VERTEX LIST:", "FACE LIST:", "ANIMATION UNITS LIST:",
                                 "SHAPE UNITS LIST:"};

struct Line {
  int number = 0;
  std::string_view text;
};

std::string values_text(size_t n) { return std::to_string(n) + (n == 1 ? " value" : " values"); }

bool is_comment(std::string_view t) { return !t.empty() && t[0] == '#'; }

std::string_view comment_body(std::string_view t) { return trim(t.substr(1)); }

bool is_section_header(std::string_view t) {
  if (!is_comment(t)) return false;
  std::string_view body = comment_body(t);
  for (const char* s : kSections)
    if (body == s) return true;
  return body == "ANIMATION PARAMETERS:" || body == "SHAPE PARAMETERS:" || body == "TEXTURE:" ||
         body == "GLOBAL MOTION:" || body == "END OF FILE";
}

class Parser {
 public:
  Parser(std::string content, std::string name) : content_(std::move(content)), name_(std::move(name)) {
    const std::string_view all = without_bom(content_);  // a mark from a Windows editor is not text
    size_t start = 0;
    int number = 1;
    while (start <= all.size()) {
      size_t end = all.find('\n', start);
      if (end == std::string_view::npos) end = all.size();
      lines_.push_back({number++, trim(all.substr(start, end - start))});
      start = end + 1;
    }
  }

  Model parse() {
    if (content_.find('\0') != std::string::npos)
      fail_file("is not a Candide model file (it contains binary data)");
    if (trim(content_).empty()) fail_file("is empty; expected a Candide model starting with '# VERTEX LIST:'");
    Model model;
    model.source = name_;
    expect_section(kSections[0], /*first=*/true);
    read_vertices(model);
    expect_section(kSections[1]);
    read_faces(model);
    expect_section(kSections[2]);
    read_units(model, model.animation_units, "animation unit");
    expect_section(kSections[3]);
    read_units(model, model.shape_units, "shape unit");
    // The sections that follow (default parameters, texture, global motion) carry nothing
    // the tool uses; they are not required.
    orient_triangles(model);
    return model;
  }

 private:
  [[noreturn]] void fail_file(const std::string& what) const {
    throw InputError("Model file '" + name_ + "' " + what + ".");
  }
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError("Model file '" + name_ + "', line " + std::to_string(line) + ": " + what + ".");
  }
  int last_line() const { return lines_.empty() ? 1 : lines_.back().number; }

  // Moves to the next data line, collecting the bodies of comment lines on the way.
  // Returns false at a section header or at the end of the file (the cursor stays there).
  bool next_data(Line& out, std::vector<std::string>* comments = nullptr) {
    while (pos_ < lines_.size()) {
      const Line& l = lines_[pos_];
      if (l.text.empty()) { ++pos_; continue; }
      if (is_comment(l.text)) {
        if (is_section_header(l.text)) return false;
        if (comments) {
          std::string_view body = comment_body(l.text);
          if (!body.empty()) comments->push_back(to_utf8(body));
        }
        ++pos_;
        continue;
      }
      out = l;
      ++pos_;
      return true;
    }
    return false;
  }

  void expect_section(const char* header, bool first = false) {
    while (pos_ < lines_.size()) {
      const Line& l = lines_[pos_];
      if (l.text.empty() || (is_comment(l.text) && !is_section_header(l.text))) { ++pos_; continue; }
      if (is_comment(l.text) && comment_body(l.text) == header) { ++pos_; return; }
      if (first && !is_comment(l.text))
        fail(l.number, std::string("expected the '# ") + header + "' section before any data, found '" +
                           to_utf8(l.text.substr(0, 40)) + "'");
      if (is_comment(l.text))
        fail(l.number, std::string("expected the '# ") + header + "' section, found '" + to_utf8(l.text) + "'");
      fail(l.number, std::string("expected the '# ") + header + "' section, found more data ('" +
                         to_utf8(l.text.substr(0, 40)) + "'); does the count of the previous list match its entries");
    }
    if (first) fail_file("is not a Candide model file: it has no '# VERTEX LIST:' section");
    fail(last_line(), std::string("the file ends before the '# ") + header + "' section");
  }

  long read_count(const char* what) {
    Line l;
    if (!next_data(l)) fail(current_line(), std::string("expected the number of ") + what);
    auto tokens = split_tokens(l.text);
    std::optional<long> n = tokens.size() == 1 ? parse_int(tokens[0]) : std::nullopt;
    if (!n || *n < 0 || *n > kMaxCount)
      fail(l.number, std::string("expected the number of ") + what + ", found '" + to_utf8(l.text.substr(0, 40)) + "'");
    return *n;
  }

  int current_line() const { return pos_ < lines_.size() ? lines_[pos_].number : last_line(); }

  Line need_entry(const std::string& what, long index, long count, int count_line) {
    Line l;
    if (!next_data(l))
      fail(current_line(), "expected " + what + " " + std::to_string(index) + " of " + std::to_string(count) +
                               " (count on line " + std::to_string(count_line) + "), found " +
                               (pos_ < lines_.size() ? "the next section" : "the end of the file"));
    return l;
  }

  void read_vertices(Model& model) {
    long n = read_count("vertices");
    int count_line = lines_[pos_ - 1].number;
    if (n == 0) fail(count_line, "the model has no vertices");
    model.mean.resize(3 * n);
    for (long i = 0; i < n; ++i) {
      Line l = need_entry("vertex", i, n, count_line);
      auto t = split_tokens(l.text);
      if (t.size() != 3)
        fail(l.number, "vertex " + std::to_string(i) + " needs 3 coordinates 'x y z', found " + values_text(t.size()));
      for (int k = 0; k < 3; ++k) {
        auto v = parse_double(t[k]);
        if (!v) fail(l.number, "vertex " + std::to_string(i) + ": '" + to_utf8(t[k]) + "' is not a number");
        model.mean[3 * i + k] = *v;
      }
    }
  }

  void read_faces(Model& model) {
    long n = read_count("faces");
    int count_line = lines_[pos_ - 1].number;
    const long nv = model.vertex_count();
    model.triangles.reserve(n);
    for (long i = 0; i < n; ++i) {
      Line l = need_entry("face", i, n, count_line);
      auto t = split_tokens(l.text);
      if (t.size() != 3)
        fail(l.number, "face " + std::to_string(i) + " needs 3 vertex indices, found " + values_text(t.size()));
      std::array<int, 3> tri{};
      for (int k = 0; k < 3; ++k) {
        auto v = parse_int(t[k]);
        if (!v) fail(l.number, "face " + std::to_string(i) + ": '" + to_utf8(t[k]) + "' is not a vertex index");
        if (*v < 0 || *v >= nv)
          fail(l.number, "face " + std::to_string(i) + " uses vertex " + std::to_string(*v) + ", but the model has " +
                             std::to_string(nv) + " vertices");
        tri[k] = static_cast<int>(*v);
      }
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
        fail(l.number, "face " + std::to_string(i) + " repeats a vertex");
      model.triangles.push_back(tri);
    }
  }

  static void name_unit(DeformationUnit& u) {
    std::string_view label(u.label);
    auto starts_with = [&](const char* p) {
      size_t k = 0;
      for (; p[k]; ++k)
        if (k >= label.size() || std::toupper(static_cast<unsigned char>(label[k])) != p[k]) return false;
      return true;
    };
    std::string_view rest = label;
    if (starts_with("AUV") || starts_with("FAP")) {
      size_t k = 3;
      while (k < label.size() && label[k] == ' ') ++k;
      size_t d = k;
      while (d < label.size() && std::isdigit(static_cast<unsigned char>(label[d]))) ++d;
      if (d > k) {
        u.code = std::string(label.substr(0, 3)) + std::string(label.substr(k, d - k));
        rest = trim(label.substr(d));
      }
    }
    // "Jaw drop (AU26/27)": the parenthesis names FACS units, not part of the name.
    if (!u.code.empty()) {
      size_t paren = rest.rfind('(');
      if (paren != std::string_view::npos && paren > 0 && rest.back() == ')') rest = trim(rest.substr(0, paren));
    }
    u.name = rest.empty() ? u.label : std::string(rest);
  }

  void read_units(const Model& model, std::vector<DeformationUnit>& units, const std::string& what) {
    long n = read_count((what + "s").c_str());
    int count_line = lines_[pos_ - 1].number;
    const long nv = model.vertex_count();
    for (long u = 0; u < n; ++u) {
      DeformationUnit unit;
      std::vector<std::string> comments;
      Line l;
      if (!next_data(l, &comments))
        fail(current_line(), "expected " + what + " " + std::to_string(u) + " of " + std::to_string(n) +
                                 " (count on line " + std::to_string(count_line) + "), found " +
                                 (pos_ < lines_.size() ? "the next section" : "the end of the file"));
      unit.label = comments.empty() ? what + " " + std::to_string(u) : comments[0];
      if (comments.size() > 1) unit.mpeg4_unit = comments[1];
      name_unit(unit);
      auto t = split_tokens(l.text);
      std::optional<long> m = t.size() == 1 ? parse_int(t[0]) : std::nullopt;
      if (!m || *m < 0 || *m > kMaxCount)
        fail(l.number, "expected the number of vertices of " + what + " '" + unit.label + "', found '" +
                           to_utf8(l.text.substr(0, 40)) + "'");
      int unit_line = l.number;
      unit.delta = Eigen::VectorXd::Zero(3 * nv);
      std::vector<bool> seen(nv, false);
      for (long k = 0; k < *m; ++k) {
        Line e = need_entry("entry", k, *m, unit_line);
        auto v = split_tokens(e.text);
        if (v.size() != 4)
          fail(e.number, what + " '" + unit.label + "' needs 'vertex dx dy dz', found " + values_text(v.size()));
        auto idx = parse_int(v[0]);
        if (!idx) fail(e.number, "'" + to_utf8(v[0]) + "' is not a vertex index");
        if (*idx < 0 || *idx >= nv)
          fail(e.number, what + " '" + unit.label + "' moves vertex " + std::to_string(*idx) +
                             ", but the model has " + std::to_string(nv) + " vertices");
        for (int c = 0; c < 3; ++c) {
          auto d = parse_double(v[1 + c]);
          if (!d) fail(e.number, "'" + to_utf8(v[1 + c]) + "' is not a number");
          unit.delta[3 * *idx + c] += *d;  // a vertex listed twice: the deltas add up
        }
        if (!seen[*idx]) unit.vertices.push_back(static_cast<int>(*idx));
        seen[*idx] = true;
        ++unit.entry_count;
      }
      units.push_back(std::move(unit));
    }
  }

  // The file's winding is not consistent; orient every triangle toward +z at rest so that
  // culling and barycentric signs mean the same thing everywhere.
  static void orient_triangles(Model& model) {
    for (auto& t : model.triangles) {
      Eigen::Vector3d a = model.vertex(t[0]), b = model.vertex(t[1]), c = model.vertex(t[2]);
      if ((b - a).cross(c - a).z() < 0) std::swap(t[1], t[2]);
    }
  }

  std::string content_;
  std::string name_;
  std::vector<Line> lines_;
  size_t pos_ = 0;
};

}  // namespace

Model parse_model(std::istream& in, const std::string& name) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return Parser(buffer.str(), name).parse();
}

Model read_model_file(const std::string& path) {
  return Parser(read_text_file(path, "model file"), path).parse();
}

}  // namespace candide
