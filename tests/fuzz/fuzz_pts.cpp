// libFuzzer target: bytes → the .pts reader (engine/candide/io/pts_file). The reader takes a path,
// so each input goes through one temporary file (in the fuzzer's own folder, rewritten per
// input). An InputError is the reader's answer to bad bytes; anything else (a crash, another
// exception, a sanitizer report, a hang) is a finding. Points that read must be finite.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "candide/io/pts_file.h"
#include "candide/util/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "fuzz_pts_input." + std::to_string(::getpid()) + ".pts";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const Eigen::Matrix2Xd points = candide::read_pts(path);
    if (!points.allFinite()) {
      std::fprintf(stderr, "a .pts read with a point that is not finite\n");
      std::abort();
    }
  } catch (const candide::InputError&) {
  }
  return 0;
}
