// libFuzzer target: bytes → the project reader (engine/candide/io/project_file), in memory, which
// also reads every frame's fit (engine/candide/io/fit_json). An InputError is the reader's answer to
// bad bytes; anything else (a crash, another exception, a sanitizer report, a hang) is a
// finding. A project that loads must also save, and the saved text must load to the same
// project: the GUI saves what it opened, and a file it cannot reopen loses the user's work.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "candide/io/project_file.h"
#include "candide/util/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  candide::Project project;
  try {
    project = candide::project_from_json_text(text, "fuzz.json");
  } catch (const candide::InputError&) {
    return 0;
  }
  std::string saved, again;
  try {
    saved = candide::project_to_json_text(project);
    again = candide::project_to_json_text(candide::project_from_json_text(saved, "saved.json"));
  } catch (const candide::InputError& e) {
    std::fprintf(stderr, "a project that loads does not save and reload: %s\n", e.what());
    std::abort();
  }
  if (again != saved) {
    std::fprintf(stderr, "saving, loading and saving again changed the project:\n%s\n---\n%s\n", saved.c_str(),
                 again.c_str());
    std::abort();
  }
  return 0;
}
