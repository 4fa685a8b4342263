// libFuzzer target: the text vocabulary's JSON reader, and encoding a caption with what it accepts.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hitmm/core/errors.h"
#include "hitmm/text/vocabulary.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto vocabulary = hitmm::Vocabulary::from_json(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    vocabulary.to_json();
    vocabulary.encode("two people shake hands, then one waves", 32);
  } catch (const hitmm::Error&) {
  }
  return 0;
}
