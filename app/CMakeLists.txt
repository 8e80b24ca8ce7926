# The `candide` executable: one subcommand per file in cli/, the GUI in gui/.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS *.cpp cli/*.cpp)
add_executable(candide ${APP_SOURCES})
target_include_directories(candide PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(candide PRIVATE ${CANDIDE_WARNINGS})
target_compile_definitions(candide PRIVATE CANDIDE_ASSETS_DIR="${CANDIDE_ASSETS_DIR}"
                                           CANDIDE_VERSION="${PROJECT_VERSION}")
target_link_libraries(candide PRIVATE candide_engine)
if(TARGET candide_render)
  target_link_libraries(candide PRIVATE candide_render)
endif()
# Put the binary at the top of the build tree, where the README and tests expect it.
set_target_properties(candide PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
