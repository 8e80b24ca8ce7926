# candide_render: the GL side. GL is loaded through glad only (generated here from Debian's
# python3-glad); libGL/libOpenGL are never linked, and libOSMesa is opened with dlopen when headless
# mode starts, so a window never sees OSMesa's gl* symbols (engine/README.md, "Rendering and GL").
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(GLAD_OUT "${CMAKE_CURRENT_BINARY_DIR}/glad")
add_custom_command(
  OUTPUT "${GLAD_OUT}/src/gl.c" "${GLAD_OUT}/include/glad/gl.h"
  COMMAND ${GLAD_EXECUTABLE} --api gl:core=3.3 --extensions "" --out-path "${GLAD_OUT}"
          --quiet --reproducible c
  COMMENT "Generating the GL 3.3 core loader with glad"
  VERBATIM)
add_library(candide_glad STATIC "${GLAD_OUT}/src/gl.c")
# Installed beside our headers (render's headers include <glad/gl.h>), out of the way of a
# system glad.
target_include_directories(candide_glad SYSTEM PUBLIC
  $<BUILD_INTERFACE:${GLAD_OUT}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/candide/third_party>)
set_target_properties(candide_glad PROPERTIES EXPORT_NAME glad)
set_target_properties(candide_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The shaders are read from shaders/ at run time (so edits need no rebuild) and also embedded
# into the library, so a binary moved away from the source tree still draws.
file(GLOB SHADER_FILES CONFIGURE_DEPENDS ${CANDIDE_SHADERS_DIR}/*.vert ${CANDIDE_SHADERS_DIR}/*.frag)
set(EMBEDDED_SHADERS "${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp")
add_custom_command(
  OUTPUT "${EMBEDDED_SHADERS}"
  COMMAND ${CMAKE_COMMAND} -DSHADERS_DIR=${CANDIDE_SHADERS_DIR} -DOUT=${EMBEDDED_SHADERS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders/ into the renderer"
  VERBATIM)

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS *.cpp)
if(RENDER_SOURCES)
  add_library(candide_render STATIC ${RENDER_SOURCES} "${EMBEDDED_SHADERS}")
  add_library(candide::render ALIAS candide_render)
  set_target_properties(candide_render PROPERTIES EXPORT_NAME render)
  target_compile_options(candide_render PRIVATE ${CANDIDE_WARNINGS})
  # The source tree's shaders/ is this build's business only (shader_source.h): private, so no
# user of the library compiles with a path into our checkout.
  target_compile_definitions(candide_render PRIVATE CANDIDE_SHADERS_DIR="${CANDIDE_SHADERS_DIR}")
  target_include_directories(candide_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_link_libraries(candide_render PUBLIC candide_engine candide_glad glfw ${CMAKE_DL_LIBS})
endif()

if(TARGET candide_render)
  install(TARGETS candide_render candide_glad EXPORT candideRenderTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT engine)
  install(DIRECTORY "${GLAD_OUT}/include/" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/candide/third_party
    COMPONENT engine)
endif()
