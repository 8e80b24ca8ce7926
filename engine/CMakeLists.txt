# candide_engine: everything but GL, so the math is testable alone.
# Every room of engine/candide/ but render/ (the GL side, its own library below). The include
# root is engine/, so code inside and outside the project writes "candide/<room>/<file>.h",
# the same spelling an installed copy (include/candide/...) answers to.
set(CANDIDE_ENGINE_ROOMS adapt batch core eval export fit geometry io model project synth texture track util)
set(CANDIDE_ENGINE_SOURCE_GLOBS)
foreach(room ${CANDIDE_ENGINE_ROOMS})
  list(APPEND CANDIDE_ENGINE_SOURCE_GLOBS candide/${room}/*.cpp)
endforeach()
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CANDIDE_ENGINE_SOURCE_GLOBS})
add_library(candide_engine STATIC ${ENGINE_SOURCES})
add_library(candide::engine ALIAS candide_engine)
set_target_properties(candide_engine PROPERTIES EXPORT_NAME engine)
target_include_directories(candide_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(candide_engine PRIVATE ${CANDIDE_WARNINGS})
# Only the OpenCV modules we use; never highgui (it drags in Qt/GTK).
target_link_libraries(candide_engine PUBLIC
  Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  opencv_core opencv_imgproc opencv_video opencv_objdetect opencv_calib3d opencv_features2d)
# (OpenCV's imported targets carry their include folder; this makes it a system one here, so
# its headers' warnings stay out of ours.)
target_include_directories(candide_engine SYSTEM PUBLIC $<BUILD_INTERFACE:${OpenCV_INCLUDE_DIRS}>)
# dlib's 68-point landmark detector (dlib::dlib, found by the root CMakeLists):
# its target carries LAPACK and BLAS, which Debian's dlib/config.h makes its inline matrix code
# call from our objects. Private: no header of ours includes dlib; an installed engine asks for
# dlib by find_dependency (candideConfig.cmake), not by this machine's library paths.
target_link_libraries(candide_engine PRIVATE dlib::dlib)
# Videos are decoded by FFmpeg directly (track/frame_source_decoder.h). Plain names (Debian's libavformat-dev and friends, which
# OpenCV's own packages pull in), so an installed engine asks for nothing more than -l.
target_link_libraries(candide_engine PRIVATE avformat avcodec avutil swscale)
# dlib's frontal HOG face detector, decompressed from dlib's header once at build time
# (engine/tools/face_detector_source.cpp) rather than in every process (0.45 s of CPU each).
add_executable(candide_face_detector_source tools/face_detector_source.cpp)
target_link_libraries(candide_face_detector_source PRIVATE dlib::dlib)
set(CANDIDE_HOG_DATA ${CMAKE_CURRENT_BINARY_DIR}/generated/hog_face_detector_data.cpp)
add_custom_command(OUTPUT ${CANDIDE_HOG_DATA}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:candide_face_detector_source> ${CANDIDE_HOG_DATA}
  DEPENDS candide_face_detector_source
  COMMENT "Decompressing dlib's frontal face detector")
target_sources(candide_engine PRIVATE ${CANDIDE_HOG_DATA})

# OpenCV's imgcodecs and videoio are linked by the codecs module only (codecs/), which the engine
# opens on first use (io/codecs_module.h), looking relative to the executable: the build tree
# keeps the install's layout, <build>/<libdir>/candide beside <build>/candide (the top) and
# <build>/tests/* (one folder down, as <prefix>/bin is).
set(CANDIDE_CODECS_BUILD_DIR ${CMAKE_BINARY_DIR}/${CANDIDE_CODECS_INSTALL_DIR})
file(RELATIVE_PATH codecs_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/candide)
set(codecs_dirs ${codecs_from_bin} ${CANDIDE_CODECS_INSTALL_DIR} ../${CANDIDE_CODECS_INSTALL_DIR})
list(REMOVE_DUPLICATES codecs_dirs)
string(REPLACE ";" ":" codecs_dirs "${codecs_dirs}")
add_subdirectory(codecs)
add_dependencies(candide_engine candide_codecs)
set_source_files_properties(candide/io/codecs_module.cpp PROPERTIES COMPILE_DEFINITIONS
  "CANDIDE_CODECS_FILE=\"$<TARGET_FILE_NAME:candide_codecs>\";CANDIDE_CODECS_RELATIVE_DIRS=\"${codecs_dirs}\";CANDIDE_CODECS_INSTALLED_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}/candide\"")
target_link_libraries(candide_engine PRIVATE ${CMAKE_DL_LIBS})

add_subdirectory(candide/render)

# Installed for other projects (component "engine"): the libraries, every header under
# include/candide/<room>/, and the CMake package the root CMakeLists writes (find_package(candide)
# → candide::engine, candide::render). tests/package builds an outside project against it.
install(TARGETS candide_engine EXPORT candideEngineTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT engine)
# (render/asan_default_options.h is our executables' own sanitizer setting, not an interface.)
install(DIRECTORY candide/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/candide COMPONENT engine
  FILES_MATCHING PATTERN "*.h" PATTERN "asan_default_options.h" EXCLUDE)
