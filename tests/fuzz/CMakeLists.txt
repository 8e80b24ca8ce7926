# libFuzzer targets of the readers (configure with clang and -DCANDIDE_FUZZ=ON; the root
# CMakeLists adds the coverage and sanitizer flags to this tree). Each takes bytes to one
# reader; an InputError is the expected answer, anything else a finding. Build them with
#   cmake --build B --target fuzz_all
# and run them from their seed corpora with tests/fuzz/run_fuzzers.sh.
#
# The targets link the engine library itself, compiled in this tree with the instrumentation:
# a list of the readers' own sources kept by hand here drifted from the engine once.
set(FUZZ_TARGETS)
foreach(name wfm project pts csv ljson)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE candide_engine)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND FUZZ_TARGETS fuzz_${name})
endforeach()
add_custom_target(fuzz_all DEPENDS ${FUZZ_TARGETS})
