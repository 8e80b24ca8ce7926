# The real scene `candide bench` and the Google Benchmark programs (tests/bench) time on:
# tooling around the engine, not part of it.
add_library(candide_bench_scene STATIC bench/benchmark_scene.cpp)
target_include_directories(candide_bench_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(candide_bench_scene PRIVATE ${CANDIDE_WARNINGS})
target_link_libraries(candide_bench_scene PUBLIC candide_engine)

# The `candide` executable: one subcommand per file in cli/, the GUI in gui/.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS *.cpp cli/*.cpp gui/*.cpp)
add_executable(candide ${APP_SOURCES})
target_include_directories(candide PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(candide PRIVATE ${CANDIDE_WARNINGS})
target_compile_definitions(candide PRIVATE CANDIDE_ASSETS_DIR="${CANDIDE_ASSETS_DIR}"
                                           CANDIDE_VERSION="${PROJECT_VERSION}")
target_link_libraries(candide PRIVATE candide_engine candide_bench_scene)
if(TARGET candide_render)
  target_link_libraries(candide PRIVATE candide_render)
endif()
# The GUI: Dear ImGui (Debian's static library for the core and the GLFW backend); the OpenGL3
# backend is compiled from source with glad's loader (engine/README.md, "Rendering and GL"),
# warnings off.
target_link_libraries(candide PRIVATE PkgConfig::IMGUI)
target_include_directories(candide SYSTEM PRIVATE /usr/include/imgui/backends)
set_source_files_properties(gui/imgui_opengl3_backend.cpp PROPERTIES COMPILE_OPTIONS "-w")
# Put the binary at the top of the build tree, where the README and tests expect it.
set_target_properties(candide PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
