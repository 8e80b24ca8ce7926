# The real scene `candide bench` and the Google Benchmark programs (tests/bench) time on:
# tooling around the engine, not part of it.
add_library(candide_bench_scene STATIC bench/benchmark_scene.cpp)
target_include_directories(candide_bench_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(candide_bench_scene PRIVATE ${CANDIDE_WARNINGS})
target_link_libraries(candide_bench_scene PUBLIC candide_engine)

# The `candide` executable: one subcommand per file in cli/, the GUI in gui/.
# Without the GUI (CANDIDE_BUILD_GUI=OFF) cli/gui_command_absent.cpp stands in for
# cli/gui_command.cpp and says so when `candide gui` is run.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS *.cpp cli/*.cpp)
if(CANDIDE_BUILD_GUI)
  file(GLOB GUI_SOURCES CONFIGURE_DEPENDS gui/*.cpp)
  list(APPEND APP_SOURCES ${GUI_SOURCES})
  list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/gui_command_absent.cpp)
else()
  list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/gui_command.cpp)
endif()
add_executable(candide ${APP_SOURCES})
target_include_directories(candide PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(candide PRIVATE ${CANDIDE_WARNINGS})
target_compile_definitions(candide PRIVATE CANDIDE_ASSETS_DIR="${CANDIDE_ASSETS_DIR}"
                                           CANDIDE_VERSION="${PROJECT_VERSION}")
target_link_libraries(candide PRIVATE candide_engine candide_bench_scene)
if(TARGET candide_render)
  target_link_libraries(candide PRIVATE candide_render)
endif()
# The GUI: Dear ImGui, Debian's static library for the core and its GLFW input backend; the
# drawing is our own GL 3.3 renderer (gui/imgui_gl_renderer.h) through glad's loader.
if(CANDIDE_BUILD_GUI)
  target_link_libraries(candide PRIVATE PkgConfig::IMGUI)
  target_include_directories(candide SYSTEM PRIVATE ${IMGUI_BACKENDS_DIR})
endif()
# `cmake --install` (component "app") puts the command line in bin/.
install(TARGETS candide RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT app)
# …with the codecs module it opens to read and write images (engine/codecs/), where it looks.
install(TARGETS candide_codecs LIBRARY DESTINATION ${CANDIDE_CODECS_INSTALL_DIR} COMPONENT app)
# Put the binary at the top of the build tree, where the README and tests expect it.
set_target_properties(candide PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
