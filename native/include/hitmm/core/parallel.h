// A loop over items on a few threads of its own (the calling thread included), for work that
// libtorch's intra-op pool does not cover (reading and measuring many clips). Item i goes to
// worker i % threads, so per-worker accumulators see the same items on every run; the first
// exception a worker throws stops the others and is rethrown once all have joined.
#pragma once
#include <cstddef>
#include <functional>

namespace hitmm {

// body(worker, item) for every item in [0, n); worker in [0, threads), threads clamped to
// [1, max(1, n)]. Returns the number of workers used.
int parallel_for(size_t n, int threads, const std::function<void(int worker, size_t item)>& body);

}  // namespace hitmm
