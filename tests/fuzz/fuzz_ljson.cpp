// libFuzzer target: bytes → the LJSON reader (engine/candide/io/ljson_file), in memory. An
// InputError is the reader's answer to bad bytes; anything else (a crash, another exception,
// a sanitizer report, a hang) is a finding. What reads must write back and read again.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "candide/io/ljson_file.h"
#include "candide/util/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  candide::LjsonLandmarks read;
  try {
    read = candide::ljson_from_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz.ljson");
  } catch (const candide::InputError&) {
    return 0;
  }
  try {
    const auto again = candide::ljson_from_text(candide::ljson_to_text(read), "saved.ljson");
    if (again.points != read.points || again.connectivity != read.connectivity) std::abort();
  } catch (const candide::InputError& e) {
    std::fprintf(stderr, "LJSON that reads does not write and read back: %s\n", e.what());
    std::abort();
  }
  return 0;
}
