#include "hitmm/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace hitmm {

int parallel_for(size_t n, int threads, const std::function<void(int, size_t)>& body) {
  const int workers = std::max(1, std::min<int>(threads, static_cast<int>(std::max<size_t>(n, 1))));
  std::vector<std::exception_ptr> errors(static_cast<size_t>(workers));
  std::atomic<bool> failed{false};
  auto work = [&](int w) {
    try {
      for (size_t i = static_cast<size_t>(w); i < n && !failed; i += static_cast<size_t>(workers)) body(w, i);
    } catch (...) {
      errors[static_cast<size_t>(w)] = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
  for (auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return workers;
}

}  // namespace hitmm
