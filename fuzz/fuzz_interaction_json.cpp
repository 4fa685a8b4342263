// libFuzzer target: the interaction JSON reader, and writing back what it accepts.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hitmm/core/errors.h"
#include "hitmm/motion/interaction_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto inter = hitmm::interaction_from_json(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    hitmm::interaction_to_json(inter);
  } catch (const hitmm::Error&) {
  }
  return 0;
}
