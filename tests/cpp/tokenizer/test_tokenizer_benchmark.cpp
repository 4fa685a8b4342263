// The loss terms of the default config over a short training run, printed (training throughput
// is measured by `hitmm bench train-tokenizer`). Disabled by default; run with
//   hitmm_tokenizer_tests --gtest_also_run_disabled_tests --gtest_filter='TokenizerBenchmark.*'
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstdio>

#include "hitmm/core/runtime.h"
#include "hitmm/tokenizer/rvq_vae.h"
#include "tokenizer_test_support.h"

namespace hitmm {
namespace {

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
