// Model calls' thread budget: one intra-op thread per call unless pinned, at most one call per
// core at once (more callers wait), the count restored after a call, nested calls sharing a slot.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "hitmm/core/compute_session.h"
#include "hitmm/core/runtime.h"

namespace hitmm {
namespace {

TEST(ComputeSession, ACallRunsOnOneThreadAndTheCountComesBack) {
  at::set_num_threads(2);
  ASSERT_EQ(call_threads(), 1) << "no count is pinned in a fresh test process";
  {
    const ComputeSession session;
    EXPECT_EQ(session.threads(), 1);
    EXPECT_EQ(at::get_num_threads(), 1);
  }
  EXPECT_EQ(at::get_num_threads(), 2);
}

TEST(ComputeSession, AtMostOneCallPerCoreRunsAtOnce) {
  const int slots = concurrent_calls();
  ASSERT_GE(slots, 1);
  std::atomic<int> inside{0}, most{0};
  std::vector<std::thread> callers;
  for (int i = 0; i < slots + 2; ++i) {
    callers.emplace_back([&] {
      const ComputeSession session;
      const int now = ++inside;
      int seen = most.load();
      while (now > seen && !most.compare_exchange_weak(seen, now)) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(150));
      --inside;
    });
  }
  for (auto& t : callers) t.join();
  EXPECT_EQ(most.load(), slots) << "callers beyond the cores wait; up to the cores run together";
}

TEST(ComputeSession, APinnedCountIsUsedAndNestedCallsShareTheirSlot) {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  set_num_threads(cores);
  EXPECT_EQ(call_threads(), cores);
  EXPECT_EQ(concurrent_calls(), 1);
  const ComputeSession outer;
  EXPECT_EQ(at::get_num_threads(), cores);
  const ComputeSession inner;  // a sequence's window inside it: no second slot, no deadlock
  EXPECT_EQ(inner.threads(), cores);
  EXPECT_THROW(set_num_threads(0), std::exception);
  EXPECT_THROW(set_num_threads(max_threads + 1), std::exception);
}

}  // namespace
}  // namespace hitmm
