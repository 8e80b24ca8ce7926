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
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings apply to our code only (targets below), not to generated glad or imgui backends.
set(CANDIDE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio video objdetect calib3d features2d)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 QUIET)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

# Where the model and the sample media are fetched by set-up (git-ignored).
set(CANDIDE_ASSETS_DIR "${CMAKE_SOURCE_DIR}/assets")
set(CANDIDE_SHADERS_DIR "${CMAKE_SOURCE_DIR}/shaders")

add_subdirectory(engine)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
