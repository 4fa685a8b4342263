// libFuzzer target: the .npy reader on any bytes (through a file, as users give it).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "hitmm/core/errors.h"
#include "hitmm/motion/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/hitmm_fuzz_npy_" + std::to_string(getpid()) + ".npy";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    hitmm::read_npy(path);
  } catch (const hitmm::Error&) {
  }
  return 0;
}
