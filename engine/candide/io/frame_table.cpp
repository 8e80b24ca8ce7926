#include "candide/io/frame_table.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "candide/geometry/projection.h"
#include "candide/geometry/record_vertices.h"
#include "candide/io/atomic_file.h"
#include "candide/model/model.h"
#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide {
namespace {

// Columns before the AU codes; the pose block starts at kPoseColumn.
const char* const kFixedColumns[] = {"frame", "status", "source", "error", "evaluations", "ms",
                                     "rx",    "ry",     "rz",     "tx",    "ty",          "scale"};
constexpr int kFixedCount = 12;
constexpr int kPoseColumn = 6;
// The review column (the landmark detector's distance to the fit, see track/review_check.h)
// sits between ms and rx; tables written before it existed have no such column and still read.
constexpr const char* kReviewColumn = "review";

// Nine significant digits keep sub-micropixel detail on any image size and round-trip a
// float exactly; a double is printed as the nearest 9-digit decimal. std::to_chars ignores
// the C locale, so a GUI that sets a German locale still writes '.'.
void append_number(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9);
  out.append(buf, r.ptr);
}

bool is_plain_word(const std::string& s) {
  for (char c : s)
    if (c == ',' || c == '"' || static_cast<unsigned char>(c) < 0x20) return false;
  return true;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      out.push_back(line.substr(start));
      return out;
    }
    out.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

std::string quoted(std::string_view s) { return "'" + to_utf8(s.substr(0, 40)) + "'"; }

class TableReader {
 public:
  TableReader(std::string path, std::string content) : path_(std::move(path)), content_(std::move(content)) {}

  FrameTable read() {
    if (content_.find('\0') != std::string::npos) fail_file("is not a CSV frame table (it contains binary data)");
    std::vector<std::string_view> lines = split_lines();
    if (lines.empty()) fail_file("is empty; expected a header starting with 'frame,status,source'");
    FrameTable table;
    read_header(lines[0], table);
    for (size_t i = 1; i < lines.size(); ++i) {
      Eigen::Matrix2Xd vertices(2, 0);
      FrameRecord r = read_row(lines[i], static_cast<int>(i) + 1, table, vertices);
      if (!table.rows.empty() && r.frame <= table.rows.back().frame)
        fail(static_cast<int>(i) + 1, "frame " + std::to_string(r.frame) + " comes after frame " +
                                          std::to_string(table.rows.back().frame) + "; rows must be in increasing frame order");
      table.rows.push_back(std::move(r));
      table.vertices.push_back(std::move(vertices));
    }
    return table;
  }

 private:
  [[noreturn]] void fail_file(const std::string& what) const {
    throw InputError("Frame table '" + path_ + "' " + what + ".");
  }
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError("Frame table '" + path_ + "', line " + std::to_string(line) + ": " + what + ".");
  }

  // Lines without their '\r'; one final newline is allowed, any other empty line is an error
  // (a hole in the table is more likely damage than intent).
  std::vector<std::string_view> split_lines() const {
    std::vector<std::string_view> lines;
    std::string_view all(content_);
    size_t start = 0;
    while (start < all.size()) {
      size_t end = all.find('\n', start);
      if (end == std::string_view::npos) end = all.size();
      std::string_view l = all.substr(start, end - start);
      if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
      lines.push_back(l);
      start = end + 1;
    }
    return lines;
  }

  void read_header(std::string_view line, FrameTable& table) {
    std::vector<std::string_view> names = split_commas(line);
    review_ = names.size() > size_t(kPoseColumn) && trim(names[kPoseColumn]) == kReviewColumn ? 1 : 0;
    for (int k = 0; k < kFixedCount; ++k) {
      const int c = k < kPoseColumn ? k : k + review_;
      if (c >= static_cast<int>(names.size()))
        fail(1, "the header ends after " + std::to_string(names.size()) + " columns; expected column '" +
                    kFixedColumns[k] + "' next");
      if (trim(names[c]) != kFixedColumns[k])
        fail(1, "column " + std::to_string(c + 1) + " must be '" + kFixedColumns[k] + "', found " + quoted(names[c]));
    }
    size_t c = kFixedCount + review_;
    for (; c < names.size() && trim(names[c]) != "x0"; ++c) {
      std::string code(trim(names[c]));
      if (code.empty()) fail(1, "column " + std::to_string(c + 1) + " has no name");
      for (const auto& seen : table.au_codes)
        if (same_unit_name(seen, code)) fail(1, "the animation unit " + quoted(code) + " has two columns");
      table.au_codes.push_back(code);
    }
    // The rest must be x0, y0, x1, y1, … in order.
    const size_t landmark_columns = names.size() - c;
    if (landmark_columns % 2 != 0)
      fail(1, "the header has an x column without its y column (" + std::to_string(landmark_columns) +
                  " landmark columns)");
    for (size_t k = 0; k < landmark_columns; ++k) {
      std::string expected = (k % 2 == 0 ? "x" : "y") + std::to_string(k / 2);
      if (trim(names[c + k]) != expected)
        fail(1, "column " + std::to_string(c + k + 1) + " must be '" + expected + "', found " + quoted(names[c + k]));
    }
    columns_ = names.size();
    points_ = static_cast<int>(landmark_columns / 2);
  }

  // No table value is anywhere near 1e6 (pixels, degrees, unit amounts, a frame's
  // milliseconds aside); a larger one is damage and would overflow once projected or drawn.
  double number(std::string_view field, int line, const std::string& column) const {
    auto v = parse_double(trim(field));
    if (!v) fail(line, "column '" + column + "' holds " + quoted(field) + ", which is not a finite number");
    if (std::abs(*v) > 1e6 && column != "ms" && column != "error")
      fail(line, "column '" + column + "' holds " + quoted(field) + ", beyond any fit (at most 1e6 in size)");
    return *v;
  }

  // The row's record, and its vertex columns into `vertices` (left 2×0 for a row without a fit).
  FrameRecord read_row(std::string_view line, int number_of_line, const FrameTable& table,
                       Eigen::Matrix2Xd& vertices) const {
    const int ln = number_of_line;
    if (trim(line).empty()) fail(ln, "the line is empty");
    std::vector<std::string_view> f = split_commas(line);
    if (f.size() != columns_)
      fail(ln, "the row has " + std::to_string(f.size()) + " values, but the header has " + std::to_string(columns_) +
                   " columns");
    FrameRecord r;
    auto frame = parse_int(trim(f[0]));
    if (!frame || *frame < 0 || *frame > 100000000)
      fail(ln, "column 'frame' holds " + quoted(f[0]) + ", which is not a frame number");
    r.frame = static_cast<int>(*frame);
    try {
      r.status = frame_status_from_string(std::string(trim(f[1])));
    } catch (const InputError&) {
      fail(ln, "the status " + quoted(f[1]) + " is not one of key, adapted, propagated, lost, redetected, none");
    }
    const std::optional<RecordSource> source = parse_record_source(trim(f[2]));
    if (!source) fail(ln, "frame " + std::to_string(r.frame) + " has an unknown source " + quoted(trim(f[2])));
    r.source = *source;
    // A frame nobody fitted, or lost where no detection restarted the track, may leave
    // everything after its source empty.
    const bool none = r.status == FrameStatus::none || r.status == FrameStatus::lost;
    auto optional_number = [&](int c, double fallback) {
      if (none && trim(f[c]).empty()) return fallback;
      return number(f[c], ln, kFixedColumns[c]);
    };
    if (!trim(f[3]).empty()) r.error = number(f[3], ln, "error");
    if (none && trim(f[4]).empty()) {
      r.evaluations = 0;
    } else {
      auto e = parse_int(trim(f[4]));
      if (!e || *e < 0) fail(ln, "column 'evaluations' holds " + quoted(f[4]) + ", which is not a count");
      r.evaluations = *e;
    }
    r.ms = optional_number(5, 0.0);

    if (review_ && !trim(f[kPoseColumn]).empty()) r.review = number(f[kPoseColumn], ln, kReviewColumn);
    const size_t first_value = kPoseColumn + review_;
    bool all_empty = true;
    for (size_t c = first_value; c < f.size(); ++c) all_empty = all_empty && trim(f[c]).empty();
    if (none && all_empty) return r;  // b and landmarks stay empty

    const int nb = kPoseParamCount + static_cast<int>(table.au_codes.size());
    r.b.resize(nb);
    for (int j = 0; j < nb; ++j) {
      const std::string column = j < kPoseParamCount ? kFixedColumns[kPoseColumn + j] : table.au_codes[j - kPoseParamCount];
      r.b[j] = number(f[first_value + j], ln, column);
    }
    if (r.b[5] <= 0) fail(ln, "the scale " + quoted(f[first_value + 5]) + " must be positive");
    vertices.resize(2, points_);
    for (int i = 0; i < points_; ++i)
      for (int k = 0; k < 2; ++k)
        vertices(k, i) = number(f[first_value + nb + 2 * i + k], ln, (k == 0 ? "x" : "y") + std::to_string(i));
    return r;
  }

  static constexpr int kPoseParamCount = kFixedCount - kPoseColumn;
  std::string path_;
  std::string content_;
  size_t columns_ = 0;
  int points_ = 0;
  int review_ = 0;  // 1 when the table has the review column
};

// Row i's vertex columns (2×0 for a row without a fit).
using VerticesOfRow = std::function<Eigen::Matrix2Xd(size_t)>;

// `points`: the vertex count of the fitted rows; rows with status none may carry nothing.
void write_table(const std::string& path, const FrameTable& table, const VerticesOfRow& vertices_of, int points) {
  const int nb = kFixedCount - kPoseColumn + static_cast<int>(table.au_codes.size());
  auto fail = [&](const FrameRecord& r, const std::string& what) {
    throw InputError("Cannot write the frame table '" + path + "': frame " + std::to_string(r.frame) + " " + what + ".");
  };

  std::string out;
  out.reserve(64 + table.rows.size() * (nb + 2 * points) * 12);
  for (int c = 0; c < kFixedCount; ++c) {
    if (c == kPoseColumn) out.append(",").append(kReviewColumn);
    out.append(c ? "," : "").append(kFixedColumns[c]);
  }
  for (const auto& code : table.au_codes) {
    if (code.empty() || !is_plain_word(code) || code == "x0")
      throw InputError("Cannot write the frame table '" + path + "': the unit code '" + code + "' cannot head a column.");
    out.append(",").append(code);
  }
  for (int i = 0; i < points; ++i) out.append(",x").append(std::to_string(i)).append(",y").append(std::to_string(i));
  out.append("\n");

  const FrameRecord* previous = nullptr;
  for (size_t row = 0; row < table.rows.size(); ++row) {
    const FrameRecord& r = table.rows[row];
    const Eigen::Matrix2Xd vertices = vertices_of(row);
    if (previous && r.frame <= previous->frame) fail(r, "comes after frame " + std::to_string(previous->frame) + "; rows must be in increasing frame order");
    if (r.frame < 0) fail(r, "has a negative number");
    const bool empty = r.b.size() == 0 && vertices.cols() == 0;
    if (empty && r.status != FrameStatus::none && r.status != FrameStatus::lost)
      fail(r, std::string("has status ") + to_string(r.status) + " but no fit");
    if (!empty && r.b.size() != nb)
      fail(r, "has " + std::to_string(r.b.size()) + " parameters, but the table's columns need " + std::to_string(nb));
    if (!empty && vertices.cols() != points)
      fail(r, "has " + std::to_string(vertices.cols()) + " landmarks, but other frames have " + std::to_string(points));
    if (!empty && !(r.b.allFinite() && vertices.allFinite())) fail(r, "has a parameter or landmark that is not finite");
    if (!std::isfinite(r.ms) || r.evaluations < 0) fail(r, "has an invalid time or evaluation count");
    if (std::isinf(r.error)) fail(r, "has an infinite error");
    if (std::isinf(r.review) || r.review < 0) fail(r, "has an invalid review distance");

    out.append(std::to_string(r.frame)).append(",").append(to_string(r.status)).append(",").append(to_string(r.source)).append(",");
    if (!std::isnan(r.error)) append_number(out, r.error);  // NaN: no error was measured
    out.append(",").append(std::to_string(r.evaluations)).append(",");
    append_number(out, r.ms);
    out.append(",");
    if (!std::isnan(r.review)) append_number(out, r.review);  // NaN: not checked
    if (empty) {
      out.append(static_cast<size_t>(nb + 2 * points), ',');
    } else {
      for (int j = 0; j < nb; ++j) append_number(out.append(","), r.b[j]);
      for (int i = 0; i < points; ++i) {
        append_number(out.append(","), vertices(0, i));
        append_number(out.append(","), vertices(1, i));
      }
    }
    out.append("\n");
    previous = &r;
  }
  write_file_atomically(path, out);
}

}  // namespace

void write_frame_table(const std::string& path, const FrameTable& table, const ShapeBasis& basis) {
  bool any_fit = false;
  for (const auto& r : table.rows) any_fit = any_fit || r.b.size() > 0;
  const int nb = kFixedCount - kPoseColumn + static_cast<int>(table.au_codes.size());
  if (nb != kPoseParams + basis.free_count())
    throw std::invalid_argument("write_frame_table: the table's units are not the basis' free units");
  // A b of the wrong size is the table's error to report, not a projection to attempt.
  write_table(
      path, table,
      [&](size_t i) { return table.rows[i].b.size() == nb ? record_vertices(table.rows[i], basis) : Eigen::Matrix2Xd(2, 0); },
      any_fit ? basis.vertex_count() : 0);
}

void write_frame_table(const std::string& path, const FrameTable& table) {
  if (table.vertices.size() != table.rows.size())
    throw std::invalid_argument("write_frame_table: the table holds " + std::to_string(table.vertices.size()) +
                                " vertex sets for " + std::to_string(table.rows.size()) + " rows");
  int points = 0;
  for (const auto& v : table.vertices) points = std::max(points, static_cast<int>(v.cols()));
  write_table(path, table, [&](size_t i) { return table.vertices[i]; }, points);
}

FrameTable read_frame_table(const std::string& path) {
  return TableReader(path, read_text_file(path, "frame table")).read();
}

FrameTable parse_frame_table(const std::string& text, const std::string& name) { return TableReader(name, text).read(); }

}  // namespace candide
