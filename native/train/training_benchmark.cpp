#include "hitmm/train/training_benchmark.h"

#include <chrono>
#include <functional>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/core/runtime.h"
#include "hitmm/model/cfg.h"
#include "hitmm/model/masking.h"
#include "hitmm/model/tmt.h"
#include "hitmm/tokenizer/quantizer.h"
#include "hitmm/tokenizer/rvq_vae.h"

namespace hitmm {

namespace {

TokenizerConfig resolve(const std::string& config) {
  if (config == "paper" || config == "default") return TokenizerConfig::named(config);
  return TokenizerConfig::from_json(read_file(config, file_limits::config), config);
}

// Two warm-up steps, then `steps` timed ones.
TrainingBenchmarkResult time_steps(const std::function<void()>& step, int64_t steps, int64_t batch_size) {
  step();
  step();
  const auto start = std::chrono::steady_clock::now();
  for (int64_t i = 0; i < steps; ++i) step();
  TrainingBenchmarkResult r;
  r.batch_size = batch_size;
  r.steps = steps;
  r.threads = num_threads();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.items_per_second = static_cast<double>(batch_size * steps) / r.seconds;
  return r;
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
  auto r = time_steps(step, steps, batch_size);
  r.config = config.name;
  r.window = window;
  return r;
}

TrainingBenchmarkResult benchmark_tmt_training(const std::string& config_name, int64_t batch_size,
                                               int64_t tokens_per_person, int64_t steps) {
  const TmtConfig config = TmtConfig::named(config_name);
  if (batch_size < 1 || steps < 1 || tokens_per_person < 1 || 2 * tokens_per_person > config.max_tokens) {
    throw InvalidArgument("benchmark needs batch >= 1, steps >= 1 and tokens per person in [1, " +
                          std::to_string(config.max_tokens / 2) + "]");
  }
  init_runtime();
  torch::manual_seed(1);
  Tmt model(config);
  model->train();
  auto generator = seeded_generator(2);
  auto tokens = torch::randint(config.n_codes, {batch_size, 2 * tokens_per_person}, generator, torch::kLong);
  auto lengths = torch::full({batch_size}, tokens_per_person, torch::kLong);
  auto cond = torch::randn({batch_size, config.cond_dim}, generator);
  torch::optim::AdamW optimizer(model->parameters(), torch::optim::AdamWOptions(2e-4));
  auto step = [&] {
    auto masked = mask_for_training(tokens, lengths, config.n_codes, generator);
    auto drop = sample_cond_drop(batch_size, config.cond_drop_prob, generator);
    optimizer.zero_grad();
    masked_cross_entropy(model->forward(masked.input, lengths, cond, drop), tokens, masked.selected).backward();
    optimizer.step();
  };
  auto r = time_steps(step, steps, batch_size);
  r.config = config.name;
  r.window = 2 * tokens_per_person;
  return r;
}

}  // namespace hitmm
