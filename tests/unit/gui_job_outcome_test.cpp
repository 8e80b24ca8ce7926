// A GUI job's outcome is a kind and a text (app/gui/job_outcome.h), not a sentence the UI
// compares: the Auto-fit's "place the mesh by dragging it" was unreachable while the UI
// compared the outcome with "found no face" and the job said "found no face (why)". Real
// GUI, headless, on a picture with no face in it.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "gui_script_run.h"
#include "test_support.h"

namespace candide::test {
namespace {

TEST(GuiJobOutcome, AnAutoFitThatFindsNoFaceSaysToPlaceTheMeshByHand) {
  const std::string dir = temp_dir("gui_job_outcome_no_face");
  // A grey picture with a soft gradient: an image a person might open, with no face in it.
  cv::Mat picture(288, 360, CV_8UC3);
  for (int y = 0; y < picture.rows; ++y)
    picture.row(y).setTo(cv::Scalar(90 + y / 8, 100 + y / 8, 110 + y / 8));
  ASSERT_TRUE(cv::imwrite(dir + "/wall.png", picture));
  write_text(dir + "/s.json", R"({"steps":[{"click":"Auto-fit"}, {"wait_job":true}, {"frames":2},
    {"expect_status":"No face found on frame 0"}, {"expect_status":"; place the mesh by dragging it."}]})");
  GuiRunOptions o;
  o.media = dir + "/wall.png";
  const CommandResult r = play_gui_script(dir + "/s.json", dir + "/out", o);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace candide::test
