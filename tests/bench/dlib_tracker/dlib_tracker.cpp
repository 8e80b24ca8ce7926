// The baseline `candide track` is measured against (issue 26): dlib's 68-point tracker as a
// person would run it over a video instead of ours — every frame decoded (OpenCV, as our
// frame source decodes it), made grey, searched by dlib's frontal HOG face detector on the
// whole frame, and the largest face's 68 points placed by the shape predictor. Built from
// the same libdlib and the same model file the landmark detector uses, so the two compare.
//
//   build/tests/candide_dlib_tracker VIDEO [PREDICTOR.dat]
//
// Prints the frames read, the frames with a face, and the mean of the points (so the work is
// used, and a changed baseline shows). The whole process's CPU time is what tests/bench/
// dlib_ratio.sh measures, as it measures ours.
#include <cstdio>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/image_processing/shape_predictor.h>
#include <dlib/opencv/cv_image.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: candide_dlib_tracker VIDEO [PREDICTOR.dat]\n");
    return 2;
  }
  cv::setNumThreads(1);
  const std::string model = argc == 3 ? argv[2] : "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  dlib::shape_predictor predictor;
  try {
    dlib::deserialize(model) >> predictor;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "candide_dlib_tracker: cannot read the shape predictor '%s': %s\n", model.c_str(), e.what());
    return 1;
  }
  cv::VideoCapture video(argv[1]);
  if (!video.isOpened()) {
    std::fprintf(stderr, "candide_dlib_tracker: cannot open the video '%s'.\n", argv[1]);
    return 1;
  }
  long frames = 0, faces = 0;
  double sum_x = 0, sum_y = 0;
  cv::Mat bgr, grey;
  while (video.read(bgr)) {
    ++frames;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    dlib::cv_image<unsigned char> image(grey);
    const std::vector<dlib::rectangle> found = detector(image);
    if (found.empty()) continue;
    dlib::rectangle best = found.front();
    for (const dlib::rectangle& r : found)
      if (r.area() > best.area()) best = r;
    const dlib::full_object_detection shape = predictor(image, best);
    ++faces;
    for (unsigned k = 0; k < shape.num_parts(); ++k) {
      sum_x += shape.part(k).x();
      sum_y += shape.part(k).y();
    }
  }
  const double points = faces > 0 ? 68.0 * faces : 1.0;
  std::printf("frames %ld, faces %ld, mean point (%.2f, %.2f)\n", frames, faces, sum_x / points, sum_y / points);
  return 0;
}
