# A project outside Candide Studio that uses its installed engine, as another lab's tool
# would: find_package(candide), the namespaced targets, headers spelled "candide/<room>/…".
# Configured and built by tests/package/run_package_test.cmake against a fresh install.
cmake_minimum_required(VERSION 3.25)
project(UsesCandide LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(candide 0.1 REQUIRED)
add_executable(uses_candide uses_candide.cpp)
target_link_libraries(uses_candide PRIVATE candide::engine candide::render)
