#include "hitmm/core/runtime.h"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>

#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>
#include <torch/version.h>

#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

#include <ATen/Parallel.h>

#include "hitmm/core/compute_session.h"
#include "hitmm/core/errors.h"

namespace hitmm {

namespace {

// The thread count pinned by HITMM_NUM_THREADS, 0 when it is not set.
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
  return 0;
}

int cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

std::atomic<int> pinned_threads{0};  // 0: not pinned

// The slots of concurrent model calls.
std::mutex slots_mutex;
std::condition_variable slot_freed;
int calls_running = 0;
thread_local int session_depth = 0;

}  // namespace

void init_runtime() {
  static std::once_flag once;
  std::call_once(once, [] {
    pinned_threads = threads_from_environment();
    at::set_num_threads(pinned_threads > 0 ? pinned_threads.load() : cores());
  });
}

void set_num_threads(int n) {
  if (n < 1 || n > max_threads) {
    throw InvalidArgument("num_threads = " + std::to_string(n) + " is outside the allowed range [1, " +
                          std::to_string(max_threads) + "]");
  }
  pinned_threads = n;
  at::set_num_threads(n);
}

int call_threads() { return pinned_threads > 0 ? pinned_threads.load() : 1; }

int concurrent_calls() { return std::max(1, cores() / call_threads()); }

ComputeSession::ComputeSession() {
  outermost_ = session_depth++ == 0;
  previous_ = at::get_num_threads();
  threads_ = previous_;
  if (!outermost_) return;
  {
    std::unique_lock<std::mutex> lock(slots_mutex);
    slot_freed.wait(lock, [] { return calls_running < concurrent_calls(); });
    ++calls_running;
  }
  threads_ = call_threads();
  if (threads_ != previous_) at::set_num_threads(threads_);
}

ComputeSession::~ComputeSession() {
  --session_depth;
  if (!outermost_) return;
  if (threads_ != previous_) at::set_num_threads(previous_);
  {
    std::lock_guard<std::mutex> lock(slots_mutex);
    --calls_running;
  }
  slot_freed.notify_all();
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
                      {"threads", num_threads()}, {"call_threads", call_threads()},
                      {"cpu", cpu_model()},
                      {"libtorch", TORCH_VERSION}};
  return j.dump();
}

}  // namespace hitmm
