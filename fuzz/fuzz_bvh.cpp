// libFuzzer target: the BVH reader on any bytes. A bad file must raise hitmm::Error, nothing else.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hitmm/core/errors.h"
#include "hitmm/motion/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    hitmm::parse_bvh(std::string(reinterpret_cast<const char*>(data), size), "fuzz.bvh");
  } catch (const hitmm::Error&) {
  }
  return 0;
}
