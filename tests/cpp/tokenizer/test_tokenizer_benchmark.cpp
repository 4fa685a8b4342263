// Training throughput of the named configs (forward + backward + AdamW step) on 64-frame
// windows, and the loss terms over a short training run. Disabled by default; run with
//   hitmm_tokenizer_tests --gtest_also_run_disabled_tests --gtest_filter='TokenizerBenchmark.*'
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <chrono>
#include <cstdio>

#include "hitmm/motion/runtime.h"
#include "hitmm/tokenizer/rvq_vae.h"
#include "tokenizer_test_support.h"

namespace hitmm {
namespace {

double windows_per_second(const TokenizerConfig& config, int64_t batch_size, int n_steps) {
  auto batch = test::feature_batch(4, 64, 60);
  auto windows = batch.features.repeat({batch_size / 4, 1, 1});  // [batch_size, 64, 262]
  torch::manual_seed(61);
  RvqVae model(config);
  model->train();
  auto gen = seeded_generator(62);
  torch::optim::AdamW optim(model->parameters(), torch::optim::AdamWOptions(2e-4));
  auto step = [&] {
    optim.zero_grad();
    model->forward(windows, batch.normalizer.mean(), batch.normalizer.std(), gen)
        .losses.total.backward();
    optim.step();
  };
  step();
  step();
  auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < n_steps; ++i) step();
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return static_cast<double>(batch_size * n_steps) / seconds;
}

// Threads: HITMM_NUM_THREADS (the core count when unset).
TEST(TokenizerBenchmark, DISABLED_TrainingWindowsPerSecond) {
  init_runtime();
  for (const char* name : {"default", "paper"}) {
    auto config = TokenizerConfig::named(name);
    const int n_steps = std::string(name) == "paper" ? 4 : 20;
    std::printf("%s: %.1f windows/s (batch 64 x 64 frames, %d threads)\n", name,
                windows_per_second(config, 64, n_steps), num_threads());
  }
}

// Trains the default config on 32 synthetic windows at two learning rates and prints every loss
// term as it goes.
TEST(TokenizerBenchmark, DISABLED_DefaultConfigLossTerms) {
  init_runtime();
  auto batch = test::feature_batch(32, 64, 70);
  for (double lr : {2e-4, 1e-3}) {
    torch::manual_seed(71);
    RvqVae model(TokenizerConfig::default_config());
    model->train();
    auto gen = seeded_generator(72);
    torch::optim::AdamW optim(model->parameters(),
                              torch::optim::AdamWOptions(lr).betas({0.9, 0.99}));
    for (int step = 0; step <= 100; ++step) {
      optim.zero_grad();
      auto out =
          model->forward(batch.features, batch.normalizer.mean(), batch.normalizer.std(), gen);
      out.losses.total.backward();
      optim.step();
      if (step % 20 == 0) {
        std::printf("lr %.0e step %3d", lr, step);
        for (const auto& [name, value] : out.losses.values()) {
          std::printf("  %s %.4f", name.c_str(), value);
        }
        auto perplexity = code_perplexity(out.tokens, model->n_codes());
        std::printf("  perplexity[0] %.1f\n", perplexity[0].item<double>());
      }
    }
  }
}

}  // namespace
}  // namespace hitmm
