// dlib's 68 face points of one picture, straight from dlib and OpenCV (no Candide code): an
// image file, or frame N of a video read by OpenCV from its start (0-based, N reads before it);
// the HOG frontal face detector on the picture as it is, the shape predictor in the largest
// face's box, one "x y" line a point in dlib's pixel coordinates (0-based). The truth the
// exported set's iBUG points are checked against by an outside reader
// (tests/export/menpo_reading.py).
//   candide_dlib_points PREDICTOR.dat IMAGE | VIDEO N
#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv.h>

#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::cerr << "usage: candide_dlib_points PREDICTOR.dat IMAGE | VIDEO N\n";
    return 2;
  }
  cv::Mat bgr;
  if (argc == 3) {
    bgr = cv::imread(argv[2], cv::IMREAD_COLOR);
  } else {
    cv::VideoCapture video(argv[2]);
    for (int k = 0, n = std::stoi(argv[3]); k <= n && video.read(bgr); ++k) {
    }
  }
  if (bgr.empty()) {
    std::cerr << "cannot read the picture " << argv[2] << "\n";
    return 1;
  }
  dlib::shape_predictor predictor;
  dlib::deserialize(argv[1]) >> predictor;
  const dlib::cv_image<dlib::bgr_pixel> image(bgr);
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  const std::vector<dlib::rectangle> faces = detector(image);
  if (faces.empty()) {
    std::cerr << "dlib finds no face in " << argv[1] << "\n";
    return 1;
  }
  const dlib::rectangle largest = *std::max_element(
      faces.begin(), faces.end(), [](const dlib::rectangle& a, const dlib::rectangle& b) { return a.area() < b.area(); });
  const dlib::full_object_detection shape = predictor(image, largest);
  for (unsigned k = 0; k < shape.num_parts(); ++k) std::cout << shape.part(k).x() << " " << shape.part(k).y() << "\n";
  return 0;
}
