# Unit and accuracy tests (GoogleTest under CTest). Tests read the real Candide model that
# set-up copies into assets/, and the sample media in assets/media/.
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS unit/*.cpp)
# Without the GUI, the files that test it are left out and the GUI cases of the others skip
# (test_support.h, CANDIDE_SKIP_WITHOUT_GUI); only test_support.cpp sees the setting, so the
# other objects are the same in both builds.
if(NOT CANDIDE_BUILD_GUI)
  list(FILTER UNIT_SOURCES EXCLUDE REGEX "/unit/gui_[^/]*_test\\.cpp$")
endif()
add_executable(candide_tests ${UNIT_SOURCES})
set_source_files_properties(unit/test_support.cpp PROPERTIES
  COMPILE_DEFINITIONS CANDIDE_WITH_GUI=$<BOOL:${CANDIDE_BUILD_GUI}>)
target_compile_options(candide_tests PRIVATE ${CANDIDE_WARNINGS})
target_compile_definitions(candide_tests PRIVATE
  CANDIDE_ASSETS_DIR="${CANDIDE_ASSETS_DIR}"
  CANDIDE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CANDIDE_BINARY="$<TARGET_FILE:candide>"
  CANDIDE_BUILD_DIR="${CMAKE_BINARY_DIR}"
  CANDIDE_CODECS_MODULE="$<TARGET_FILE:candide_codecs>"
  CANDIDE_CODECS_INSTALLED="${CMAKE_INSTALL_FULL_LIBDIR}/candide/$<TARGET_FILE_NAME:candide_codecs>"
  CANDIDE_TEST_HOMES="${CMAKE_CURRENT_BINARY_DIR}/home"
  CANDIDE_SHADERS_DIR="${CANDIDE_SHADERS_DIR}")
target_include_directories(candide_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(candide_tests PRIVATE candide_engine GTest::gtest GTest::gtest_main)
# The tests make and read their pictures and videos with OpenCV directly (the engine opens its
# codecs module only on use, engine/candide/io/codecs_module.h).
target_link_libraries(candide_tests PRIVATE opencv_imgcodecs opencv_videoio)
if(TARGET candide_render)
  target_link_libraries(candide_tests PRIVATE candide_render)
endif()
add_dependencies(candide_tests candide)
include(GoogleTest)
gtest_discover_tests(candide_tests
  PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1;GALLIUM_DRIVER=llvmpipe"
  DISCOVERY_TIMEOUT 60)

# Command-line checks that need the real binary (exit codes, ldd).
add_test(NAME cli.model_json COMMAND ${CMAKE_COMMAND}
  -DCANDIDE=$<TARGET_FILE:candide> -DMODEL=${CANDIDE_ASSETS_DIR}/candide3.wfm
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/model_json.cmake)
add_test(NAME cli.no_qt_no_gtk COMMAND ${CMAKE_COMMAND}
  -DCANDIDE=$<TARGET_FILE:candide> -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/ldd_check.cmake)

# A real one-node Slurm (munge, slurmctld, slurmd, no systemd) running the job array of
# assets/cluster/track_array.sbatch: array == local run, a cancelled task resumes
# (tests/cluster/slurm_array_test.sh). Skipped, with the reason, when not root or when Slurm
# cannot start. Not in the sanitizer build: it tests the orchestration between processes,
# and the resume code it runs is covered there by the TrackResume unit tests.
if(NOT CANDIDE_SANITIZE AND NOT CANDIDE_FUZZ)
  add_test(NAME cluster.slurm_array COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_array_test.sh
    $<TARGET_FILE:candide> ${CANDIDE_ASSETS_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cluster)
  set_tests_properties(cluster.slurm_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400 PROCESSORS 2
    ENVIRONMENT "LP_NUM_THREADS=1;GALLIUM_DRIVER=llvmpipe")
endif()

file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
# Benchmarks measure speed, which a sanitizer build does not have: not built there.
if(BENCH_SOURCES AND CANDIDE_BUILD_BENCHMARKS AND NOT CANDIDE_SANITIZE AND NOT CANDIDE_FUZZ)
  add_executable(candide_bench ${BENCH_SOURCES})
  target_compile_options(candide_bench PRIVATE ${CANDIDE_WARNINGS})
  target_link_libraries(candide_bench PRIVATE candide_engine candide_bench_scene benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(candide_bench PRIVATE CANDIDE_ASSETS_DIR="${CANDIDE_ASSETS_DIR}")
  target_include_directories(candide_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(TARGET candide_render)
    target_link_libraries(candide_bench PRIVATE candide_render)
  endif()
endif()

# The landmark start's error budget on synthetic sequences, stage by stage (a measuring tool,
# not a test: tests/bench/start_budget/start_error_budget.cpp says what it prints).
if(CANDIDE_BUILD_BENCHMARKS AND NOT CANDIDE_SANITIZE AND NOT CANDIDE_FUZZ)
  add_executable(candide_start_budget bench/start_budget/start_error_budget.cpp)
  target_compile_options(candide_start_budget PRIVATE ${CANDIDE_WARNINGS})
  target_link_libraries(candide_start_budget PRIVATE candide_engine opencv_imgcodecs)  # its own pictures
  target_compile_definitions(candide_start_budget PRIVATE CANDIDE_MODEL_FILE="${CANDIDE_ASSETS_DIR}/candide3.wfm")
  add_executable(candide_start_terms bench/start_terms/start_terms.cpp)
  target_compile_options(candide_start_terms PRIVATE ${CANDIDE_WARNINGS})
  target_link_libraries(candide_start_terms PRIVATE candide_engine opencv_imgcodecs)  # its own pictures
  target_compile_definitions(candide_start_terms PRIVATE CANDIDE_MODEL_FILE="${CANDIDE_ASSETS_DIR}/candide3.wfm")
  # dlib's own 68-point tracker over a video, the baseline of tests/bench/dlib_ratio.sh, built
  # from the libdlib the engine links (not the engine itself: dlib and OpenCV alone).
  add_executable(candide_dlib_tracker bench/dlib_tracker/dlib_tracker.cpp)
  target_compile_options(candide_dlib_tracker PRIVATE ${CANDIDE_WARNINGS})
  target_include_directories(candide_dlib_tracker SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(candide_dlib_tracker PRIVATE dlib::dlib opencv_core opencv_imgproc opencv_videoio)
endif()

# The installed engine used from an outside project (tests/package): install, find_package,
# build, run. Not in the sanitizer or fuzz trees, whose flags an outside project does not have.
if(NOT CANDIDE_SANITIZE AND NOT CANDIDE_FUZZ)
  add_test(NAME package.find_package COMMAND ${CMAKE_COMMAND}
    -DBUILD=${CMAKE_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/package -DMODEL=${CANDIDE_ASSETS_DIR}/candide3.wfm
    "-DGENERATOR=${CMAKE_GENERATOR}" "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_package_test.cmake)
  set_tests_properties(package.find_package PROPERTIES TIMEOUT 300)
endif()

# An exported training set read as menpo reads it, from outside: tests/export/menpo_reading.py
# reads the files as menpo's importers do (plain Python), and candide_dlib_points, dlib and
# OpenCV alone, gives dlib's points on franck.mp4's frame 0 (tests/export/menpo_reading_test.sh).
add_executable(candide_dlib_points export/dlib_points.cpp)
target_compile_options(candide_dlib_points PRIVATE ${CANDIDE_WARNINGS})
target_link_libraries(candide_dlib_points PRIVATE dlib::dlib opencv_core opencv_imgcodecs opencv_videoio)
target_include_directories(candide_dlib_points SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
add_test(NAME export.menpo_reading COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export/menpo_reading_test.sh
  $<TARGET_FILE:candide> $<TARGET_FILE:candide_dlib_points> ${CANDIDE_ASSETS_DIR}/media/franck.mp4
  /usr/share/dlib/shape_predictor_68_face_landmarks.dat ${CMAKE_CURRENT_BINARY_DIR}/export/menpo_reading)
set_tests_properties(export.menpo_reading PROPERTIES TIMEOUT 300 ENVIRONMENT "LP_NUM_THREADS=1;GALLIUM_DRIVER=llvmpipe")

if(CANDIDE_BUILD_GUI)
# Scripted GUI sessions (assets/gui/*.json) run headless on OSMesa are unit tests: GuiScript
# (unit/gui_scripts_test.cpp) and the others that play scripts through unit/gui_script_run.h.

# Quick key taps in a real GLFW window under Xvfb, sent by xdotool as a person's keyboard
# would (tests/gui/window_keys_test.sh). Not in the sanitizer tree: the headless GUI tests
# run the same StudioApp there, and X11's libraries would need their own leak suppressions.
if(NOT CANDIDE_SANITIZE AND NOT CANDIDE_FUZZ)
  add_test(NAME gui.window_keys COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/window_keys_test.sh
    $<TARGET_FILE:candide> ${CANDIDE_ASSETS_DIR}/media/franck.mp4 ${CMAKE_CURRENT_BINARY_DIR}/gui/window_keys)
  set_tests_properties(gui.window_keys PROPERTIES TIMEOUT 300
    ENVIRONMENT "LP_NUM_THREADS=1;GALLIUM_DRIVER=llvmpipe")
  # A person's uses of the window: a vertex drag, undo, K after a drag, a drag let go while
  # moving, and quitting with unsaved work (tests/gui/window_uses_test.sh).
  add_test(NAME gui.window_uses COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/window_uses_test.sh
    $<TARGET_FILE:candide> ${CANDIDE_ASSETS_DIR}/media/franck.mp4 ${CMAKE_CURRENT_BINARY_DIR}/gui/window_uses)
  set_tests_properties(gui.window_uses PROPERTIES TIMEOUT 300
    ENVIRONMENT "LP_NUM_THREADS=1;GALLIUM_DRIVER=llvmpipe")
  # The first save in a window asks, proposing a place beside the video (window_save_test.sh).
  add_test(NAME gui.window_save COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/window_save_test.sh
    $<TARGET_FILE:candide> ${CANDIDE_ASSETS_DIR}/media/franck.mp4 ${CMAKE_CURRENT_BINARY_DIR}/gui/window_save)
  set_tests_properties(gui.window_save PROPERTIES TIMEOUT 300
    ENVIRONMENT "LP_NUM_THREADS=1;GALLIUM_DRIVER=llvmpipe")
  # A job's end shows in a window nobody touches (window_job_end_test.sh: an export).
  add_test(NAME gui.window_job_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/window_job_end_test.sh
    $<TARGET_FILE:candide> ${CANDIDE_ASSETS_DIR}/media/franck.mp4 ${CMAKE_CURRENT_BINARY_DIR}/gui/window_job_end)
  set_tests_properties(gui.window_job_end PROPERTIES TIMEOUT 300
    ENVIRONMENT "LP_NUM_THREADS=1;GALLIUM_DRIVER=llvmpipe")
endif()
endif()

# Tests never touch the user's configuration (the GUI's recent files list once filled with
# their projects): each test has a home of its own, home/<test name> in the build tree (a GUI
# session makes its config folder itself). Each unit test sets its own as it starts
# (unit/test_home.cpp), so they also hold when candide_tests runs by hand.
get_property(candide_named_tests DIRECTORY PROPERTY TESTS)
foreach(t ${candide_named_tests})
  set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT_MODIFICATION
    "HOME=set:${CMAKE_CURRENT_BINARY_DIR}/home/${t}" "XDG_CONFIG_HOME=set:${CMAKE_CURRENT_BINARY_DIR}/home/${t}/config")
endforeach()

# libFuzzer targets of the readers (clang, -DCANDIDE_FUZZ=ON); see fuzz/CMakeLists.txt.
if(CANDIDE_FUZZ)
  add_subdirectory(fuzz)
endif()
