// The evaluator: its features, padding-independent embeddings, file round trip and refusals, and
// contrastive training that learns to match captions with interactions.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>

#include "eval_test_support.h"
#include "hitmm/eval/evaluator.h"
#include "hitmm/eval/evaluator_trainer.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/interaction.h"
#include "../test_errors.h"
#include "../test_support.h"

namespace hitmm {
namespace {

namespace fs = std::filesystem;

Evaluator random_evaluator() {
  torch::manual_seed(5);
  return Evaluator(test::tiny_evaluator_config(), Vocabulary::build({"two people wave", "one person pushes the other"}),
                   Normalizer(torch::zeros({evaluator_motion_dims}), torch::ones({evaluator_motion_dims})));
}

std::string temp_file(const std::string& name) {
  return (fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))).string();
}

TEST(EvaluatorConfig, JsonRoundTripAndRefusals) {
  auto c = test::tiny_evaluator_config();
  auto back = EvaluatorConfig::from_json(c.to_json(), "test");
  EXPECT_EQ(back.width, c.width);
  EXPECT_EQ(back.embed_dims, c.embed_dims);
  test::expect_error<FormatError>([] { EvaluatorConfig::from_json(R"({"widht": 3})", "cfg.json"); }, {"cfg.json", "widht"});
  test::expect_error<FormatError>([] { EvaluatorConfig::from_json(R"({"width": 0})", "cfg.json"); },
                                  {"cfg.json", "width", "[1, 4096]"});
}

TEST(EvaluatorFeatures, BothPersonsWithoutFootContacts) {
  auto joints = test::smooth_pair(30, 4);
  auto in = Interaction::from_joints(joints);
  auto f = evaluator_features(in.joints, in.rotations);
  ASSERT_EQ(f.sizes(), (std::vector<int64_t>{29, 516}));
  auto pair = encode_pair(in.joints, in.rotations);
  EXPECT_TRUE(torch::allclose(f.slice(1, 0, 258), pair.person1.slice(1, 0, 258)));
  EXPECT_TRUE(torch::allclose(f.slice(1, 258, 516), pair.person2.slice(1, 0, 258)));
  test::expect_error<InvalidArgument>([&] { evaluator_features(in.joints.slice(1, 0, 1), in.rotations.slice(1, 0, 1)); },
                                      {"at least 2 frames"});
}

TEST(Evaluator, EmbeddingsAreScaledUnitVectorsAndIndependentOfPadding) {
  auto e = random_evaluator();
  e->eval();
  auto a = torch::randn({37, 516}), b = torch::randn({90, 516});
  auto alone = e->embed_motions({a});
  auto batched = e->embed_motions({a, b});
  ASSERT_EQ(batched.sizes(), (std::vector<int64_t>{2, 16}));
  EXPECT_TRUE(torch::allclose(alone[0], batched[0], 1e-5, 1e-5));
  EXPECT_NEAR(batched.norm(2, 1)[1].item<double>(), 6.0, 1e-4);
  auto texts = e->embed_texts({"two people wave", "two people wave back and forth now"});
  auto single = e->embed_texts({"two people wave"});
  EXPECT_TRUE(torch::allclose(texts[0], single[0], 1e-5, 1e-5));
  test::expect_error<InvalidArgument>([&] { e->embed_texts({""}); }, {"text"});
  test::expect_error<InvalidArgument>([&] { e->embed_motions({torch::zeros({5, 262})}); }, {"features[0]"});
}

TEST(EvaluatorFile, SaveLoadGivesIdenticalEmbeddingsAndDamageIsRefused) {
  auto e = random_evaluator();
  e->eval();
  const auto path = temp_file("hitmm_evaluator.ckpt");
  save_evaluator(path, e, R"({"note": "test"})");
  auto back = load_evaluator(path);
  auto x = torch::randn({41, 516});
  EXPECT_TRUE(torch::equal(e->embed_motions({x}), back->embed_motions({x})));
  EXPECT_TRUE(torch::equal(e->embed_texts({"two people wave"}), back->embed_texts({"two people wave"})));

  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto damaged = temp_file("hitmm_evaluator_damaged.ckpt");
  {
    std::ofstream out(damaged, std::ios::binary);
    out << bytes.substr(0, bytes.size() / 2);
  }
  EXPECT_THROW(load_evaluator(damaged), FormatError);
  bytes[bytes.size() - 10] ^= 0x5a;
  {
    std::ofstream out(damaged, std::ios::binary);
    out << bytes;
  }
  EXPECT_THROW(load_evaluator(damaged), FormatError);
  EXPECT_THROW(load_evaluator(temp_file("hitmm_no_such_evaluator")), IoError);
  fs::remove(path);
  fs::remove(damaged);
}

EvaluatorTrainOptions tiny_training(const std::string& out, int64_t steps) {
  EvaluatorTrainOptions o;
  o.data = {test::eval_dataset()};
  o.out = out;
  o.config = test::tiny_evaluator_config();
  o.steps = steps;
  o.batch_size = 16;
  o.warmup = 10;
  o.lr = 3e-3;
  o.max_frames = 120;
  o.quiet = true;
  return o;
}

TEST(EvaluatorTraining, LearnsToMatchCaptionsWithInteractions) {
  const auto path = temp_file("hitmm_trained_evaluator.ckpt");
  auto r = train_evaluator(tiny_training(path, 250));
  EXPECT_EQ(r.steps, 250);
  // ln(16) = 2.77 is the loss of an evaluator that cannot tell the 16 pairs of a batch apart.
  EXPECT_LT(r.final_loss, 1.5);
  // Four kinds: chance top-3 on the 6 test clips (batch 6) is 0.5.
  EXPECT_GT(r.test_top[2], 0.6);
  EXPECT_NO_THROW(load_evaluator(path));
  fs::remove(path);
}

// A dimension the data never moves must not turn millimetres into tens of std units: every std
// of a block is at least a tenth of the block's median.
TEST(EvaluatorTraining, NormaliserFloorsTheStdOfStillDimensions) {
  auto features = torch::randn({200, 516});
  features.select(1, 140).fill_(0.25);           // a rotation dimension of person 1 that never moves
  features.select(1, 300).mul_(1e-5);            // a position of person 2 that hardly moves
  const Normalizer n = fit_evaluator_normalizer(features);
  EXPECT_NEAR(n.std()[140].item<double>(), evaluator_std_floor * n.std().slice(0, 132, 258).median().item<double>(), 1e-6);
  EXPECT_GE(n.std()[300].item<double>(), 0.09);
  EXPECT_NEAR(n.std()[10].item<double>(), features.select(1, 10).std(false).item<double>(), 1e-4);
  EXPECT_NEAR(n.mean()[140].item<double>(), 0.25, 1e-6);
}

TEST(EvaluatorTraining, SameSeedSameEvaluator) {
  const auto a = temp_file("hitmm_eval_seed_a.ckpt"), b = temp_file("hitmm_eval_seed_b.ckpt");
  train_evaluator(tiny_training(a, 6));
  train_evaluator(tiny_training(b, 6));
  auto x = torch::randn({50, 516});
  EXPECT_TRUE(torch::equal(load_evaluator(a)->embed_motions({x}), load_evaluator(b)->embed_motions({x})));
  fs::remove(a);
  fs::remove(b);
}

TEST(EvaluatorTraining, BadOptionsAreRefused) {
  auto o = tiny_training(temp_file("unused"), 10);
  o.batch_size = 1;
  test::expect_error<InvalidArgument>([&] { train_evaluator(o); }, {"batch_size", ">= 2"});
  o = tiny_training("", 10);
  test::expect_error<InvalidArgument>([&] { train_evaluator(o); }, {"out"});
  o = tiny_training(temp_file("unused"), 10);
  o.data = {};
  test::expect_error<InvalidArgument>([&] { train_evaluator(o); }, {"data"});
}

}  // namespace
}  // namespace hitmm
