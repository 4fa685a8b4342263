// libFuzzer target: a model folder's manifest.json on any bytes (the folder holds nothing else, so
// a manifest that parses ends at its first missing stage file: every field on the way is read).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_input_file.h"
#include "hitmm/core/errors.h"
#include "hitmm/sample/model_dir.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string dir = "/tmp/hitmm_fuzz_model_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  if (!hitmm::fuzz::write_input(dir + "/manifest.json", data, size)) return 0;
  try {
    hitmm::load_model_dir(dir);
  } catch (const hitmm::Error&) {
  }
  return 0;
}
