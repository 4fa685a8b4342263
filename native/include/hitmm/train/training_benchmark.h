// Training-throughput benchmarks (`hitmm bench train-tokenizer`, `hitmm bench train-tmt`): forward +
// backward + AdamW steps on random normalised windows (tokenizer) or random token sequences with
// the training masking and condition dropout (TMT), timed after two warm-up steps. Not a test: it
// prints and records.
#pragma once
#include <cstdint>
#include <string>

#include "hitmm/core/runtime.h"  // machine_description_json

namespace hitmm {

struct TrainingBenchmarkResult {
  std::string config;
  int64_t batch_size = 0;
  int64_t window = 0;
  int64_t steps = 0;
  int threads = 0;
  double seconds = 0.0;
  double items_per_second = 0.0;  // windows (tokenizer) or sequences (TMT) per second
};

// config: "paper", "default" or a config JSON path.
TrainingBenchmarkResult benchmark_tokenizer_training(const std::string& config, int64_t batch_size,
                                                     int64_t window, int64_t steps);

// config: "paper" or "default" TMT; tokens_per_person n (the sequence is 2n long).
TrainingBenchmarkResult benchmark_tmt_training(const std::string& config, int64_t batch_size,
                                               int64_t tokens_per_person, int64_t steps);

}  // namespace hitmm
