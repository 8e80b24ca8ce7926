# candide_engine: everything but GL, so the math is testable alone.
file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS
  core/*.cpp fit/*.cpp project/*.cpp model/*.cpp geometry/*.cpp texture/*.cpp adapt/*.cpp track/*.cpp io/*.cpp synth/*.cpp util/*.cpp eval/*.cpp)
add_library(candide_engine STATIC ${ENGINE_SOURCES})
target_include_directories(candide_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(candide_engine PRIVATE ${CANDIDE_WARNINGS})
# Only the OpenCV modules we use; never highgui (it drags in Qt/GTK).
target_link_libraries(candide_engine PUBLIC
  Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio opencv_video
  opencv_objdetect opencv_calib3d opencv_features2d)
target_include_directories(candide_engine SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

add_subdirectory(render)
