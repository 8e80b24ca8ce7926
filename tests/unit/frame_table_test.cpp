// The per-frame CSV table: a round trip keeps every value to the printed precision, and each
// kind of damage gives one sentence naming the file, the line and what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "candide/geometry/fit.h"
#include "candide/io/frame_table.h"
#include "candide/model/shape_basis.h"
#include "test_support.h"
#include "candide/util/input_error.h"

using namespace candide;

namespace {

const ShapeBasis& sample_basis() {
  static const ShapeBasis basis(test::real_model(), default_animation_units());
  return basis;
}

// Four fitted frames and one nobody fitted, with their vertices (as a table read from a file
// holds them).
FrameTable sample_table() {
  const ShapeBasis& basis = sample_basis();
  FrameTable t;
  t.au_codes = basis.unit_codes();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const FrameStatus statuses[] = {FrameStatus::key, FrameStatus::adapted, FrameStatus::propagated, FrameStatus::lost};
  for (int f = 0; f < 4; ++f) {
    FrameRecord r;
    r.frame = 3 * f + 1;
    r.status = statuses[f];
    r.source = f == 0 ? RecordSource::person : RecordSource::exhaustive;
    r.error = f == 0 ? std::nan("") : 1234.56789012345 * (f + u(rng));
    r.evaluations = 538 * f;
    r.ms = 1.0 / 3.0 + f;
    r.b.resize(6 + basis.free_count());
    r.b << 10 * u(rng), 20 * u(rng), 5 * u(rng), 180 + 3 * u(rng), 144 + 3 * u(rng), 95.123456789123 + u(rng),
        0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng);
    t.rows.push_back(r);
    t.vertices.push_back(project_parameters(r.b, basis));
  }
  FrameRecord none;  // a frame nobody fitted: no b, no landmarks
  none.frame = 20;
  t.rows.push_back(none);
  t.vertices.emplace_back(2, 0);
  return t;
}

std::string written_text() {
  const std::string path = test::temp_dir("frame_table_text") + "/t.csv";
  write_frame_table(path, sample_table());
  return test::read_text(path);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// Replaces field `column` (0-based) of line `line` (0-based).
std::string with_field(const std::string& text, int line, int column, const std::string& value) {
  auto lines = lines_of(text);
  std::string& l = lines[line];
  size_t start = 0;
  for (int c = 0; c < column; ++c) start = l.find(',', start) + 1;
  size_t end = l.find(',', start);
  l.replace(start, end == std::string::npos ? std::string::npos : end - start, value);
  return join(lines);
}

}  // namespace

TEST(FrameTable, RoundTripIsExactToPrintedPrecision) {
  const FrameTable t = sample_table();
  const std::string path = test::temp_dir("frame_table_round_trip") + "/table.csv";
  write_frame_table(path, t);
  const FrameTable back = read_frame_table(path);
  ASSERT_EQ(back.au_codes, t.au_codes);
  ASSERT_EQ(back.rows.size(), t.rows.size());
  for (size_t k = 0; k < t.rows.size(); ++k) {
    SCOPED_TRACE(k);
    const FrameRecord &a = t.rows[k], &b = back.rows[k];
    EXPECT_EQ(b.frame, a.frame);
    EXPECT_EQ(b.status, a.status);
    EXPECT_EQ(b.source, a.source);
    EXPECT_EQ(b.evaluations, a.evaluations);
    EXPECT_EQ(b.ms, test::printed(a.ms));
    if (std::isnan(a.error))
      EXPECT_TRUE(std::isnan(b.error));
    else
      EXPECT_EQ(b.error, test::printed(a.error));
    ASSERT_EQ(b.b.size(), a.b.size());
    for (int j = 0; j < a.b.size(); ++j) EXPECT_EQ(b.b[j], test::printed(a.b[j])) << j;
    const Eigen::Matrix2Xd &pa = t.vertices[k], &pb = back.vertices[k];
    ASSERT_EQ(pb.cols(), pa.cols());
    for (int i = 0; i < pa.cols(); ++i) {
      EXPECT_EQ(pb(0, i), test::printed(pa(0, i)));
      EXPECT_EQ(pb(1, i), test::printed(pa(1, i)));
    }
  }
  // Nine digits: sub-micropixel on any image, so the landmarks are kept to < 1e-6 px.
  EXPECT_LT((back.vertices[1] - t.vertices[1]).cwiseAbs().maxCoeff(), 1e-6);
}

// A record keeps no vertices: a table of fits is written by projecting each row's b over the
// video's basis, and that gives the very bytes a table holding the projected vertices gives
// (the file did not change when the records stopped carrying them).
TEST(FrameTable, VerticesDerivedFromTheFitsWriteTheSameBytesAsStoredOnes) {
  const std::string dir = test::temp_dir("frame_table_derived");
  FrameTable stored = sample_table();
  write_frame_table(dir + "/stored.csv", stored);
  FrameTable fits = stored;
  fits.vertices.clear();
  write_frame_table(dir + "/derived.csv", fits, sample_basis());
  EXPECT_EQ(test::read_text(dir + "/derived.csv"), test::read_text(dir + "/stored.csv"));
  // The derived columns are the fit's projection: a changed b moves them.
  fits.rows[1].b[3] += 2.0;
  write_frame_table(dir + "/moved.csv", fits, sample_basis());
  const FrameTable moved = read_frame_table(dir + "/moved.csv");
  EXPECT_NEAR(moved.vertices[1](0, 0) - stored.vertices[1](0, 0), 2.0, 1e-6);
  EXPECT_NEAR(moved.vertices[1](1, 0), stored.vertices[1](1, 0), 1e-6);
}

TEST(FrameTable, HeaderAndEmptyFieldsAreAsDocumented) {
  const auto lines = lines_of(written_text());
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[0].rfind("frame,status,source,error,evaluations,ms,review,rx,ry,rz,tx,ty,scale,AUV11,AUV2,AUV14,AUV0,AUV3,AUV5,x0,y0,x1,y1,", 0), 0u)
      << lines[0];
  EXPECT_NE(lines[0].find(",x112,y112"), std::string::npos);
  EXPECT_EQ(lines[0].substr(lines[0].size() - 10), ",x112,y112");
  // A NaN error is an empty field, never the text "nan".
  EXPECT_EQ(lines[1].rfind("1,key,person,,0,", 0), 0u) << lines[1].substr(0, 40);
  EXPECT_EQ(lines[5].rfind("20,none,,,0,0,,,", 0), 0u) << lines[5].substr(0, 40);
  for (const auto& l : lines) EXPECT_EQ(l.find("nan"), std::string::npos);
  EXPECT_EQ(std::count(lines[5].begin(), lines[5].end(), ','), std::count(lines[0].begin(), lines[0].end(), ','));
}

TEST(FrameTable, NoneRowsReadBackEmpty) {
  const std::string path = test::temp_dir("frame_table_none") + "/t.csv";
  write_frame_table(path, sample_table());
  const FrameTable back = read_frame_table(path);
  const FrameRecord& none = back.rows.back();
  EXPECT_EQ(none.status, FrameStatus::none);
  EXPECT_EQ(none.b.size(), 0);
  EXPECT_EQ(back.vertices.back().cols(), 0);
  EXPECT_TRUE(std::isnan(none.error));
}

TEST(FrameTable, NonFiniteValuesAreRefusedAndTheOldFileKept) {
  const std::string path = test::temp_dir("frame_table_nan") + "/t.csv";
  write_frame_table(path, sample_table());
  const std::string before = test::read_text(path);
  for (double bad : {std::nan(""), HUGE_VAL}) {
    FrameTable t = sample_table();
    t.vertices[2](1, 40) = bad;
    EXPECT_THROW(write_frame_table(path, t), InputError);
    t = sample_table();
    t.rows[1].b[3] = bad;
    EXPECT_THROW(write_frame_table(path, t), InputError);
  }
  FrameTable t = sample_table();
  t.rows[0].status = FrameStatus::key;
  t.vertices[0].resize(2, 0);
  t.rows[0].b.resize(0);
  EXPECT_THROW(write_frame_table(path, t), InputError);  // a key frame without a fit
  EXPECT_EQ(test::read_text(path), before);
}

TEST(FrameTable, StatusWords) {
  for (FrameStatus s : {FrameStatus::none, FrameStatus::key, FrameStatus::adapted, FrameStatus::propagated, FrameStatus::lost,
                        FrameStatus::redetected})
  {
    EXPECT_EQ(frame_status_from_string(to_string(s)), s);
    EXPECT_EQ(parse_frame_status(to_string(s)), s);
  }
  EXPECT_THROW(frame_status_from_string("Key"), InputError);
  EXPECT_THROW(frame_status_from_string(""), InputError);
  EXPECT_FALSE(parse_frame_status("Key").has_value());
  EXPECT_FALSE(parse_frame_status("").has_value());
  EXPECT_FALSE(parse_frame_status("keyframe").has_value());
}

// The source words are the file formats' (CSV column and project key): old files use them,
// so each value must keep its word exactly, and only these words read.
TEST(FrameTable, SourceWordsAreTheFilesWords) {
  const std::pair<RecordSource, const char*> words[] = {
      {RecordSource::none, ""},           {RecordSource::person, "person"},
      {RecordSource::landmarks, "landmarks"}, {RecordSource::dlib68, "dlib68"},
      {RecordSource::haar, "haar"},       {RecordSource::detect, "detect"},
      {RecordSource::truth, "truth"},     {RecordSource::synth, "synth"},
      {RecordSource::aam, "aam"},         {RecordSource::exhaustive, "exhaustive"},
      {RecordSource::decoupled, "decoupled"}, {RecordSource::redetect, "redetect"},
      {RecordSource::unreadable, "unreadable"}, {RecordSource::other_size, "other-size"}};
  for (const auto& [source, word] : words) {
    EXPECT_STREQ(to_string(source), word);
    EXPECT_EQ(parse_record_source(word), source) << word;
  }
  for (Method m : all_methods()) EXPECT_STREQ(to_string(record_source_of(m)), to_string(m));
  for (const char* other : {"Person", "redetected", "other_size", "gui", " person"})
    EXPECT_FALSE(parse_record_source(other).has_value()) << other;

  // Every word through a written table and back: the same value, the same bytes.
  FrameTable t;
  for (size_t i = 0; i < std::size(words); ++i) {
    FrameRecord r;
    r.frame = static_cast<int>(i);
    r.status = FrameStatus::lost;
    r.source = words[i].first;
    t.rows.push_back(r);
    t.vertices.emplace_back(2, 0);
  }
  const std::string path = test::temp_dir("source_words") + "/t.csv";
  write_frame_table(path, t);
  const FrameTable back = read_frame_table(path);
  ASSERT_EQ(back.rows.size(), std::size(words));
  std::istringstream lines(test::read_text(path));
  std::string line;
  std::getline(lines, line);  // the header
  for (size_t i = 0; i < std::size(words); ++i) {
    EXPECT_EQ(back.rows[i].source, words[i].first) << i;
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(line.rfind(std::to_string(i) + ",lost," + words[i].second + ",", 0), 0u) << line;
  }
}

TEST(FrameTable, BrokenFilesGiveOneSentenceWithFileAndLine) {
  const std::string good = written_text();
  auto lines = lines_of(good);
  struct Broken {
    const char* name;
    std::string text;
    const char* expected;
  };
  auto drop_last_field = [&](int line) {
    auto l = lines;
    l[line] = l[line].substr(0, l[line].rfind(','));
    return join(l);
  };
  auto insert_line = [&](int at, const std::string& s) {
    auto l = lines;
    l.insert(l.begin() + at, s);
    return join(l);
  };
  auto swap_lines = [&](int a, int b) {
    auto l = lines;
    std::swap(l[a], l[b]);
    return join(l);
  };
  const std::vector<Broken> cases = {
      {"empty", "", "is empty"},
      {"binary", std::string("frame,\0status", 13), "binary data"},
      {"wrong_header", with_field(good, 0, 1, "state"), "line 1: column 2 must be 'status', found 'state'"},
      {"short_header", "frame,status,source\n", "line 1: the header ends after 3 columns; expected column 'error'"},
      {"x_without_y", drop_last_field(0), "line 1: the header has an x column without its y column"},
      {"landmark_order", with_field(good, 0, 21, "x5"), "line 1: column 22 must be 'x1', found 'x5'"},
      {"duplicate_unit", with_field(good, 0, 14, "AUV11"), "line 1: the animation unit 'AUV11' has two columns"},
      {"missing_value", drop_last_field(2), "line 3: the row has 244 values, but the header has 245 columns"},
      {"not_a_number", with_field(good, 3, 10, "18O.5"), "line 4: column 'tx' holds '18O.5', which is not a finite number"},
      {"nan_landmark", with_field(good, 2, 31, "nan"), "line 3: column 'x6' holds 'nan', which is not a finite number"},
      {"inf_unit", with_field(good, 1, 15, "inf"), "line 2: column 'AUV14' holds 'inf'"},
      {"unknown_status", with_field(good, 2, 1, "done"), "line 3: the status 'done' is not one of key, adapted, propagated, lost, redetected, none"},
      {"bad_frame", with_field(good, 1, 0, "-3"), "line 2: column 'frame' holds '-3', which is not a frame number"},
      {"bad_evaluations", with_field(good, 2, 4, "12.5"), "line 3: column 'evaluations' holds '12.5', which is not a count"},
      {"negative_scale", with_field(good, 2, 12, "-95"), "line 3: the scale '-95' must be positive"},
      {"fitted_row_empty", with_field(good, 2, 8, ""), "line 3: column 'ry' holds '', which is not a finite number"},
      {"frames_out_of_order", swap_lines(2, 3), "line 4: frame 4 comes after frame 7"},
      {"duplicate_frame", insert_line(2, lines[1]), "line 3: frame 1 comes after frame 1"},
      {"blank_line", insert_line(3, ""), "line 4: the line is empty"},
  };
  const std::string dir = test::temp_dir("frame_table_broken");
  for (const auto& b : cases) {
    SCOPED_TRACE(b.name);
    const std::string path = dir + "/" + b.name + ".csv";
    test::write_text(path, b.text);
    test::expect_input_error([&] { read_frame_table(path); }, path, b.expected);
  }
}

TEST(FrameTable, MissingFileAndCrLfLines) {
  EXPECT_THROW(read_frame_table("/nonexistent/t.csv"), InputError);
  // A table saved by a Windows spreadsheet still reads.
  std::string crlf;
  for (const auto& l : lines_of(written_text())) crlf += l + "\r\n";
  const std::string path = test::temp_dir("frame_table_crlf") + "/t.csv";
  test::write_text(path, crlf);
  const FrameTable t = read_frame_table(path);
  EXPECT_EQ(t.rows.size(), 5u);
  EXPECT_EQ(t.vertices[0].cols(), 113);
}
