# Unit and accuracy tests (GoogleTest under CTest). Tests read the real Candide model that
# set-up copies into assets/, and the sample media in assets/media/.
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS unit/*.cpp)
add_executable(candide_tests ${UNIT_SOURCES})
target_compile_options(candide_tests PRIVATE ${CANDIDE_WARNINGS})
target_compile_definitions(candide_tests PRIVATE
  CANDIDE_ASSETS_DIR="${CANDIDE_ASSETS_DIR}"
  CANDIDE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CANDIDE_BINARY="$<TARGET_FILE:candide>"
  CANDIDE_BUILD_DIR="${CMAKE_BINARY_DIR}"
  CANDIDE_SHADERS_DIR="${CANDIDE_SHADERS_DIR}")
target_include_directories(candide_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(candide_tests PRIVATE candide_engine GTest::gtest GTest::gtest_main)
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
  target_link_libraries(candide_start_budget PRIVATE candide_engine)
  target_compile_definitions(candide_start_budget PRIVATE CANDIDE_MODEL_FILE="${CANDIDE_ASSETS_DIR}/candide3.wfm")
  # dlib's own 68-point tracker over a video, the baseline of tests/bench/dlib_ratio.sh, built
  # from the libdlib the engine links (not the engine itself: dlib and OpenCV alone).
  add_executable(candide_dlib_tracker bench/dlib_tracker/dlib_tracker.cpp)
  target_compile_options(candide_dlib_tracker PRIVATE ${CANDIDE_WARNINGS})
  target_include_directories(candide_dlib_tracker SYSTEM PRIVATE ${DLIB_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(candide_dlib_tracker PRIVATE ${DLIB_LIBRARY} ${DLIB_LAPACK_LIBRARY} ${DLIB_BLAS_LIBRARY}
    opencv_core opencv_imgproc opencv_videoio)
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

# Scripted GUI sessions, run headless on OSMesa; each checks the saved project or compares a
# screenshot with its golden (tests/gui/run_gui_script.cmake).
foreach(s autofit drag_vertex propagate50 undo_redo cancel adapt_frame rotate_scale shape_units shape_drag
    recent_files scrub propagate_key landmark_import follow_stop review_queue)
  add_test(NAME gui.${s} COMMAND ${CMAKE_COMMAND} -DCANDIDE=$<TARGET_FILE:candide>
    -DSCRIPT=${CANDIDE_ASSETS_DIR}/gui/${s}.json -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gui/${s}
    -DMEDIA=${CANDIDE_ASSETS_DIR}/media/franck.mp4 -DCHECK=${s}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/gui/run_gui_script.cmake)
endforeach()
# The layout at the smallest size it is made for (800×500): the toolbar's Save and frame field
# are reachable.
add_test(NAME gui.layout_small COMMAND ${CMAKE_COMMAND} -DCANDIDE=$<TARGET_FILE:candide>
  -DSCRIPT=${CANDIDE_ASSETS_DIR}/gui/layout_small.json -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gui/layout_small
  -DMEDIA=${CANDIDE_ASSETS_DIR}/media/franck.mp4 -DCHECK=layout_small -DSIZE=800x500
  -P ${CMAKE_CURRENT_SOURCE_DIR}/gui/run_gui_script.cmake)
# A long status sentence at 800×500 is not drawn over by the status bar's figures.
add_test(NAME gui.status_room COMMAND ${CMAKE_COMMAND} -DCANDIDE=$<TARGET_FILE:candide>
  -DSCRIPT=${CANDIDE_ASSETS_DIR}/gui/status_room.json -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gui/status_room
  -DMEDIA=${CANDIDE_ASSETS_DIR}/media/franck.mp4 -DCHECK=status_room -DSIZE=800x500
  -P ${CMAKE_CURRENT_SOURCE_DIR}/gui/run_gui_script.cmake)
add_test(NAME gui.help_overlay COMMAND ${CMAKE_COMMAND} -DCANDIDE=$<TARGET_FILE:candide>
  -DSCRIPT=${CANDIDE_ASSETS_DIR}/gui/help_overlay.json -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gui/help
  -DMEDIA=${CANDIDE_ASSETS_DIR}/media/franck.mp4 -DCHECK=golden
  -DGOLDEN=${CANDIDE_ASSETS_DIR}/golden/gui_help_overlay.png
  -P ${CMAKE_CURRENT_SOURCE_DIR}/gui/run_gui_script.cmake)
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
endif()
set_tests_properties(gui.autofit gui.drag_vertex gui.propagate50 gui.undo_redo gui.cancel gui.adapt_frame
  gui.help_overlay gui.status_room
  PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1;GALLIUM_DRIVER=llvmpipe")

# libFuzzer targets of the readers (clang, -DCANDIDE_FUZZ=ON); see fuzz/CMakeLists.txt.
if(CANDIDE_FUZZ)
  add_subdirectory(fuzz)
endif()
