// libFuzzer target: the .npy reader on any bytes (through a file, as users give it).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input_file.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/hitmm_fuzz_npy_" + std::to_string(getpid()) + ".npy";
  if (!hitmm::fuzz::write_input(path, data, size)) return 0;
  try {
    hitmm::read_npy(path);
  } catch (const hitmm::Error&) {
  }
  return 0;
}
