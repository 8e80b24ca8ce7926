// libFuzzer target: bytes → the .wfm reader (engine/candide/io/wfm_reader), in memory. An
// InputError is the reader's answer to bad bytes; anything else (a crash, another exception,
// a sanitizer report, a hang) is a finding. A model that reads must also be usable by what
// every command does next: build the shape basis of its units and deform the mean shape.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "candide/model/shape_basis.h"
#include "candide/io/wfm_reader.h"
#include "candide/util/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  candide::Model model;
  try {
    model = candide::parse_model(in, "fuzz.wfm");
  } catch (const candide::InputError&) {
    return 0;
  }
  std::vector<std::string> units;
  for (const auto& u : model.animation_units) units.push_back(u.code.empty() ? u.name : u.code);
  try {
    candide::ShapeBasis basis(model, units);
    (void)basis.shape(Eigen::VectorXd::Constant(basis.free_count(), 0.1));
  } catch (const candide::InputError&) {
    // e.g. two units with one name: refused by the basis, in a sentence
  }
  return 0;
}
