// Process-wide runtime settings. libtorch's intra-op thread pool starts with the machine's cores
// (OpenMP would otherwise start with one thread on some machines) for training and benchmarks;
// model calls run on their own budget (core/compute_session.h). HITMM_NUM_THREADS pins both.
#pragma once
#include <string>

namespace hitmm {

// Applies HITMM_NUM_THREADS (or the core count) once; every entry point (CLI, bindings) calls it.
void init_runtime();
constexpr int max_threads = 1024;  // the largest thread count set_num_threads and HITMM_NUM_THREADS take

// Pins the thread count of training and of every model call; n in [1, max_threads]
// (InvalidArgument otherwise).
void set_num_threads(int n);
int num_threads();  // libtorch's intra-op thread count now (model calls: call_threads())

// {"cores", "threads", "cpu", "libtorch"} as JSON: written beside every benchmark's figures.
std::string machine_description_json();

}  // namespace hitmm
