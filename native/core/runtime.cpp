#include "hitmm/core/runtime.h"

#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>
#include <torch/version.h>

#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

#include <ATen/Parallel.h>

#include "hitmm/core/errors.h"

namespace hitmm {

namespace {

int threads_from_environment() {
  const char* value = std::getenv("HITMM_NUM_THREADS");
  if (value != nullptr && *value != '\0') {
    char* end = nullptr;
    long n = std::strtol(value, &end, 10);
    if (*end != '\0' || n < 1 || n > max_threads) {
      throw InvalidArgument("HITMM_NUM_THREADS='" + std::string(value) +
                            "' is not allowed: give a whole number from 1 to 1024");
    }
    return static_cast<int>(n);
  }
  unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : static_cast<int>(cores);
}

}  // namespace

void init_runtime() {
  static std::once_flag once;
  std::call_once(once, [] { at::set_num_threads(threads_from_environment()); });
}

void set_num_threads(int n) {
  if (n < 1 || n > max_threads) {
    throw InvalidArgument("num_threads = " + std::to_string(n) + " is outside the allowed range [1, " +
                          std::to_string(max_threads) + "]");
  }
  at::set_num_threads(n);
}

int num_threads() { return at::get_num_threads(); }

}  // namespace hitmm

namespace hitmm {

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

}  // namespace

std::string machine_description_json() {
  nlohmann::json j = {{"cores", std::thread::hardware_concurrency()},
                      {"threads", num_threads()},
                      {"cpu", cpu_model()},
                      {"libtorch", TORCH_VERSION}};
  return j.dump();
}

}  // namespace hitmm
