#pragma once
// One portrait's texture on a head at a known pose (`candide synth --truth-pose`, frame 0 on the
// CPU; the photo's own `fit --detect` only textures the mesh), and what the start of
// `track --detect` (make_track_start, no trained model) reads on it: truth placed independently
// of any start, for the tests of the start's rotation.
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace candide::test {

struct RenderedStart {
  std::string error;     // empty, or why the render could not be made
  Eigen::VectorXd truth;  // frame 0's true parameters b
  Eigen::VectorXd read;   // the start's b
};

// `face`: a photo in assets/media without ".jpg"; `pose`: synth's "PITCH,YAW"; `dir`: a folder for
// the fit and the sequence.
RenderedStart start_on_rendered_head(const std::string& face, const std::string& pose, const std::string& dir);

// The start's absolute error in rotation `axis` (0 pitch, 1 yaw, degrees) on each (face, pose)
// head, each printed; a head that could not be rendered fails the test and is left out.
std::vector<double> start_rotation_errors(const std::vector<std::pair<std::string, std::string>>& heads, int axis,
                                          const std::string& dir);

}  // namespace candide::test
