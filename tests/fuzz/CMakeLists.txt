# libFuzzer targets of the readers (configure with clang and -DCANDIDE_FUZZ=ON; the root
# CMakeLists adds the coverage and sanitizer flags to this tree). Each takes bytes to one
# reader; an InputError is the expected answer, anything else a finding. Build them with
#   cmake --build B --target fuzz_all
# and run them from their seed corpora with tests/fuzz/run_fuzzers.sh.
#
# The targets link the readers' own sources, compiled again with the instrumentation, not
# the whole engine: a fuzz build then compiles a dozen files instead of fifty. A reader that
# starts to use another engine file needs it added to this list (the link says which).
set(E ${CMAKE_SOURCE_DIR}/engine)
set(READER_SOURCES
  ${E}/io/wfm_reader.cpp ${E}/model/model.cpp ${E}/model/shape_basis.cpp ${E}/model/mesh_edges.cpp ${E}/util/text.cpp ${E}/core/frame_record.cpp ${E}/core/adapter_names.cpp
  ${E}/io/atomic_file.cpp ${E}/io/fit_json.cpp ${E}/io/frame_table.cpp ${E}/io/pts_file.cpp
  ${E}/io/project_file.cpp ${E}/io/project_fast_scan.cpp ${E}/io/ljson_file.cpp ${E}/io/output_guard.cpp)
if(EXISTS ${E}/io/project_writer.cpp)
  list(APPEND READER_SOURCES ${E}/io/project_writer.cpp)
endif()
add_library(candide_readers_fuzz STATIC ${READER_SOURCES})
target_include_directories(candide_readers_fuzz PUBLIC ${E})
target_link_libraries(candide_readers_fuzz PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)

set(FUZZ_TARGETS)
foreach(name wfm project pts csv ljson)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE candide_readers_fuzz)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND FUZZ_TARGETS fuzz_${name})
endforeach()
add_custom_target(fuzz_all DEPENDS ${FUZZ_TARGETS})
