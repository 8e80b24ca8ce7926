# candide_engine: everything but GL, so the math is testable alone.
file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS
  batch/*.cpp core/*.cpp fit/*.cpp project/*.cpp model/*.cpp geometry/*.cpp texture/*.cpp adapt/*.cpp track/*.cpp io/*.cpp synth/*.cpp util/*.cpp eval/*.cpp)
add_library(candide_engine STATIC ${ENGINE_SOURCES})
target_include_directories(candide_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(candide_engine PRIVATE ${CANDIDE_WARNINGS})
# Only the OpenCV modules we use; never highgui (it drags in Qt/GTK).
target_link_libraries(candide_engine PUBLIC
  Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio opencv_video
  opencv_objdetect opencv_calib3d opencv_features2d)
target_include_directories(candide_engine SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# dlib's 68-point landmark detector (Debian libdlib-dev). libdlib, plus LAPACK and BLAS,
# which Debian's dlib/config.h makes its inline matrix code call from our objects; the
# SQLite and image libraries its pkg-config file also lists are only libdlib's own and reach
# the executable through it. None of them is libGL (tests/cli/ldd_check).
find_library(DLIB_LIBRARY NAMES dlib REQUIRED)
find_library(DLIB_LAPACK_LIBRARY NAMES lapack REQUIRED)
find_library(DLIB_BLAS_LIBRARY NAMES blas REQUIRED)
find_path(DLIB_INCLUDE_DIR dlib/image_processing/shape_predictor.h REQUIRED)
target_link_libraries(candide_engine PUBLIC ${DLIB_LIBRARY} ${DLIB_LAPACK_LIBRARY} ${DLIB_BLAS_LIBRARY})
target_include_directories(candide_engine SYSTEM PRIVATE ${DLIB_INCLUDE_DIR})

add_subdirectory(render)
