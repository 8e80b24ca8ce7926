// The broken-input suite: every reader (.wfm, project JSON, fit JSON, per-frame CSV, .pts,
// LJSON, video, image) fed damaged files through the command a user would run. Each case
// checks the three promises of the tool towards bad input:
//   - exit status 1: an input error, not 3 (an internal error) and not a signal (a crash);
//   - exactly one line on stderr, one sentence that names the file and says what is wrong;
//   - nothing written: the output the command aims at keeps its previous bytes, and no
//     other file appears beside it (no temporary, no half-written overlay).
// Cases found by the fuzz targets (tests/fuzz) are kept here as regressions, marked so.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <cmath>
#include <filesystem>
#include <algorithm>
#include <functional>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "candide/geometry/fit.h"
#include "candide/io/fit_json.h"
#include "candide/io/frame_table.h"
#include "candide/io/pts_file.h"
#include "test_support.h"
#include "candide/texture/normalized_image.h"
#include "candide/util/input_error.h"

using namespace candide;
using namespace std::string_literals;
namespace fs = std::filesystem;

namespace {

std::string media(const std::string& name) { return std::string(CANDIDE_ASSETS_DIR) + "/media/" + name; }
const std::string kVideo = media("franck.mp4");     // 4800 frames
const std::string kStill = media("franck_01829.jpg");

// ---- good files, which the cases then damage

std::string model_text() { return test::read_text(test::model_path()); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test data: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}

// The text of the model's line `n` (1-based) replaced by `with`.
std::string model_with_line(int n, const std::string& with) {
  const std::string t = model_text();
  size_t begin = 0;
  for (int i = 1; i < n; ++i) begin = t.find('\n', begin) + 1;
  return t.substr(0, begin) + with + t.substr(t.find('\n', begin));
}

const char* const kFit =
    R"({"rotation_deg": [0, 0, 0], "translation_px": [198, 139], "scale": 115.6,)"
    R"( "au": {"Jaw drop": 0.1}, "su": {}})";

// A project of `media` (`frame_count` frames, no content hash) holding `frames`.
std::string project_of(const std::string& media, int frame_count, const std::string& frames) {
  return R"({"format_version": 1, "media": {"path": ")" + media + R"(", "frame_count": )" +
         std::to_string(frame_count) + R"(, "hash": ""}, "model": {"path": "", "sha256": ""}, "sigma": {},)"
         R"( "adapter": {"method": "exhaustive", "error": "previous", "free_units": []},)"
         R"( "trained_models_dir": "", "frames": [)" +
         frames + "]}\n";
}

std::string project_text(const std::string& frames = R"({"frame": 0, "status": "key", "source": "person",)"
                                                      R"( "error": null, "fit": {"rotation_deg": [0, 0, 0],)"
                                                      R"( "translation_px": [198, 139], "scale": 115.6, "au": {}}})") {
  return project_of(kVideo, 4800, frames);
}

// The project's frames 0 … n−1, each a person's key frame at kFit.
std::string key_frames(int n) {
  std::string s;
  for (int f = 0; f < n; ++f)
    s += std::string(f ? ", " : "") + R"({"frame": )" + std::to_string(f) +
         R"(, "status": "key", "source": "person", "error": null, "fit": )" + kFit + "}";
  return s;
}

// A per-frame table of the 113 vertices, no free AU columns, one row per given frame line
// (the part after the pose); the pose and landmarks are plausible numbers.
std::string csv_header() {
  std::string h = "frame,status,source,error,evaluations,ms,rx,ry,rz,tx,ty,scale";
  for (int i = 0; i < 113; ++i) h += ",x" + std::to_string(i) + ",y" + std::to_string(i);
  return h + "\n";
}
std::string csv_points(int n = 113, const std::string& value = "150") {
  std::string s;
  for (int i = 0; i < 2 * n; ++i) s += "," + value;
  return s;
}
std::string csv_row(int frame, const std::string& pose = "0,0,0,198,139,115.6", int points = 113) {
  return std::to_string(frame) + ",key,person,1.5,0,0.1," + pose + csv_points(points) + "\n";
}

std::string pts_text(int n, const std::string& point = "100 120") {
  std::string s = "version: 1\nn_points: " + std::to_string(n) + "\n{\n";
  for (int i = 0; i < n; ++i) s += point + "\n";
  return s + "}\n";
}

// menpo's LJSON v2: points as [y, x], one edge, one label over every point.
std::string ljson_text(int n) {
  std::string points, mask;
  for (int i = 0; i < n; ++i) {
    points += std::string(i ? ", " : "") + "[" + std::to_string(120 + i) + ".5, " + std::to_string(100 + 2 * i) + ".5]";
    mask += std::string(i ? ", " : "") + std::to_string(i);
  }
  return R"({"version": 2, "landmarks": {"points": [)" + points + R"(], "connectivity": [[0, 1]]},)" +
         R"( "labels": [{"label": "candide3", "mask": [)" + mask + "]}]}\n";
}

std::string head_of(const std::string& path, size_t bytes) { return test::read_text(path).substr(0, bytes); }

std::string garbage(size_t n) {
  std::string s(n, '\0');
  uint32_t x = 2463534242u;  // xorshift: the same bytes every run
  for (auto& c : s) {
    x ^= x << 13, x ^= x >> 17, x ^= x << 5;
    c = static_cast<char>(x & 0xff);
  }
  return s;
}

// ---- the table

struct BrokenInput {
  const char* name;
  const char* file;  // the broken input's name in the case's folder
  std::function<std::string()> content;
  // The command; {in} is the broken file, {out} the output it aims at, {dir} the folder.
  const char* command;
  const char* output;    // the output's name in the folder ("" when the command writes none)
  const char* expected;  // a fragment of the one sentence
  bool folder = false;   // {in} is a folder: `content` is one file put in it ("" for none)
};

std::vector<BrokenInput> cases() {
  const auto text = [](std::string s) { return [s] { return s; }; };
  return {
      // .wfm model (engine/candide/model/wfm_reader)
      {"wfm_empty", "m.wfm", text(""), "model --model {in}", "", "is empty"},
      {"wfm_garbage", "m.wfm", [] { return garbage(3000); }, "fit {still} --detect --model {in} -o {out}", "out.json",
       "binary data"},
      {"wfm_truncated", "m.wfm", [] { return model_text().substr(0, model_text().find("# FACE LIST:") / 2); },
       "track {video} --detect --frames 0:2 --model {in} -o {out}", "out.csv", "line"},
      {"wfm_face_index_out_of_range", "m.wfm", [] { return model_with_line(163, "0 130 1"); },
       "fit {still} --detect --model {in} -o {out}", "out.json", "uses vertex 130, but the model has 113 vertices"},
      {"wfm_nan_vertex", "m.wfm", [] { return model_with_line(40, "nan 0 0"); }, "model --model {in}", "",
       "line 40: vertex 0: 'nan' is not a number"},
      {"wfm_count_beyond_any_model", "m.wfm", [] { return model_with_line(39, "4000000000"); },
       "model --json --model {in}", "", "line 39: expected the number of vertices"},
      {"wfm_is_a_folder", "m.wfm", text(""), "model --model {in}", "", "is a folder", true},
      {"wfm_without_the_units_the_tracker_needs", "m.wfm",
       text("# VERTEX LIST:\n3\n0 0 0\n1 0 0\n0 1 0\n# FACE LIST:\n1\n0 1 2\n"
            "# ANIMATION UNITS LIST:\n0\n# SHAPE UNITS LIST:\n0\n"),
       "fit {still} --detect --model {in} -o {out}", "out.json", "has no animation unit named 'AUV11'"},

      // project JSON (engine/candide/io/project_file), through the GUI, export and track --project
      {"project_empty", "p.json", text(""), "gui --headless --script {dir}/none.json --out {dir}/gui {in}", "",
       "is not valid JSON"},
      {"project_truncated", "p.json", [] { return project_text().substr(0, 200); },
       "export {in} --format csv -o {dir}/export", "", "is not valid JSON"},
      {"project_future_version", "p.json", [] { return replaced(project_text(), "\"format_version\": 1", "\"format_version\": 7"); },
       "gui --headless --script {dir}/none.json --out {dir}/gui {in}", "", "format version 7"},
      {"project_frame_twice", "p.json",
       [] {
         const std::string f = R"({"frame": 3, "status": "key", "source": "person", "error": null, "fit": )"s + kFit + "}";
         return project_text(f + ", " + f);
       },
       "export {in} --format pts -o {dir}/export", "", "lists frame 3 twice"},
      {"project_frame_outside_media", "p.json",
       [] {
         return project_text(R"({"frame": 4800, "status": "key", "source": "person", "error": null, "fit": )"s + kFit + "}");
       },
       "gui --headless --script {dir}/none.json --out {dir}/gui {in}", "", "frame 4800, outside the media's 4800 frames"},
      {"project_frame_number_wraps_int", "p.json",
       [] {
         return project_text(R"({"frame": 4294967296, "status": "key", "source": "person", "error": null, "fit": )"s + kFit +
                             "}");
       },
       "export {in} --format csv -o {dir}/export", "", "'frames[].frame' that is not an integer"},
      {"project_unknown_status", "p.json",
       [] { return replaced(project_text(), "\"status\": \"key\"", "\"status\": \"approved\""); },
       "export {in} --format csv -o {dir}/export", "", "unknown status 'approved'"},
      {"project_number_overflows_a_double", "p.json",  // was an internal error (json out_of_range)
       [] { return replaced(project_text(), "115.6", "1e999"); },
       "gui --headless --script {dir}/none.json --out {dir}/gui {in}", "", "is not valid JSON"},
      {"project_null_scale", "p.json", [] { return replaced(project_text(), "115.6", "null"); },
       "export {in} --format csv -o {dir}/export", "", "'scale' must be a number"},
      {"project_huge_scale", "p.json",  // was a crash: the warp cast NaN landmarks to int
       [] { return replaced(project_text(), "115.6", "1e300"); },
       "gui --headless --script {dir}/none.json --out {dir}/gui {in}", "", "'scale' is 1e+300"},
      {"project_text_with_a_newline", "p.json",  // the sentence quotes it, still on one line
       [] { return replaced(project_text(), "\"method\": \"exhaustive\"", R"("method": "exhaustive\nsearch")"); },
       "gui --headless --script {dir}/none.json --out {dir}/gui {in}", "", "unknown adapter 'exhaustive search'"},
      {"project_not_overwritten_by_track", "p.json", text("{\"format_version\": 1, \"media\": "),
       "track {video} --detect --frames 0:2 --project {in} -o {out}", "out.csv", "is not valid JSON"},
      {"project_sigma_names_an_unknown_unit", "p.json",  // was said without the project's path
       [] { return replaced(project_text(), R"("sigma": {})", R"("sigma": {"Ear size": 0.2})"); },
       "export {in} --format csv -o {dir}/export", "", "σ names a shape unit 'Ear size'"},
      {"project_sigma_names_an_unknown_unit_through_track", "p.json",  // frame 0 is a key frame: its σ is used
       [] { return replaced(project_text(), R"("sigma": {})", R"("sigma": {"Ear size": 0.2})"); },
       "track {video} --detect --frames 0:2 --project {in} -o {out}", "out.csv", "σ names a shape unit 'Ear size'"},
      {"project_sigma_names_an_unknown_unit_in_the_gui", "p.json",  // the GUI said it without the path
       [] { return replaced(project_text(), R"("sigma": {})", R"("sigma": {"Ear size": 0.2})"); },
       "gui --headless --script {dir}/none.json --out {dir}/gui {in}", "", "σ names a shape unit 'Ear size'"},

      // fit JSON (engine/candide/io/fit_json)
      {"fit_empty", "f.json", text(""), "fit {still} --init {in} -o {out}", "out.json", "is not valid JSON"},
      {"fit_an_array", "f.json", text("[1, 2, 3]"), "fit {still} --init {in} -o {out}", "out.json",
       "must be a JSON object"},
      {"fit_no_scale", "f.json", text(R"({"rotation_deg": [0, 0, 0], "translation_px": [1, 2]})"),
       "track {video} --init {in} --frames 0:2 -o {out}", "out.csv", "has no 'scale'"},
      {"fit_short_rotation", "f.json", [] { return replaced(kFit, "[0, 0, 0]", "[0, 0]"); },
       "fit {still} --init {in} -o {out}", "out.json", "'rotation_deg' must be an array of 3 numbers"},
      {"fit_nan_literal", "f.json", [] { return replaced(kFit, "115.6", "NaN"); }, "fit {still} --init {in} -o {out}",
       "out.json", "is not valid JSON"},
      {"fit_overflowing_number", "f.json", [] { return replaced(kFit, "115.6", "1e999"); },
       "fit {still} --init {in} -o {out}", "out.json", "is not valid JSON"},
      {"fit_negative_scale", "f.json", [] { return replaced(kFit, "115.6", "-3"); },
       "track {video} --init {in} --frames 0:2 -o {out}", "out.csv", "'scale' must be positive"},
      {"fit_absurd_translation", "f.json", [] { return replaced(kFit, "198", "1e200"); },
       "fit {still} --init {in} -o {out}", "out.json", "'translation_px' is 1e+200"},
      {"fit_unknown_unit", "f.json", [] { return replaced(kFit, "Jaw drop", "Ear wiggle"); },
       "fit {still} --init {in} -o {out}", "out.json", "animation unit 'Ear wiggle'"},

      // per-frame CSV (engine/candide/io/frame_table)
      {"csv_empty", "t.csv", text(""), "render {video} --fits {in} --frames 0:2 -o {out}", "out.mp4", "is empty"},
      {"csv_garbage", "t.csv", [] { return garbage(4000); }, "train --media {video} --fits {in} -o {dir}/models", "",
       "binary data"},
      {"csv_wrong_header", "t.csv", [] { return replaced(csv_header(), "status", "state") + csv_row(0); },
       "render {video} --fits {in} --frames 0:2 -o {out}", "out.mp4", "column 2 must be 'status'"},
      {"csv_short_row", "t.csv", [] { return csv_header() + csv_row(0, "0,0,0,198,139,115.6", 112); },
       "render {video} --fits {in} --frames 0:2 -o {out}", "out.mp4", "line 2: the row has 236 values, but the header has 238 columns"},
      {"csv_nan", "t.csv", [] { return csv_header() + csv_row(0, "0,nan,0,198,139,115.6"); },
       "train --media {video} --fits {in} -o {dir}/models", "", "line 2: column 'ry' holds 'nan'"},
      {"csv_infinite_landmark", "t.csv", [] { return csv_header() + replaced(csv_row(0), ",150", ",inf"); },
       "render {video} --fits {in} --frames 0:2 -o {out}", "out.mp4", "column 'x0' holds 'inf'"},
      {"csv_frames_out_of_order", "t.csv", [] { return csv_header() + csv_row(5) + csv_row(2); },
       "render {video} --fits {in} --frames 0:2 -o {out}", "out.mp4", "line 3: frame 2 comes after frame 5"},
      {"csv_zero_scale", "t.csv", [] { return csv_header() + csv_row(0, "0,0,0,198,139,0"); },
       "render {video} --fits {in} --frames 0:2 -o {out}", "out.mp4", "must be positive"},
      {"csv_absurd_landmark", "t.csv", [] { return csv_header() + replaced(csv_row(0), ",150", ",1e300"); },
       "render {video} --fits {in} --frames 0:2 -o {out}", "out.mp4", "column 'x0' holds '1e300'"},
      {"csv_unknown_status", "t.csv", [] { return csv_header() + replaced(csv_row(0), "key", "approved"); },
       "train --media {video} --fits {in} -o {dir}/models", "", "the status 'approved' is not one of"},
      {"csv_frame_beyond_the_media", "t.csv",  // was said without the CSV's path
       [] { return csv_header() + csv_row(0) + csv_row(4800); },
       "train --media {video} --fits {in} -o {dir}/models", "", "a row for frame 4800, beyond the end of"},
      {"csv_fewer_landmarks_than_the_model", "t.csv",
       [] {
         std::string h = "frame,status,source,error,evaluations,ms,rx,ry,rz,tx,ty,scale,x0,y0\n";
         return h + "0,key,person,1.5,0,0.1,0,0,0,198,139,115.6,150,150\n";
       },
       "render {video} --fits {in} --frames 0:2 -o {out}", "out.mp4", "1 landmarks per frame, but the model has 113"},

      // .pts landmarks (engine/candide/io/pts_file, engine/candide/io/landmark_fit)
      {"pts_empty", "l.pts", text(""), "fit {still} --init-landmarks {in} -o {out}", "out.json", "is empty"},
      {"pts_no_closing_brace", "l.pts", [] { return replaced(pts_text(113), "}\n", ""); },
       "track {video} --init-landmarks {in} --frames 0:2 -o {out}", "out.csv", "without the closing '}'"},
      {"pts_count_mismatch", "l.pts", [] { return replaced(pts_text(113), "n_points: 113", "n_points: 120"); },
       "fit {still} --init-landmarks {in} -o {out}", "out.json", "declares n_points: 120 but lists 113 points"},
      {"pts_67_points", "l.pts", [] { return pts_text(67); }, "fit {still} --init-landmarks {in} -o {out}", "out.json",
       "67 points"},
      {"pts_nan", "l.pts", [] { return pts_text(113, "nan 4"); }, "fit {still} --init-landmarks {in} -o {out}",
       "out.json", "'nan' is not a finite number"},
      {"pts_all_points_the_same", "l.pts", [] { return pts_text(113, "100 120"); },
       "fit {still} --init-landmarks {in} -o {out}", "out.json", "all at one place"},

      // video and image folders (engine/candide/track/frame_source)
      {"video_truncated", "v.mp4", [] { return head_of(kVideo, 200000); }, "track {in} --detect --frames 0:2 -o {out}",
       "out.csv", "neither a video that can be decoded nor an image"},
      {"video_garbage", "v.mp4", [] { return garbage(50000); }, "render {in} --fits {dir}/none.csv -o {out}", "out.mp4",
       "neither a video that can be decoded nor an image"},
      {"video_empty", "v.mp4", text(""), "track {in} --detect --frames 0:2 -o {out}", "out.csv", "is empty"},
      {"video_missing", "v.mp4", nullptr, "track {in} --detect --frames 0:2 -o {out}", "out.csv", "does not exist"},
      {"folder_without_images", "frames", text(""), "track {in} --detect -o {out}", "out.csv", "holds no images", true},
      {"folder_with_a_damaged_image", "frames", [] { return head_of(kStill, 9000); },
       "track {in} --detect -o {out}", "out.csv", "truncated", true},

      // images (engine/candide/track/frame_source read_image)
      {"jpg_garbage", "i.jpg", [] { return garbage(20000); }, "fit {in} --detect -o {out}", "out.json",
       "cannot be decoded (it is not a PNG, JPEG"},
      {"jpg_truncated", "i.jpg", [] { return head_of(kStill, 20000); }, "fit {in} --detect -o {out}", "out.json",
       "truncated"},
      {"png_garbage", "i.png", [] { return garbage(20000); }, "fit {in} --detect -o {out}", "out.json",
       "cannot be decoded (it is not a PNG, JPEG"},
      {"png_header_only", "i.png", text("\x89PNG\r\n\x1a\n"), "fit {in} --detect -o {out}", "out.json", "truncated"},
      {"png_empty", "i.png", text(""), "track {in} --detect -o {out}", "out.csv", "is empty"},

      // LJSON landmarks (engine/candide/io/ljson_file), read by --init-landmarks like a .pts
      {"ljson_truncated", "l.ljson", [] { return ljson_text(113).substr(0, 100); },
       "fit {still} --init-landmarks {in} -o {out}", "out.json", "is not valid JSON"},
      {"ljson_version_1", "l.ljson", [] { return replaced(ljson_text(113), "\"version\": 2", "\"version\": 1"); },
       "fit {still} --init-landmarks {in} -o {out}", "out.json", "expected 2"},
      {"ljson_missing_point", "l.ljson", [] { return replaced(ljson_text(113), "[120.5, 100.5]", "[null, null]"); },
       "track {video} --init-landmarks {in} --frames 0:2 -o {out}", "out.csv", "missing (null) point 0"},
      {"ljson_number_overflows_a_double", "l.ljson",  // was an internal error (json out_of_range)
       [] { return replaced(ljson_text(113), "120.5", "1e999"); }, "fit {still} --init-landmarks {in} -o {out}",
       "out.json", "is not valid JSON"},
      // GUI script (app/gui/headless_runner): a number beyond a double was an internal error
      {"gui_script_number_overflows_a_double", "s.json", text("[{\"frames\": 1e999}]\n"),
       "gui --headless --script {in} --out {dir}/gui {video}", "", "holds a value JSON cannot represent"},
      {"ljson_edge_to_no_point", "l.ljson", [] { return replaced(ljson_text(113), "[0, 1]", "[0, 113]"); },
       "fit {still} --init-landmarks {in} -o {out}", "out.json", "point index 113"},
  };
}

// gtest names a failing case by this, not by the struct's bytes.
void PrintTo(const BrokenInput& c, std::ostream* os) { *os << c.name; }

std::string expand(std::string s, const std::string& in, const std::string& out, const std::string& dir) {
  const std::pair<const char*, std::string> keys[] = {
      {"{in}", in}, {"{out}", out}, {"{dir}", dir}, {"{video}", kVideo}, {"{still}", kStill}};
  for (const auto& [key, value] : keys)
    for (size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, std::string(key).size(), "'" + value + "'");
  return s;
}

std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.insert(e.path().string());
  return names;
}

class BrokenInputs : public testing::TestWithParam<BrokenInput> {};

TEST_P(BrokenInputs, OneSentenceExitOneNothingWritten) {
  const BrokenInput& c = GetParam();
  if (std::string(c.command).rfind("gui ", 0) == 0) CANDIDE_SKIP_WITHOUT_GUI();
  const std::string dir = test::temp_dir(std::string("broken_") + c.name);
  const std::string in = dir + "/" + c.file;
  if (c.folder) {
    fs::create_directories(in);
    if (c.content && !c.content().empty()) test::write_text(in + "/frame_0001.jpg", c.content());
  } else if (c.content) {
    test::write_text(in, c.content());
  }
  // A previous output, as a user would have from an earlier good run.
  const std::string out = dir + "/" + (*c.output ? c.output : "unused");
  const std::string previous = "previous output, must survive\n";
  if (*c.output) test::write_text(out, previous);
  const auto before = listing(dir);

  const auto r = test::run_candide(expand(c.command, in, out, dir));

  EXPECT_EQ(r.exit_code, 1) << "1 is an input error; 3 an internal error, above 128 a signal. stderr: " << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "exactly one line on stderr: " << r.err;
  const std::string prefix = "candide: ";
  ASSERT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
  const std::string sentence = r.err.substr(prefix.size(), r.err.size() - prefix.size() - 1);
  test::expect_input_error([&] { throw InputError(sentence); }, in, c.expected);
  if (*c.output) {
    EXPECT_EQ(test::read_text(out), previous) << "the previous output was damaged";
  }
  EXPECT_EQ(listing(dir), before) << "the command wrote files despite the bad input";
}

INSTANTIATE_TEST_SUITE_P(EveryReader, BrokenInputs, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<BrokenInput>& p) { return std::string(p.param.name); });

TEST(BrokenInputs, AtLeastFortyCasesCoverEveryReader) {
  const auto all = cases();
  EXPECT_GE(all.size(), 40u);
  for (const char* prefix : {"wfm_", "project_", "fit_", "csv_", "pts_", "ljson_", "video_", "folder_", "jpg_", "png_"}) {
    int n = 0;
    for (const auto& c : all) n += std::string(c.name).rfind(prefix, 0) == 0;
    EXPECT_GE(n, 1) << prefix;
  }
}

// ---- misuse: outputs that would destroy inputs, options that wrap, wrong-looking wordings
//
// Each case starts from files it makes in its folder, runs one command and checks the same
// promises, more strictly: exit status 1, one sentence on stderr holding `expected`, and
// every file of the folder byte-identical afterwards (no file added, none removed, none
// changed, a symbolic link still a link) — an output never overwrites an input, and a
// failed command leaves nothing behind.

using Setup = std::function<void(const std::string& dir)>;

struct Misuse {
  const char* name;
  Setup setup;
  const char* command;   // {dir} is the case's folder, {video} and {still} the sample media
  const char* expected;  // a fragment of the one sentence
};

void copy_to(const std::string& from, const std::string& to) {
  fs::create_directories(fs::path(to).parent_path());
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

void write_png(const std::string& path, int w, int h, int seed = 0) {
  fs::create_directories(fs::path(path).parent_path());
  cv::Mat m(h, w, CV_8UC3);
  cv::randu(m, cv::Scalar::all(seed), cv::Scalar::all(seed + 100));
  ASSERT_TRUE(cv::imwrite(path, m)) << path;
}

// `text` as the file `path`, its folders made first.
void put(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  test::write_text(path, text);
}

// Fits of the still (rows for the given frames), the 113 vertices around its face.
std::string fits_for(std::initializer_list<int> frames) {
  std::string s = csv_header();
  for (int f : frames) s += csv_row(f);
  return s;
}

// Three frames of the still, then a frame that breaks the sequence (written by `bad`).
Setup folder_then(const std::function<void(const std::string& path)>& bad, const char* bad_name) {
  return [bad, bad_name](const std::string& dir) {
    for (int i = 0; i < 3; ++i) copy_to(kStill, dir + "/frames/frame_000" + std::to_string(i) + ".jpg");
    bad(dir + "/frames/" + bad_name);
    test::write_text(dir + "/f.csv", fits_for({0, 1, 2, 3}));
    write_png(dir + "/out/000000.png", 8, 8);  // a previous render, which must survive
  };
}

Setup files(std::vector<std::pair<std::string, std::string>> named_texts, bool with_video = false,
            bool with_still = false) {
  return [named_texts, with_video, with_still](const std::string& dir) {
    for (const auto& [name, text] : named_texts) {
      fs::create_directories(fs::path(dir + "/" + name).parent_path());
      test::write_text(dir + "/" + name, text);
    }
    if (with_video) copy_to(kVideo, dir + "/v.mp4");
    if (with_still) copy_to(kStill, dir + "/p.jpg");
  };
}

std::string fit_with_units(const std::string& au) {
  return R"({"rotation_deg": [0, 0, 0], "translation_px": [198, 139], "scale": 115.6, "au": {)" + au + "}}";
}

std::vector<Misuse> misuses() {
  const auto two_pngs = [](const std::string& dir) {
    write_png(dir + "/a.png", 16, 16, 0);
    write_png(dir + "/b.png", 16, 16, 50);
  };
  const std::string fits = fits_for({0});
  const std::string empty_script = R"({"steps": []})";
  return {
      // Data loss: an output that resolves to an input (by device and inode)
      {"render_onto_its_own_video", files({{"f.csv", fits}}, true),
       "render {dir}/v.mp4 --fits {dir}/f.csv --frames 0:2 -o {dir}/v.mp4", "is the input"},
      {"track_onto_its_own_video", files({}, true), "track {dir}/v.mp4 --detect --frames 0:2 -o {dir}/v.mp4",
       "is the input"},
      {"track_project_onto_its_own_video", files({}, true),
       "track {dir}/v.mp4 --detect --frames 0:2 --project {dir}/v.mp4", "is the input"},
      {"fit_onto_its_own_image", files({}, false, true), "fit {dir}/p.jpg --detect -o {dir}/p.jpg", "is the input"},
      {"fit_overlay_onto_its_own_image", files({}, false, true),
       "fit {dir}/p.jpg --detect -o {dir}/o.json --overlay {dir}/p.jpg", "is the input"},
      {"compare_diff_onto_an_input", two_pngs, "compare {dir}/a.png {dir}/b.png --diff {dir}/a.png", "is the input"},
      {"fit_onto_a_hard_link_of_its_image",
       [](const std::string& dir) {
         copy_to(kStill, dir + "/p.jpg");
         fs::create_hard_link(dir + "/p.jpg", dir + "/h.jpg");
       },
       "fit {dir}/p.jpg --detect -o {dir}/h.jpg", "is the input"},
      {"render_onto_a_symlink_to_its_video",
       [fits](const std::string& dir) {
         copy_to(kVideo, dir + "/v.mp4");
         test::write_text(dir + "/f.csv", fits);
         fs::create_symlink("v.mp4", dir + "/l.mp4");
       },
       "render {dir}/v.mp4 --fits {dir}/f.csv --frames 0:2 -o {dir}/l.mp4", "is the input"},
      {"train_into_its_image_folder", folder_then([](const std::string& p) { copy_to(kStill, p); }, "frame_0003.jpg"),
       "train --media {dir}/frames --fits {dir}/f.csv --status key -o {dir}/frames", "is the input"},
      {"synth_onto_its_photo", files({{"f.json", kFit}}, false, true),
       "synth --image {dir}/p.jpg --fit {dir}/f.json --frames 2 -o {dir}/p.jpg", "is the input"},
      // Outputs that are not regular files
      {"render_video_onto_a_device", files({{"f.csv", fits}}), "render {video} --fits {dir}/f.csv --frames 0:2 -o /dev/null",
       "is a device"},
      // Writers that are not atomic: a render that fails mid-way leaves the previous output
      {"render_failing_mid_way_keeps_the_previous_frames",
       folder_then([](const std::string& p) { write_png(p, 100, 80); }, "frame_0003.png"),
       "render {dir}/frames --fits {dir}/f.csv -o {dir}/out/", "is 100×80, but the folder's first image is"},
      // Integer options that wrap
      {"frames_beyond_2_to_the_32", files({}), "track {video} --detect --frames 4294967296:4294967298 -o {dir}/o.csv",
       "beyond the largest frame number"},
      {"frames_beyond_2_to_the_31", files({{"f.csv", fits}}),
       "render {video} --fits {dir}/f.csv --frames 2147483648: -o {dir}/o.mp4", "beyond the largest frame number"},
      // A bad frame inside the media is an error naming it, not an early end
      {"folder_with_an_image_of_another_size",
       folder_then([](const std::string& p) { write_png(p, 100, 80); }, "frame_0003.png"),
       "track {dir}/frames --detect -o {dir}/o.csv", "frame_0003.png', is 100×80"},
      {"folder_with_a_non_image_named_jpg",
       folder_then([](const std::string& p) { test::write_text(p, garbage(5000)); }, "frame_0003.jpg"),
       "track {dir}/frames --detect -o {dir}/o.csv", "frame_0003.jpg', cannot be decoded"},
      // --init values checked against the model
      {"init_unit_far_outside_its_range", files({{"f.json", fit_with_units(R"("Jaw drop": 1e6)")}}),
       "fit {still} --init {dir}/f.json -o {dir}/o.json", "the value 1e+06, outside its range [-0.2, 1]"},
      {"init_unit_that_is_not_free", files({{"f.json", fit_with_units(R"("Eyes closed": 0.5)")}}),
       "track {video} --init {dir}/f.json --frames 0:2 -o {dir}/o.csv", "which is not free in this run"},
      {"init_unit_by_name_and_by_code", files({{"f.json", fit_with_units(R"("Jaw drop": 0.1, "AUV11": 0.3)")}}),
       "fit {still} --init {dir}/f.json -o {dir}/o.json", "twice"},
      // render and train share one rule for fits of other media
      {"render_with_the_fits_of_a_longer_video", files({{"f.csv", fits_for({0, 5000})}}),
       "render {video} --fits {dir}/f.csv --frames 0:2 -o {dir}/o.mp4", "a row for frame 5000, beyond the end of"},
      // One sentence, not OpenCV's assertion text
      {"au_option_of_commas_only", files({}), "track {video} --detect --au , --frames 0:2 -o {dir}/o.csv",
       "names no animation unit"},
      {"synth_blur_beyond_any_kernel", files({{"f.json", kFit}}),
       "synth --image {still} --fit {dir}/f.json --frames 2 --blur 1e9 -o {dir}/s", "--blur must be"},
      {"overlay_of_an_unknown_image_format", files({}),
       "fit {still} --detect -o {dir}/o.json --overlay {dir}/o.xyz", "'.xyz' is not an image format"},
      {"diff_of_an_unknown_image_format", two_pngs, "compare {dir}/a.png {dir}/b.png --diff {dir}/d.xyz",
       "'.xyz' is not an image format"},
      {"video_of_an_unknown_container", files({{"f.csv", fits}}),
       "render {video} --fits {dir}/f.csv --frames 0:2 -o {dir}/o.xyz", "Cannot write the video"},
      // One sentence, not "filesystem error": an output below a regular file
      {"pts_dir_below_a_file", files({{"plain", "a file"}}),
       "track {video} --detect --frames 0:2 -o {dir}/o.csv --pts-dir {dir}/plain/x", "plain' is a file, not a folder"},
      {"several_media_below_a_file", files({{"plain", "a file"}}),
       "track {video} {still} --detect --frames 0:1 -o {dir}/plain/x", "is a file, not a folder"},
      {"render_below_a_file", files({{"plain", "a file"}, {"f.csv", fits}}),
       "render {video} --fits {dir}/f.csv --frames 0:2 -o {dir}/plain/o.mp4", "is a file, not a folder"},
      {"gui_out_below_a_file", files({{"plain", "a file"}, {"s.json", empty_script}}),
       "gui --headless --script {dir}/s.json --out {dir}/plain/x {video}", "is a file, not a folder"},
      // Not std::bad_alloc
      {"gui_size_beyond_any_screen", files({{"s.json", empty_script}}),
       "gui --headless --size 100000x100000 --script {dir}/s.json --out {dir}/g {video}", "--size must be"},
      // Wordings that misled
      {"synth_background_is_a_folder", files({{"f.json", kFit}, {"bg/readme", "not an image"}}),
       "synth --image {still} --fit {dir}/f.json --frames 2 --background {dir}/bg -o {dir}/s", "is a folder"},
      {"gui_script_drags_a_vertex_the_model_lacks",
       files({{"s.json", R"({"steps": [{"drag_vertex": {"vertex": 500, "to": [10, 10]}}]})"}}),
       "gui --headless --script {dir}/s.json --out {dir}/g {video}", "(the model has 113 vertices)"},
      {"gui_script_waits_two_billion_frames", files({{"s.json", R"({"steps": [{"frames": 2000000000}]})"}}),
       "gui --headless --script {dir}/s.json --out {dir}/g {video}", "not a whole number from 0 to 60000"},
      // A 1×1 image cannot hold a face: one sentence, not OpenCV's assertion (the warp
      // interpolates between neighbours)
      {"init_on_a_one_pixel_image",
       [](const std::string& dir) {
         write_png(dir + "/one.png", 1, 1);
         test::write_text(dir + "/f.json", kFit);
       },
       "fit {dir}/one.png --init {dir}/f.json -o {dir}/o.json", "is 1×1 pixels; a face needs at least 2×2"},
      // train names the image of its folder that it cannot use
      {"train_with_an_image_of_another_size",
       folder_then([](const std::string& p) { write_png(p, 100, 80); }, "frame_0003.png"),
       "train --media {dir}/frames --fits {dir}/f.csv --status key -o {dir}/models", "frame_0003.png', is 100×80"},
      {"train_with_a_non_image_named_jpg",
       folder_then([](const std::string& p) { test::write_text(p, garbage(5000)); }, "frame_0003.jpg"),
       "train --media {dir}/frames --fits {dir}/f.csv --status key -o {dir}/models", "frame_0003.jpg', cannot be decoded"},
      // export: its outputs are guarded like every other command's …
      {"export_onto_its_project", files({{"p.json", project_text()}}),
       "export {dir}/p.json --format csv -o {dir}/p.json", "is the input"},
      {"export_into_its_projects_folder", files({{"proj/a.json", project_text()}}),
       "export {dir}/proj --format csv -o {dir}/proj", "is the input"},
      {"export_textures_into_the_projects_image_folder",
       [](const std::string& dir) {
         for (int i = 0; i < 3; ++i) copy_to(kStill, dir + "/frames/frame_000" + std::to_string(i) + ".jpg");
         put(dir + "/p.json", project_of(dir + "/frames", 3, key_frames(3)));
       },
       "export {dir}/p.json --format textures -o {dir}/frames", "is the input"},
      {"export_through_a_link_in_the_set_to_its_project",
       [](const std::string& dir) {
         put(dir + "/p.json", project_text());
         fs::create_directories(dir + "/set");
         fs::create_symlink("../p.json", dir + "/set/index.csv");
       },
       "export {dir}/p.json --format csv -o {dir}/set", "is the input"},
      {"export_onto_a_device", files({{"p.json", project_text()}}), "export {dir}/p.json --format pts -o /dev/null",
       "is a device"},
      {"export_below_a_file", files({{"p.json", project_text()}, {"plain", "a file"}}),
       "export {dir}/p.json --format pts -o {dir}/plain/set", "plain' is a file, not a folder"},
      {"export_set_whose_video_folder_holds_its_project",  // swapping set/a/ in would delete set/a/a.json
       [](const std::string& dir) {
         put(dir + "/set/a/a.json", project_text());
         put(dir + "/list.txt", dir + "/set/a/a.json\n");
       },
       "export {dir}/list.txt --format pts -o {dir}/set", "holds the input"},
      // … and staged: a failure part-way leaves the previous set as it was, nothing added
      {"export_textures_failing_mid_way_keeps_the_previous_set",
       [](const std::string& dir) {
         for (int i = 0; i < 3; ++i) copy_to(kStill, dir + "/frames/frame_000" + std::to_string(i) + ".jpg");
         put(dir + "/frames/frame_0003.jpg", garbage(5000));
         put(dir + "/p.json", project_of(dir + "/frames", 4, key_frames(4)));
         put(dir + "/set/index.csv", "frame,status,source,error,file,fit\n");
         write_png(dir + "/set/mask.png", 40, 42);
         write_png(dir + "/set/frame_000000.png", 40, 42, 7);
       },
       "export {dir}/p.json --format textures -o {dir}/set", "frame_0003.jpg', cannot be decoded"},
      {"export_set_failing_at_its_second_project_keeps_the_previous_set",
       [](const std::string& dir) {
         put(dir + "/proj/a.json", project_text());
         put(dir + "/proj/b.json", replaced(project_text(), "\"status\": \"key\"", "\"status\": \"approved\""));
         put(dir + "/set/index.csv", "video,frame,status,source,error,file\n");
         put(dir + "/set/a/frame_000000.pts", pts_text(113));
       },
       "export {dir}/proj --format pts -o {dir}/set", "unknown status 'approved'"},
      // A record's source is a closed set of words (core/frame_record.h): another word is
      // damage or another program's file, named with its file and frame, not carried along.
      {"project_with_an_unknown_source",
       files({{"p.json", replaced(project_text(), "\"source\": \"person\"", "\"source\": \"gui\"")}}),
       "export {dir}/p.json --format csv -o {dir}/out", "gives frame 0 an unknown source 'gui'"},
      {"fits_with_an_unknown_source",
       files({{"f.csv", csv_header() + replaced(csv_row(0), ",person,", ",manual,")}}),
       "render {video} --fits {dir}/f.csv --frames 0:2 -o {dir}/o.mp4", "line 2: frame 0 has an unknown source 'manual'"},
  };
}

void PrintTo(const Misuse& c, std::ostream* os) { *os << c.name; }

// Every entry below `dir`: a file's bytes, a link's target, a folder's mark.
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> s;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    const std::string p = it->path().string();
    if (it->is_symlink())
      s[p] = "link to " + fs::read_symlink(it->path()).string();
    else if (it->is_directory())
      s[p] = "folder";
    else
      s[p] = test::read_text(p);
  }
  return s;
}

class Misuses : public testing::TestWithParam<Misuse> {};

TEST_P(Misuses, OneSentenceExitOneEveryFileUnchanged) {
  const Misuse& c = GetParam();
  if (std::string(c.command).rfind("gui ", 0) == 0) CANDIDE_SKIP_WITHOUT_GUI();
  const std::string dir = test::temp_dir(std::string("misuse_") + c.name);
  c.setup(dir);
  const auto before = snapshot(dir);
  std::string command = c.command;
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{dir}", dir}, {"{video}", kVideo}, {"{still}", kStill}})
    for (size_t at; (at = command.find(key)) != std::string::npos;) command.replace(at, key.size(), value);

  const auto r = test::run_candide(command);

  EXPECT_EQ(r.exit_code, 1) << "stderr: " << r.err;
  EXPECT_EQ(r.err.rfind("candide: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "exactly one line on stderr: " << r.err;
  EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  EXPECT_TRUE(r.err.size() >= 2 && r.err[r.err.size() - 2] == '.') << "a sentence ends with a full stop: " << r.err;
  const auto after = snapshot(dir);
  EXPECT_EQ(after.size(), before.size()) << "files were added or removed";
  for (const auto& [path, content] : before) {
    const auto it = after.find(path);
    ASSERT_NE(it, after.end()) << path << " is gone";
    EXPECT_TRUE(it->second == content) << path << " changed";
  }
}

INSTANTIATE_TEST_SUITE_P(OutputsOptionsWordings, Misuses, testing::ValuesIn(misuses()),
                         [](const testing::TestParamInfo<Misuse>& p) { return std::string(p.param.name); });

// ---- what a reader lets through must not crash what comes next

// Regression: a project with scale 1e300 projected to NaN landmarks, and the warp cast NaN
// to an int index (a segfault in the GUI's texture panel). The readers now refuse such
// values; the warp must still give a defined texture (the border pixel) for NaN.
TEST(BrokenInputs, WarpOfNonFiniteLandmarksStaysInsideTheImage) {
  const NormalizedImage ni(test::real_model());
  const cv::Mat gray(48, 64, CV_8UC1, cv::Scalar(77));
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), 1e300}) {
    const Eigen::Matrix2Xd landmarks = Eigen::Matrix2Xd::Constant(2, test::real_model().vertex_count(), bad);
    Eigen::VectorXf x;
    ni.warp(gray, landmarks, x);
    ASSERT_EQ(x.size(), ni.pixel_count());
    EXPECT_TRUE(x.allFinite()) << bad;
  }
}

// ---- writers never put a non-finite number into a file (and leave the old file alone)

TEST(NonFiniteValues, FitWriterRefusesAndKeepsTheOldFile) {
  const std::string dir = test::temp_dir("nonfinite_fit");
  const std::string path = dir + "/fit.json";
  Fit good;
  good.pose.scale = 100;
  write_fit_file(path, good);
  const std::string before = test::read_text(path);
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Fit f = good;
    f.pose.tx = bad;
    test::expect_input_error([&] { write_fit_file(path, f); }, path, "not finite");
    f = good;
    f.au["Jaw drop"] = bad;
    test::expect_input_error([&] { write_fit_file(path, f); }, path, "Jaw drop");
    f = good;
    f.su["Head height"] = bad;
    test::expect_input_error([&] { write_fit_file(path, f); }, path, "Head height");
  }
  EXPECT_EQ(test::read_text(path), before);
  EXPECT_EQ(read_fit_file(path).pose.scale, 100);
}

TEST(NonFiniteValues, TableAndLandmarkWritersRefuse) {
  const std::string dir = test::temp_dir("nonfinite_table");
  FrameTable table;
  FrameRecord r;
  r.status = FrameStatus::adapted;
  r.b = Eigen::VectorXd::Zero(6);
  r.b[5] = 100;
  Eigen::Matrix2Xd vertices = Eigen::Matrix2Xd::Constant(2, 3, 50.0);
  vertices(1, 2) = std::numeric_limits<double>::quiet_NaN();
  table.rows.push_back(r);
  table.vertices.push_back(vertices);
  test::expect_input_error([&] { write_frame_table(dir + "/t.csv", table); }, dir + "/t.csv", "not finite");
  test::expect_input_error([&] { write_pts(dir + "/l.pts", vertices); }, dir + "/l.pts", "not finite");
  EXPECT_FALSE(fs::exists(dir + "/t.csv"));
  EXPECT_FALSE(fs::exists(dir + "/l.pts"));
}

}  // namespace
