# A project outside Candide Studio that uses its installed engine, as another lab's tool
# would: find_package(candide), the namespaced targets, headers spelled "candide/<room>/…".
# Configured and built by tests/package/run_package_test.cmake against a fresh install.
cmake_minimum_required(VERSION 3.25)
project(UsesCandide LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# WITH_RENDER=OFF is a project using the engine alone: it asks for no component, and the
# package test configures it with GLFW made unfindable, which it must not need.
option(WITH_RENDER "Use candide::render too" ON)
add_executable(uses_candide uses_candide.cpp)
if(WITH_RENDER)
  find_package(candide 0.1 REQUIRED COMPONENTS render)
  target_link_libraries(uses_candide PRIVATE candide::engine candide::render)
  target_compile_definitions(uses_candide PRIVATE USES_RENDER)
else()
  find_package(candide 0.1 REQUIRED)
  target_link_libraries(uses_candide PRIVATE candide::engine)
  if(TARGET candide::render)
    message(FATAL_ERROR "candide::render was defined for a project that did not ask for it.")
  endif()
endif()
