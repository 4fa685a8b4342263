#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hitmm/model/cfg.h"
#include "hitmm/model/tmt.h"
#include "hitmm/tokenizer/quantizer.h"
#include "model_test_support.h"

namespace hitmm {
namespace {

TEST(Cfg, CombineIsUncondPlusScaleTimesDifference) {
  auto cond = torch::tensor({1.0f, 2.0f, 3.0f, 4.0f}).view({2, 2});
  auto uncond = torch::tensor({0.5f, 0.0f, -1.0f, 4.0f}).view({2, 2});
  auto out = cfg_combine(torch::cat({cond, uncond}), 2.0);
  auto expected = torch::tensor({1.5f, 4.0f, 7.0f, 4.0f}).view({2, 2});
  EXPECT_TRUE(torch::allclose(out, expected));
  EXPECT_TRUE(torch::allclose(cfg_combine(torch::cat({cond, uncond}), 1.0), cond));
  EXPECT_TRUE(torch::allclose(cfg_combine(torch::cat({cond, uncond}), 0.0), uncond));
  test::expect_error<InvalidArgument>([&] { cfg_combine(torch::zeros({3, 2}), 2.0); }, {"even first dimension"});
}

TEST(Cfg, DoubledBatchAndDropMask) {
  auto x = longs({4, 5});
  EXPECT_TRUE(torch::equal(cfg_double(x), longs({4, 5, 4, 5})));
  EXPECT_TRUE(torch::equal(cfg_drop_mask(2), torch::tensor({false, false, true, true})));
  EXPECT_FALSE(cfg_double(torch::Tensor()).defined());
  auto gen = seeded_generator(1);
  EXPECT_NEAR(sample_cond_drop(20000, 0.2, gen).to(torch::kDouble).mean().item<double>(), 0.2, 0.01);
  auto null_cond = torch::full({3}, 9.0f);
  auto applied = apply_cond_drop(torch::zeros({2, 3}), torch::tensor({false, true}), null_cond);
  EXPECT_TRUE(torch::equal(applied[1], null_cond));
  EXPECT_TRUE(torch::equal(applied[0], torch::zeros({3})));
}

TEST(Cfg, GuidedLogitsOfTheTmtMatchTwoSeparateForwards) {
  torch::manual_seed(3);
  TmtConfig c;
  c.latent = 16; c.layers = 1; c.heads = 2; c.ff = 32; c.n_codes = 8; c.cond_dim = 4; c.max_tokens = 8;
  Tmt tmt(c);
  tmt->eval();
  {
    torch::NoGradGuard no_grad;  // AdaLN starts at zero; give the condition an effect
    for (auto& p : tmt->named_parameters()) {
      if (p.key().find("modulation") != std::string::npos) p.value().normal_(0.0, 0.5);
    }
  }
  auto tokens = longs({8, 8, 1, 2, 8, 8, 0, 0}).view({2, 4});
  auto lengths = longs({2, 1});
  auto cond = torch::randn({2, 4});
  torch::NoGradGuard no_grad;
  auto with_cond = tmt->forward(tokens, lengths, cond);
  auto without = tmt->forward(tokens, lengths, cond, torch::tensor({true, true}));
  auto guided = tmt->guided_logits(tokens, lengths, cond, 2.0);
  EXPECT_TRUE(torch::allclose(guided, without + 2.0 * (with_cond - without), 1e-4, 1e-5));
  EXPECT_FALSE(torch::allclose(with_cond, without)) << "the null condition must differ from the text";
}

}  // namespace
}  // namespace hitmm
