# candide_codecs: the one library that links OpenCV's imgcodecs and videoio (io/codecs_table.h),
# a module the engine opens with dlopen on first use (io/codecs_module.h), so the ~105 libraries
# behind them stay out of every process that reads and writes no image (issue 26).
add_library(candide_codecs MODULE candide_codecs.cpp)
target_compile_options(candide_codecs PRIVATE ${CANDIDE_WARNINGS})
target_include_directories(candide_codecs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(candide_codecs SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(candide_codecs PRIVATE opencv_core opencv_imgcodecs opencv_videoio)
# Only the table's entry point is exported (the rest is OpenCV's business).
set_target_properties(candide_codecs PROPERTIES CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CANDIDE_CODECS_BUILD_DIR})
install(TARGETS candide_codecs LIBRARY DESTINATION ${CANDIDE_CODECS_INSTALL_DIR} COMPONENT engine)
