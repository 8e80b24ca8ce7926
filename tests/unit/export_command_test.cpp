// `candide export` on a project made here: synthetic frames with known fits on disk, a
// project file written by the project writer, every format exported and read back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <algorithm>
#include <array>
#include <set>
#include <sstream>

#include "candide/geometry/fit.h"
#include "candide/io/fit_json.h"
#include "candide/io/frame_table.h"
#include "candide/io/ljson_file.h"
#include "candide/model/mesh_edges.h"
#include "candide/io/project_file.h"
#include "candide/io/pts_file.h"
#include "candide/io/shape_sidecar.h"
#include "candide/model/ibug68_mapping.h"
#include "synthetic_scene.h"
#include "test_support.h"
#include "candide/texture/normalized_image.h"
#include "candide/texture/gray_image.h"
#include "candide/track/frame_source.h"
#include "candide/project/project_frames.h"
#include "candide/util/text.h"

using namespace candide;
namespace fs = std::filesystem;

namespace {

constexpr int kMediaFrames = 7;
constexpr double kHeadHeight = 0.1;  // a σ the export must apply

struct Scene {
  std::string dir, media, project;
  ShapeBasis basis{test::real_model(), default_animation_units()};
  std::vector<Eigen::VectorXd> b;  // per frame
  std::map<int, FrameStatus> status;
};

// Frames 0–6 of a synthetic face turning slowly; fits on 0–5 with statuses key, adapted,
// propagated, lost, propagated, key; frame 6 has none.
const Scene& scene() {
  static const Scene s = [] {
    Scene sc;
    sc.dir = test::temp_dir("export_scene");
    sc.media = sc.dir + "/media";
    fs::create_directories(sc.media);
    const Model& model = test::real_model();
    Eigen::VectorXd sigma = Eigen::VectorXd::Zero(int(model.shape_units.size()));
    sigma[*model.find_shape_unit("Head height")] = kHeadHeight;
    sc.basis.set_shape_parameters(sigma);
    const test::SyntheticFace face(model);
    for (int f = 0; f < kMediaFrames; ++f) {
      Eigen::VectorXd b = test::typical_parameters(sc.basis);
      b[1] += 2.0 * f;   // ry
      b[3] += 3.0 * f;   // tx
      b[6] += 0.05 * f;  // jaw drop
      sc.b.push_back(b);
      char name[32];
      std::snprintf(name, sizeof name, "/f%03d.png", f);
      cv::imwrite(sc.media + name, face.render(sc.basis, b));
    }
    Project p;
    p.media_path = sc.media;
    p.media_frame_count = kMediaFrames;
    p.media_hash = media_content_hash(sc.media);
    p.model_path = test::model_path();
    p.model_sha256 = sha256_of_file(test::model_path());
    p.sigma["Head height"] = kHeadHeight;
    const FrameStatus statuses[] = {FrameStatus::key, FrameStatus::adapted, FrameStatus::propagated,
                                    FrameStatus::lost, FrameStatus::propagated, FrameStatus::key};
    const RecordSource sources[] = {RecordSource::person,     RecordSource::detect,     RecordSource::exhaustive,
                                    RecordSource::exhaustive, RecordSource::exhaustive, RecordSource::person};
    for (int f = 0; f < 6; ++f) {
      ProjectFrame pf;
      pf.frame = f;
      pf.status = statuses[f];
      pf.source = sources[f];
      if (f != 0 && f != 5) pf.error = 100.0 + f;
      pf.fit = parameters_to_fit(sc.b[f], sc.basis);
      pf.fit.su.clear();  // the project keeps σ once, as the GUI saves it
      p.frames.push_back(pf);
      sc.status[f] = statuses[f];
    }
    sc.project = sc.dir + "/scene.candide.json";
    save_project(sc.project, p);
    return sc;
  }();
  return s;
}

// Runs the export and returns the frame numbers index.csv lists.
std::vector<int> run_export(const std::string& args, const std::string& out) {
  auto r = test::run_candide("export " + scene().project + " " + args + " -o " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("exported"), std::string::npos) << r.out;
  std::vector<int> frames;
  std::istringstream in(test::read_text(out + "/index.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("frame,status,source,error,file", 0), 0u) << line;
  while (std::getline(in, line)) frames.push_back(std::stoi(line.substr(0, line.find(','))));
  return frames;
}

Eigen::Matrix2Xd projected(int f) { return project_parameters(scene().b[f], scene().basis); }

std::set<std::string> files_in(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

}  // namespace

TEST(ExportCommand, PtsAreOneBasedProjectedVerticesOfTheDefaultFrames) {
  const std::string out = test::temp_dir("export_pts");
  const std::vector<int> frames = run_export("--format pts --points all --no-images", out);
  EXPECT_EQ(frames, (std::vector<int>{0, 1, 2, 4, 5}));  // every fitted frame but the lost one
  EXPECT_EQ(files_in(out), (std::set<std::string>{"index.csv", "points.csv", "triangles.txt", "frame_000000.pts",
                                                   "frame_000001.pts", "frame_000002.pts", "frame_000004.pts",
                                                   "frame_000005.pts"}));
  for (int f : frames) {
    SCOPED_TRACE(f);
    char name[40];
    std::snprintf(name, sizeof name, "/frame_%06d.pts", f);
    const Eigen::Matrix2Xd v = projected(f);
    const Eigen::Matrix2Xd back = read_pts(out + name);
    ASSERT_EQ(back.cols(), 113);
    EXPECT_LT((back - v).cwiseAbs().maxCoeff(), 1e-5);
    // The file itself is 1-based: its first point is vertex 0 plus one pixel in x and y.
    std::istringstream text(test::read_text(out + name));
    std::string line;
    for (int k = 0; k < 4; ++k) std::getline(text, line);
    auto tokens = split_tokens(line);
    ASSERT_EQ(tokens.size(), 2u);
    EXPECT_NEAR(*parse_double(tokens[0]), v(0, 0) + 1.0, 1e-5);
    EXPECT_NEAR(*parse_double(tokens[1]), v(1, 0) + 1.0, 1e-5);
  }
}

// The default: the 104 vertices some triangle uses (points.csv says which vertex each is),
// their triangles renumbered (triangles.txt), and each frame's image beside its .pts under the
// same stem: the media's frame of that number, counted from 0, pixel for pixel (PNG).
TEST(ExportCommand, DefaultIsTheMeshedVerticesBesideEachFramesImage) {
  const std::string out = test::temp_dir("export_default");
  const std::vector<int> frames = run_export("--format pts", out);
  EXPECT_EQ(frames, (std::vector<int>{0, 1, 2, 4, 5}));
  const Model& model = test::real_model();
  std::vector<int> vertex;  // point k of the set is vertex[k]
  std::istringstream table(test::read_text(out + "/points.csv"));
  std::string line;
  std::getline(table, line);
  EXPECT_EQ(line, "point,vertex_a,weight_a,vertex_b,weight_b,vertex_c,weight_c");
  while (std::getline(table, line)) {
    int k, a, b, c;
    double wa, wb, wc;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%d,%lf,%d,%lf,%d,%lf", &k, &a, &wa, &b, &wb, &c, &wc), 7) << line;
    EXPECT_EQ(k, int(vertex.size()));
    EXPECT_EQ(a, b);
    EXPECT_EQ(a, c);
    EXPECT_EQ(wa, 1.0);
    EXPECT_EQ(wb, 0.0);
    EXPECT_EQ(wc, 0.0);
    vertex.push_back(a);
  }
  ASSERT_EQ(vertex.size(), 104u);
  for (int twin : {4, 35, 36, 37, 38, 39, 41, 42, 43})
    EXPECT_EQ(std::count(vertex.begin(), vertex.end(), twin), 0) << "vertex " << twin << " is on no triangle";
  // Every model triangle, in the set's numbering.
  std::istringstream tri(test::read_text(out + "/triangles.txt"));
  std::set<std::array<int, 3>> back, want(model.triangles.begin(), model.triangles.end());
  for (int i, j, k; tri >> i >> j >> k;) back.insert({vertex.at(i), vertex.at(j), vertex.at(k)});
  EXPECT_EQ(back, want);
  auto media = open_frame_source(scene().media);
  cv::Mat bgr;
  for (int f : frames) {
    SCOPED_TRACE(f);
    const std::string stem = out + "/" + frame_file_name(f, "");
    const Eigen::Matrix2Xd pts = read_pts(stem + ".pts");
    ASSERT_EQ(pts.cols(), 104);
    for (int k = 0; k < 104; ++k) EXPECT_LT((pts.col(k) - projected(f).col(vertex[k])).cwiseAbs().maxCoeff(), 1e-5);
    ASSERT_TRUE(media->read(f, bgr));
    const cv::Mat image = cv::imread(stem + ".png", cv::IMREAD_UNCHANGED);
    ASSERT_EQ(image.size(), bgr.size());
    EXPECT_EQ(cv::norm(image, bgr, cv::NORM_INF), 0.0) << "not the media's frame " << f;
  }
}

// --points ibug68: the engine's mapping's 68 points, in iBUG order, menpo's group "ibug68";
// no triangles of its own (menpo's face_ibug_68_to_face_ibug_68_trimesh labeller has them).
// --jpeg-quality: the images as JPEG.
TEST(ExportCommand, Ibug68IsTheMappingsPointsAndJpegImagesAreTheFrames) {
  const std::string out = test::temp_dir("export_ibug68");
  EXPECT_EQ(run_export("--format ljson --points ibug68 --jpeg-quality 90 --status key", out), (std::vector<int>{0, 5}));
  EXPECT_FALSE(fs::exists(out + "/triangles.txt"));
  auto media = open_frame_source(scene().media);
  cv::Mat bgr;
  for (int f : {0, 5}) {
    SCOPED_TRACE(f);
    const std::string stem = out + "/" + frame_file_name(f, "");
    const LjsonLandmarks l = read_ljson(stem + ".ljson");
    EXPECT_EQ(l.group, "ibug68");
    EXPECT_LT((l.points - ibug68_from_vertices(projected(f))).cwiseAbs().maxCoeff(), 1e-9);
    ASSERT_TRUE(media->read(f, bgr));
    const cv::Mat image = cv::imread(stem + ".jpg", cv::IMREAD_COLOR);
    ASSERT_EQ(image.size(), bgr.size());
    EXPECT_LT(cv::norm(image, bgr, cv::NORM_L1) / double(bgr.total() * 3), 4.0) << "not the media's frame " << f;
  }
  EXPECT_NE(test::read_text(out + "/index.csv").find("frame_000005.ljson,frame_000005.jpg"), std::string::npos);
}

TEST(ExportCommand, StatusAndFramesSelectExactlyThoseFrames) {
  const std::string out = test::temp_dir("export_filters");
  EXPECT_EQ(run_export("--format pts --status key,adapted", out + "/a"), (std::vector<int>{0, 1, 5}));
  EXPECT_EQ(run_export("--format pts --status lost", out + "/b"), (std::vector<int>{3}));
  EXPECT_EQ(run_export("--format pts --frames 1:3", out + "/c"), (std::vector<int>{1, 2}));
  EXPECT_EQ(run_export("--format pts --status propagated,lost --frames 3:", out + "/d"), (std::vector<int>{3, 4}));
  EXPECT_EQ(files_in(out + "/a"), (std::set<std::string>{"index.csv", "points.csv", "triangles.txt", "frame_000000.pts",
                                                        "frame_000000.png", "frame_000001.pts", "frame_000001.png",
                                                        "frame_000005.pts", "frame_000005.png"}));
}

TEST(ExportCommand, CsvHoldsTheChosenFramesFits) {
  const std::string out = test::temp_dir("export_csv");
  EXPECT_EQ(run_export("--format csv --status key,propagated", out), (std::vector<int>{0, 2, 4, 5}));
  const FrameTable t = read_frame_table(out + "/fits.csv");
  EXPECT_EQ(t.au_codes, scene().basis.unit_codes());
  ASSERT_EQ(t.rows.size(), 4u);
  const int want[] = {0, 2, 4, 5};
  for (size_t k = 0; k < 4; ++k) {
    const FrameRecord& r = t.rows[k];
    SCOPED_TRACE(r.frame);
    EXPECT_EQ(r.frame, want[k]);
    EXPECT_EQ(r.status, scene().status.at(r.frame));
    EXPECT_LT((r.b - scene().b[r.frame]).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((t.vertices[k] - projected(r.frame)).cwiseAbs().maxCoeff(), 1e-5);
  }
  EXPECT_EQ(t.rows[0].source, RecordSource::person);
  EXPECT_TRUE(std::isnan(t.rows[0].error));
  EXPECT_NEAR(t.rows[1].error, 102.0, 1e-9);
  // The σ the vertices were projected under, beside the CSV, so `train --fits` rebuilds them.
  const auto sigma = read_shape_sidecar(out + "/fits.csv", test::real_model());
  ASSERT_TRUE(sigma.has_value());
  EXPECT_DOUBLE_EQ((*sigma)[*test::real_model().find_shape_unit("Head height")], kHeadHeight);
}

TEST(ExportCommand, LjsonFilesAreTheMeshInMenposOrder) {
  const std::string out = test::temp_dir("export_ljson");
  const std::vector<int> frames = run_export("--format ljson --status adapted,propagated --points all --no-images", out);
  EXPECT_EQ(frames, (std::vector<int>{1, 2, 4}));
  for (int f : frames) {
    SCOPED_TRACE(f);
    char name[40];
    std::snprintf(name, sizeof name, "/frame_%06d.ljson", f);
    const LjsonLandmarks l = read_ljson(out + name);  // checks the version and every index
    EXPECT_LT((l.points - projected(f)).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(l.connectivity, mesh_edges(test::real_model().triangles));
    const nlohmann::json j = nlohmann::json::parse(test::read_text(out + name));
    EXPECT_EQ(j.at("version"), 3);  // the only version menpo writes, and reads without a warning
    EXPECT_DOUBLE_EQ(j["groups"]["candide3"]["landmarks"]["points"][0][0].get<double>(), projected(f)(1, 0));  // y first
  }
}

TEST(ExportCommand, TexturesAreTheNormalisedImagesWithTheirFits) {
  const std::string out = test::temp_dir("export_textures");
  const std::vector<int> frames = run_export("--format textures", out);
  EXPECT_EQ(frames, (std::vector<int>{0, 1, 2, 4, 5}));
  const Model& model = test::real_model();
  const NormalizedImage image(model);
  // textures/ holds one picture a frame and nothing else (a folder import finds as many
  // images as frames); the mask, the fits and the index are beside it.
  EXPECT_EQ(files_in(out), (std::set<std::string>{"index.csv", "mask.png", "textures", "fits"}));
  EXPECT_EQ(files_in(out + "/textures"), (std::set<std::string>{"frame_000000.png", "frame_000001.png", "frame_000002.png",
                                                               "frame_000004.png", "frame_000005.png"}));
  const cv::Mat mask = cv::imread(out + "/mask.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(mask.type(), CV_8UC1);
  ASSERT_EQ(mask.cols, image.settings().width);
  ASSERT_EQ(mask.rows, image.settings().height);
  EXPECT_EQ(cv::countNonZero(mask), image.pixel_count());
  auto media = open_frame_source(scene().media);
  std::vector<Eigen::VectorXf> textures;
  for (int f : frames) {
    SCOPED_TRACE(f);
    char png[40], json[40];
    std::snprintf(png, sizeof png, "/textures/frame_%06d.png", f);
    std::snprintf(json, sizeof json, "/fits/frame_%06d.json", f);
    const cv::Mat t = cv::imread(out + png, cv::IMREAD_UNCHANGED);
    ASSERT_EQ(t.type(), CV_8UC1);
    ASSERT_EQ(t.cols, 40);
    ASSERT_EQ(t.rows, 42);
    // The frame's raw texture under its fit, pixel by pixel.
    cv::Mat bgr;
    ASSERT_TRUE(media->read(f, bgr));
    Eigen::VectorXf raw(image.pixel_count());
    image.sample(to_gray(bgr), projected(f), raw.data());
    Eigen::VectorXf mine(image.pixel_count());
    for (int k = 0; k < image.pixel_count(); ++k) {
      const cv::Point p = image.pixel(k);
      mine[k] = t.at<uchar>(p.y, p.x);
      EXPECT_LE(std::abs(mine[k] - raw[k]), 0.5f + 1e-3f) << k;
    }
    EXPECT_EQ(cv::countNonZero(t & ~mask), 0) << "texture outside the mask";
    textures.push_back(mine);
    // The fit beside it reads back, shape units included.
    const Fit fit = read_fit_file(out + json);
    EXPECT_LT((fit_to_parameters(fit, scene().basis) - scene().b[f]).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_NEAR(fit.su.at("Head height"), kHeadHeight, 1e-12);
  }
  // Geometric normalisation: the same skin under the right fits gives nearly the same
  // texture in every frame, though the head turns and moves.
  for (size_t k = 1; k < textures.size(); ++k) {
    Eigen::VectorXf a = textures[0].array() - textures[0].mean(), c = textures[k].array() - textures[k].mean();
    EXPECT_GT(a.dot(c) / (a.norm() * c.norm()), 0.9f) << "frame " << frames[k];
  }
}

TEST(ExportCommand, BadRequestsAreOneSentence) {
  const std::string out = test::temp_dir("export_bad");
  auto one_line = [](const test::CommandResult& r) {
    EXPECT_NE(r.exit_code, 0);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  auto r = test::run_candide("export " + scene().project + " --format pts --status keyframe -o " + out);
  one_line(r);
  EXPECT_NE(r.err.find("keyframe"), std::string::npos) << r.err;
  r = test::run_candide("export " + scene().project + " --format pts --status lost --frames 4:6 -o " + out);
  one_line(r);
  EXPECT_NE(r.err.find("No frame of the project '" + scene().project + "' has the status lost in --frames 4:6."),
            std::string::npos) << r.err;
  r = test::run_candide("export " + out + "/missing.json --format csv -o " + out);
  one_line(r);
  EXPECT_NE(r.err.find(out + "/missing.json"), std::string::npos) << r.err;
  r = test::run_candide("export " + scene().project + " --format textures --media " + out + "/nowhere -o " + out);
  one_line(r);
  EXPECT_NE(r.err.find(out + "/nowhere"), std::string::npos) << r.err;
  r = test::run_candide("export " + scene().project + " --format obj -o " + out);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(fs::exists(out + "/index.csv"));  // nothing half-done is announced as an export
}
