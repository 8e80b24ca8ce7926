#include "rendered_start.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "candide/eval/ground_truth_sequence.h"
#include "candide/track/frame_source.h"
#include "candide/track/model_source.h"
#include "candide/track/track_start.h"
#include "candide/track/tracking_models.h"
#include "test_support.h"

namespace candide::test {

RenderedStart start_on_rendered_head(const std::string& face, const std::string& pose, const std::string& dir) {
  const std::string photo = std::string(CANDIDE_ASSETS_DIR) + "/media/" + face + ".jpg";
  const std::string fit = dir + "/" + face + ".json";
  if (!std::ifstream(fit)) {
    const auto made = run_candide("fit " + photo + " --detect -o " + fit);
    if (made.exit_code != 0) return {"fit: " + made.err, {}, {}};
  }
  const std::string seq = dir + "/" + face + "_" + pose;
  const auto r = run_candide("synth --image " + photo + " --fit " + fit + " --truth-pose " + pose +
                             " --truth-shape 1 --frames 1 --renderer cpu -o " + seq);
  if (r.exit_code != 0) return {"synth: " + r.err, {}, {}};
  const GroundTruthSequence truth = read_ground_truth_sequence(seq, real_model());
  const cv::Mat frame0 = read_image(seq + "/frames/000000.png");
  TrackingModels models(real_model(), TrackerSettings{});
  StartRequest request;
  request.review = false;
  return {"", truth.truth.rows[0].b, make_track_start(request, frame0, 0, models, ModelSource{}).b};
}

std::vector<double> start_rotation_errors(const std::vector<std::pair<std::string, std::string>>& heads, int axis,
                                          const std::string& dir) {
  std::vector<double> errors;
  for (const auto& [face, pose] : heads) {
    const RenderedStart r = start_on_rendered_head(face, pose, dir);
    if (!r.error.empty()) {
      ADD_FAILURE() << face << " at " << pose << ": " << r.error;
      continue;
    }
    errors.push_back(std::abs(r.read[axis] - r.truth[axis]));
    std::printf("%s, true pose %s: read %.2f° against %.2f°, %.2f° off\n", face.c_str(), pose.c_str(), r.read[axis],
                r.truth[axis], errors.back());
  }
  return errors;
}

}  // namespace candide::test
