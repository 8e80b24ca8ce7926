// menpo's LJSON: what we write is version 3 with the structure menpo's importer reads (one
// named group, [y, x] points, in-range connectivity, every point labelled), reads back
// exactly, works as an initial fit; version 2 and menpo's own version-3 files read too; and
// broken files are refused with one sentence naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "candide/export/set_landmarks.h"
#include "candide/geometry/fit.h"
#include "candide/io/fit_json.h"
#include "candide/fit/landmark_fit.h"
#include "candide/fit/landmark_start.h"
#include "candide/io/ljson_file.h"
#include "test_support.h"
#include "candide/util/input_error.h"

using namespace candide;

namespace {

const ShapeBasis& basis() {
  static const ShapeBasis b(test::real_model(), default_animation_units());
  return b;
}

// The 113 vertices as an export writes them (--points all).
LjsonLandmarks vertex_ljson(const Eigen::Matrix2Xd& vertices) {
  return set_ljson(make_point_set(test::real_model(), PointSetKind::all), vertices);
}

Eigen::VectorXd known_b() {
  Eigen::VectorXd b(12);
  b << 7, -14, 3, 181.25, 143.5, 104, 0.35, -0.15, 0.2, 0.1, -0.2, 0.3;
  return b;
}

}  // namespace

TEST(LjsonFile, HasTheStructureMenpoReads) {
  const Model& model = test::real_model();
  const Eigen::Matrix2Xd v = project_parameters(known_b(), basis());
  const std::string path = test::temp_dir("ljson_structure") + "/face.ljson";
  write_ljson(path, vertex_ljson(v));
  const nlohmann::json file = nlohmann::json::parse(test::read_text(path));
  EXPECT_EQ(file.at("version"), 3);
  ASSERT_EQ(file.at("groups").size(), 1u);
  const nlohmann::json& j = file["groups"].at("candide3");
  const auto& points = j.at("landmarks").at("points");
  ASSERT_EQ(points.size(), 113u);
  for (int k = 0; k < 113; ++k) {
    // menpo's image axis order: row (y) first, 0-based.
    EXPECT_DOUBLE_EQ(points[k][0].get<double>(), v(1, k)) << k;
    EXPECT_DOUBLE_EQ(points[k][1].get<double>(), v(0, k)) << k;
  }
  const auto& edges = j.at("landmarks").at("connectivity");
  std::set<std::pair<int, int>> seen;
  for (const auto& e : edges) {
    ASSERT_EQ(e.size(), 2u);
    const int a = e[0], b = e[1];
    EXPECT_GE(a, 0);
    EXPECT_LT(b, 113);
    EXPECT_LT(a, b);
    EXPECT_TRUE(seen.insert({a, b}).second) << "edge listed twice";
  }
  // Every triangle side is an edge; nothing else is.
  std::set<std::pair<int, int>> sides;
  for (const auto& t : model.triangles)
    for (int k = 0; k < 3; ++k) sides.insert({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
  EXPECT_EQ(seen, sides);
  // menpo builds a mask per label and wants every point labelled.
  ASSERT_EQ(j.at("labels").size(), 1u);
  EXPECT_EQ(j["labels"][0].at("label"), "candide3");
  std::set<int> labelled;
  for (const auto& i : j["labels"][0].at("mask")) labelled.insert(i.get<int>());
  EXPECT_EQ(labelled.size(), 113u);
  EXPECT_EQ(*labelled.rbegin(), 112);
}

TEST(LjsonFile, RoundTripIsExact) {
  const LjsonLandmarks written = vertex_ljson(project_parameters(known_b(), basis()));
  const std::string path = test::temp_dir("ljson_round_trip") + "/face.ljson";
  write_ljson(path, written);
  const LjsonLandmarks back = read_ljson(path);
  EXPECT_EQ(back.points, written.points);  // JSON numbers are written with 17 digits
  EXPECT_EQ(back.connectivity, written.connectivity);
  ASSERT_EQ(back.labels.size(), 1u);
  EXPECT_EQ(back.labels[0].label, "candide3");
  EXPECT_EQ(back.labels[0].mask, written.labels[0].mask);
}

TEST(LjsonFile, IsAnInitialFit) {
  const std::string path = test::temp_dir("ljson_init") + "/face.ljson";
  write_ljson(path, vertex_ljson(project_parameters(known_b(), basis())));
  const Eigen::VectorXd b = fit_to_parameters(start_from_landmark_files(basis(), {path}, ShapeMode::fixed).fits.at(0), basis());
  EXPECT_LT((b - known_b()).cwiseAbs().maxCoeff(), 1e-5);
}

// A version-3 file as menpo 0.11's exporter writes one shape (indented, keys sorted, the
// group "LJSON", no labels), and a version-2 file as earlier Candide exports wrote: both are
// the initial fit, by the path --init-landmarks takes (fit/landmark_start.h, io/landmark_file.h).
std::string menpo_text(const Eigen::Matrix2Xd& v, int version) {
  nlohmann::json points = nlohmann::json::array();
  for (int k = 0; k < v.cols(); ++k) points.push_back({v(1, k), v(0, k)});
  nlohmann::json group = {{"landmarks", {{"points", points}}}, {"labels", nlohmann::json::array()}};
  nlohmann::json j = version == 3 ? nlohmann::json{{"version", 3}, {"groups", {{"LJSON", group}}}} : group;
  if (version == 2) j["version"] = 2;
  return j.dump(4);
}

TEST(LjsonFile, MenposVersion3AndTheOldVersion2AreInitialFits) {
  const std::string dir = test::temp_dir("ljson_versions");
  const Eigen::Matrix2Xd v = project_parameters(known_b(), basis());
  for (int version : {2, 3}) {
    SCOPED_TRACE(version);
    const std::string path = dir + "/v" + std::to_string(version) + ".ljson";
    test::write_text(path, menpo_text(v, version));
    EXPECT_EQ(read_ljson(path).group, version == 3 ? "LJSON" : "");
    const Eigen::VectorXd b =
        fit_to_parameters(start_from_landmark_files(basis(), {path}, ShapeMode::fixed).fits.at(0), basis());
    EXPECT_LT((b - known_b()).cwiseAbs().maxCoeff(), 1e-5);
  }
}

// The report: `candide fit f.png --init-landmarks v3.ljson` said "has version 3; expected 2".
TEST(LjsonFile, FitTakesAVersion3File) {
  const std::string dir = test::temp_dir("ljson_v3_cli");
  Eigen::VectorXd b = known_b();
  b[3] = 360, b[4] = 290, b[5] = 200;  // a face in the middle of the 720×576 still
  test::write_text(dir + "/face.ljson", menpo_text(project_parameters(b, basis()), 3));
  const auto r = test::run_candide("fit " + std::string(CANDIDE_ASSETS_DIR) + "/media/franck_02045.jpg --init-landmarks " +
                                   dir + "/face.ljson -o " + dir + "/fit.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(read_fit_file(dir + "/fit.json").pose.tx, 360, 0.5);
}

TEST(LjsonFile, WritingRefusesNonFinitePoints) {
  LjsonLandmarks l = vertex_ljson(project_parameters(known_b(), basis()));
  l.points(1, 40) = std::nan("");
  const std::string path = test::temp_dir("ljson_nan") + "/x.ljson";
  test::expect_input_error([&] { write_ljson(path, l); }, path, "not finite");
  EXPECT_FALSE(std::ifstream(path).good());
}

TEST(LjsonFile, BrokenFilesGiveOneSentence) {
  struct Broken {
    const char* name;
    std::string text;
    const char* expected;
  };
  const std::string ok_points = R"("points": [[1, 2], [3, 4], [5, 6]])";
  const std::vector<Broken> cases = {
      {"empty", "", "is empty"},
      {"truncated", R"({"version": 2, "landmarks": {"points": [[1, 2], [3,)", "is not valid JSON (it breaks off or is malformed at byte"},
      {"nan_literal", R"({"version": 2, "landmarks": {"points": [[NaN, 2]]}, "labels": []})", "is not valid JSON"},
      {"array", "[1, 2]", "is not a JSON object"},
      {"no_version", R"({"landmarks": {)" + ok_points + "}}", "has no 'version'"},
      {"version_1", R"({"version": 1, "groups": []})", "has version 1; expected 2 or 3 (menpo's LJSON)"},
      {"version_4", R"({"version": 4, "groups": {}})", "has version 4; expected 2 or 3"},
      {"version_text", R"({"version": "2", "landmarks": {)" + ok_points + "}}", "has version \"2\"; expected 2 or 3"},
      {"v3_no_groups", R"({"version": 3, "landmarks": {)" + ok_points + "}}", "has no 'groups' object (LJSON version 3)"},
      {"v3_empty", R"({"version": 3, "groups": {}})", "has no landmark group"},
      {"v3_two_groups",
       R"({"version": 3, "groups": {"a": {"landmarks": {)" + ok_points + R"(}, "labels": []}, "b": {"landmarks": {)" + ok_points +
           R"(}, "labels": []}}})",
       "has 2 landmark groups ('a', 'b'); a fit takes a file of one face's points, one group"},
      {"v3_group_not_object", R"({"version": 3, "groups": {"LJSON": [1, 2]}})", "has a group 'LJSON' that is not an object"},
      {"v3_null_point", R"({"version": 3, "groups": {"LJSON": {"landmarks": {"points": [[1, 2], [null, null]]}, "labels": []}}})",
       "has a missing (null) point 1"},
      {"no_landmarks", R"({"version": 2, "labels": []})", "has no 'landmarks' object"},
      {"no_points", R"({"version": 2, "landmarks": {"connectivity": []}})", "has no 'landmarks.points' array"},
      {"null_point", R"({"version": 2, "landmarks": {"points": [[1, 2], [null, null]]}})", "has a missing (null) point 1"},
      {"three_values", R"({"version": 2, "landmarks": {"points": [[1, 2, 3]]}})", "has point 0 that is not a pair of numbers [y, x]"},
      {"text_value", R"({"version": 2, "landmarks": {"points": [[1, 2], ["a", 2]]}})", "has point 1 that is not a pair"},
      {"huge", R"({"version": 2, "landmarks": {"points": [[1e999, 2]]}})", "is not valid JSON (a number is too large)"},
      {"edge_out_of_range", R"({"version": 2, "landmarks": {)" + ok_points + R"(, "connectivity": [[0, 1], [2, 3]]}})",
       "has connectivity entry 1 with point index 3, outside 0…2"},
      {"edge_negative", R"({"version": 2, "landmarks": {)" + ok_points + R"(, "connectivity": [[-1, 1]]}})",
       "with point index -1"},
      {"edge_triple", R"({"version": 2, "landmarks": {)" + ok_points + R"(, "connectivity": [[0, 1, 2]]}})",
       "has connectivity entry 0 that is not a pair [i, j]"},
      {"mask_out_of_range", R"({"version": 2, "landmarks": {)" + ok_points + R"(}, "labels": [{"label": "a", "mask": [0, 7]}]})",
       "has label 0's mask with point index 7"},
      {"label_without_mask", R"({"version": 2, "landmarks": {)" + ok_points + R"(}, "labels": [{"label": "a"}]})",
       "has label 0 without a 'label' name and a 'mask' index list"},
  };
  const std::string dir = test::temp_dir("ljson_broken");
  for (const auto& b : cases) {
    SCOPED_TRACE(b.name);
    const std::string path = dir + "/" + b.name + ".ljson";
    test::write_text(path, b.text);
    test::expect_input_error([&] { read_ljson(path); }, path, b.expected);
  }
  // A well-formed file of the wrong size is refused where it is used as a fit.
  const std::string three = dir + "/three.ljson";
  test::write_text(three, R"({"version": 2, "landmarks": {)" + ok_points + "}}");
  EXPECT_EQ(read_ljson(three).points.cols(), 3);
  test::expect_input_error([&] { start_from_landmark_files(basis(), {three}, ShapeMode::fixed).fits.at(0); }, three,
                           "has 3 points; expected 113 (Candide-3) or 68 (iBUG)");
  test::expect_input_error([&] { read_ljson(dir + "/missing.ljson"); }, dir + "/missing.ljson", "Cannot open");
}
