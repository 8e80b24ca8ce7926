# The package test (ctest -R package.find_package): installs this build's engine component
# into a fresh prefix, checks the installed headers, then configures, builds and runs the
# outside project in this folder against that prefix alone.
#   -DBUILD=<our build tree> -DSOURCE=<tests/package> -DOUT=<scratch> -DMODEL=<candide3.wfm>
#   -DGENERATOR=<generator> [-DLAUNCHER=<compiler launcher>]
file(REMOVE_RECURSE "${OUT}")
set(prefix "${OUT}/prefix")

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run("Installing the engine component" ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}" --component engine)

# Every quoted include in an installed header must resolve inside include/: spelled
# "candide/…" (or glad's own), never a room name bare, which only the source tree answers to.
file(GLOB_RECURSE headers "${prefix}/include/candide/*.h")
list(LENGTH headers count)
if(count LESS 50)
  message(FATAL_ERROR "Only ${count} headers were installed under ${prefix}/include/candide.")
endif()
if(EXISTS "${prefix}/include/candide/render/asan_default_options.h")
  message(FATAL_ERROR "The executables' own sanitizer setting (render/asan_default_options.h) was installed as an interface.")
endif()
foreach(h ${headers})
  file(STRINGS "${h}" includes REGEX "^#include \"")
  foreach(line ${includes})
    string(REGEX MATCH "\"([^\"]+)\"" _ "${line}")
    if(NOT EXISTS "${prefix}/include/${CMAKE_MATCH_1}" AND NOT EXISTS "${prefix}/include/candide/third_party/${CMAKE_MATCH_1}")
      message(FATAL_ERROR "${h} includes \"${CMAKE_MATCH_1}\", which is not in the installed include folder.")
    endif()
  endforeach()
endforeach()
if(NOT EXISTS "${prefix}/lib/cmake/candide/candideConfig.cmake" AND NOT EXISTS "${prefix}/lib64/cmake/candide/candideConfig.cmake")
  file(GLOB_RECURSE configs "${prefix}/*candideConfig.cmake")
  if(NOT configs)
    message(FATAL_ERROR "No candideConfig.cmake was installed under ${prefix}.")
  endif()
endif()

# The installed package names its dependencies by their own CMake packages (find_dependency),
# never by this machine's library files: a path such as /usr/lib/…/libdlib.so in the exported
# targets would break on any other machine.
file(GLOB target_files "${prefix}/lib*/cmake/candide/candide*Targets*.cmake")
foreach(f ${target_files})
  file(STRINGS "${f}" absolute REGEX "INTERFACE_LINK_LIBRARIES.*\"[^\"]*/lib[A-Za-z0-9_+-]*\\.(so|a)")
  if(absolute)
    message(FATAL_ERROR "${f} links libraries by absolute path:\n${absolute}")
  endif()
endforeach()

set(launcher)
if(LAUNCHER)
  set(launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif()
# First a project that uses the engine alone, with GLFW made unfindable: the engine must not
# ask for it. Then the project that uses the renderer too; its output is checked below.
run("Configuring the engine-only outside project" ${CMAKE_COMMAND} -S "${SOURCE}" -B "${OUT}/engine-only"
    -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_PREFIX_PATH=${prefix}" -DWITH_RENDER=OFF
    -DCMAKE_DISABLE_FIND_PACKAGE_glfw3=ON ${launcher})
run("Building the engine-only outside project" ${CMAKE_COMMAND} --build "${OUT}/engine-only")
run("Running the engine-only outside program" "${OUT}/engine-only/uses_candide" "${MODEL}")
if(NOT run_output MATCHES "vertices 113\n")
  message(FATAL_ERROR "The engine-only outside program did not read Candide-3's 113 vertices:\n${run_output}")
endif()
run("Configuring the outside project" ${CMAKE_COMMAND} -S "${SOURCE}" -B "${OUT}/build" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_PREFIX_PATH=${prefix}" ${launcher})
run("Building the outside project" ${CMAKE_COMMAND} --build "${OUT}/build")
run("Running the outside program" "${OUT}/build/uses_candide" "${MODEL}")

# Its output against arithmetic done here: with no rotation, u = tx + s·x and v = ty − s·y.
if(NOT run_output MATCHES "vertices 113\n")
  message(FATAL_ERROR "The outside program did not read Candide-3's 113 vertices:\n${run_output}")
endif()
string(REGEX MATCH "projected ([-0-9.]+) ([-0-9.]+)\nfrom ([-0-9.]+) ([-0-9.]+)" _ "${run_output}")
foreach(v 1 2 3 4)
  string(REPLACE "." "" micro_${v} "${CMAKE_MATCH_${v}}")
endforeach()
# Values are printed with six decimals, so dropping the point gives millionths.
math(EXPR u_expected "100000000 + 10 * ${micro_3}")
math(EXPR v_expected "50000000 - 10 * ${micro_4}")
math(EXPR du "${micro_1} - ${u_expected}")
math(EXPR dv "${micro_2} - ${v_expected}")
if(du GREATER 20 OR du LESS -20 OR dv GREATER 20 OR dv LESS -20)
  message(FATAL_ERROR "The side vertex projected to (${CMAKE_MATCH_1}, ${CMAKE_MATCH_2}), not 100 + 10x, 50 − 10y "
                      "of its model coordinates (${CMAKE_MATCH_3}, ${CMAKE_MATCH_4}).")
endif()
if(NOT run_output MATCHES "shader embedded")
  message(FATAL_ERROR "The installed renderer has no embedded shaders:\n${run_output}")
endif()
message(STATUS "The installed engine builds and runs in an outside project:\n${run_output}")
