cmake_minimum_required(VERSION 3.25)
project(CandideStudio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CANDIDE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
if(CANDIDE_SANITIZE)
  # -fno-sanitize-recover: a UBSan finding stops the program, so the test that hit it fails
  # (by default UBSan prints and carries on, and the test would pass).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
# libFuzzer targets for the readers (tests/fuzz): clang only. Everything is compiled with
# the fuzzer's coverage instrumentation and ASan+UBSan; only the fuzz_* targets are meant to
# be built in such a tree (cmake --build B --target fuzz_all).
option(CANDIDE_FUZZ "Build the libFuzzer targets of the readers (clang)" OFF)
if(CANDIDE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CANDIDE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++.")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings apply to our code only (targets below), not to generated glad or imgui backends.
set(CANDIDE_WARNINGS -Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND CANDIDE_WARNINGS -Wshadow=local)  # GCC's spelling; clang has no "=local" form
endif()
# CI builds with it on (.ci/setup), so a warning in our code fails the run rather than scroll
# past; off by default, so a newer compiler's new warning does not stop a user's build.
option(CANDIDE_WERROR "Treat warnings in Candide Studio's own code as errors" OFF)
if(CANDIDE_WERROR)
  list(APPEND CANDIDE_WARNINGS -Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio video objdetect calib3d features2d)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 QUIET)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)
# dlib's 68-point landmark detector (Debian libdlib-dev), by dlib's own CMake package (dlib::dlib).
find_package(dlib 19 REQUIRED)

# What to build besides the engine, the renderer and the command line. Without the GUI the
# tests that drive it (scripted sessions, the no-loss tests) are left out, the rest build.
option(CANDIDE_BUILD_GUI "Build the annotation GUI (Dear ImGui on GLFW) into candide" ON)
option(CANDIDE_BUILD_TESTS "Build the tests (GoogleTest, CTest)" ON)
option(CANDIDE_BUILD_BENCHMARKS "Build the Google Benchmark programs of tests/bench" ON)
if(CANDIDE_BUILD_GUI)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  # The GLFW input backend's header sits in a backends/ folder beside imgui.h (Debian's
  # libimgui-dev): found from pkg-config's include folder, not spelled as a path.
  find_path(IMGUI_BACKENDS_DIR imgui_impl_glfw.h PATHS ${IMGUI_INCLUDE_DIRS} PATH_SUFFIXES backends
            NO_DEFAULT_PATH REQUIRED)
endif()
if(CANDIDE_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(CANDIDE_BUILD_TESTS AND CANDIDE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Where the model and the sample media are fetched by set-up (git-ignored).
set(CANDIDE_ASSETS_DIR "${CMAKE_SOURCE_DIR}/assets")
set(CANDIDE_SHADERS_DIR "${CMAKE_SOURCE_DIR}/shaders")

include(GNUInstallDirs)
# The codecs module's folder (engine/codecs/), installed and in the build tree alike.
set(CANDIDE_CODECS_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/candide)
add_subdirectory(engine)
add_subdirectory(app)

# The CMake package of the installed engine (engine/CMakeLists.txt installs its parts), and the
# same targets from this build tree for a project that points candide_DIR here.
include(CMakePackageConfigHelpers)
# Two export sets, so that a project using the engine alone is never asked for GLFW: the
# engine's (candide::engine) and the renderer's (candide::render, COMPONENTS render).
set(CANDIDE_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/candide)
foreach(part Engine Render)
  install(EXPORT candide${part}Targets NAMESPACE candide:: DESTINATION ${CANDIDE_PACKAGE_DIR} COMPONENT engine)
  export(EXPORT candide${part}Targets NAMESPACE candide:: FILE ${CMAKE_BINARY_DIR}/candide${part}Targets.cmake)
endforeach()
configure_package_config_file(engine/candideConfig.cmake.in ${CMAKE_BINARY_DIR}/candideConfig.cmake
  INSTALL_DESTINATION ${CANDIDE_PACKAGE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/candideConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/candideConfig.cmake ${CMAKE_BINARY_DIR}/candideConfigVersion.cmake
  DESTINATION ${CANDIDE_PACKAGE_DIR} COMPONENT engine)

if(CANDIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
