#include "hitmm/train/training_benchmark.h"

#include <chrono>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "hitmm/motion/atomic_file.h"
#include "hitmm/motion/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/runtime.h"
#include "hitmm/tokenizer/quantizer.h"
#include "hitmm/tokenizer/rvq_vae.h"

namespace hitmm {

namespace {

TokenizerConfig resolve(const std::string& config) {
  if (config == "paper" || config == "default") return TokenizerConfig::named(config);
  return TokenizerConfig::from_json(read_file(config), config);
}

}  // namespace

TrainingBenchmarkResult benchmark_tokenizer_training(const std::string& config_name,
                                                     int64_t batch_size, int64_t window,
                                                     int64_t steps) {
  if (batch_size < 1 || window < 4 || window % 4 != 0 || steps < 1) {
    throw InvalidArgument("benchmark needs batch >= 1, window a multiple of 4 and steps >= 1");
  }
  init_runtime();
  const TokenizerConfig config = resolve(config_name);
  torch::manual_seed(1);
  RvqVae model(config);
  model->train();
  auto generator = seeded_generator(2);
  auto windows = torch::randn({batch_size, window, n_feature_dims});  // [B, window, 262]
  auto mean = torch::zeros({n_feature_dims}), std = torch::ones({n_feature_dims});
  torch::optim::AdamW optimizer(model->parameters(), torch::optim::AdamWOptions(2e-4));
  auto step = [&] {
    optimizer.zero_grad();
    model->forward(windows, mean, std, generator).losses.total.backward();
    optimizer.step();
  };
  step();
  step();
  const auto start = std::chrono::steady_clock::now();
  for (int64_t i = 0; i < steps; ++i) step();
  TrainingBenchmarkResult r;
  r.config = config.name;
  r.batch_size = batch_size;
  r.window = window;
  r.steps = steps;
  r.threads = num_threads();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.items_per_second = static_cast<double>(batch_size * steps) / r.seconds;
  return r;
}

}  // namespace hitmm
