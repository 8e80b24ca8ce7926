// libFuzzer target: bytes → the per-frame CSV reader (engine/candide/io/frame_table), in memory. An
// InputError is the reader's answer to bad bytes; anything else (a crash, another exception,
// a sanitizer report, a hang) is a finding. What reads must be what the writer promises:
// finite numbers, rows in increasing frame order, one landmark count.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "candide/io/frame_table.h"
#include "candide/util/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  candide::FrameTable table;
  try {
    table = candide::parse_frame_table(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
  } catch (const candide::InputError&) {
    return 0;
  }
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const auto& r = table.rows[i];
    const bool ordered = i == 0 || table.rows[i - 1].frame < r.frame;
    const bool finite = i < table.vertices.size() && r.b.allFinite() && table.vertices[i].allFinite() &&
                        std::isfinite(r.ms) && !std::isinf(r.error);
    if (!ordered || !finite) {
      std::fprintf(stderr, "row %zu (frame %d) read but breaks the table's promises\n", i, r.frame);
      std::abort();
    }
  }
  return 0;
}
