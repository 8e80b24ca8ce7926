#include "candide/util/serial_library_loops.h"

#include <opencv2/core/utility.hpp>

namespace candide {

// 1: OpenCV 4's documented "run all functions sequentially".
void run_library_loops_serially() { cv::setNumThreads(1); }

}  // namespace candide
