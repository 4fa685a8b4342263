// The generator stages' trainers: exact resume for every stage, and a loadable model folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "hitmm/model/stage_files.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/data/interhuman_files.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"
#include "hitmm/sample/random_model.h"
#include "hitmm/text/builtin_text_encoder.h"
#include "hitmm/tokenizer/tokenizer_checkpoint.h"
#include "hitmm/train/generator_trainer.h"
#include "hitmm/train/token_dataset.h"
#include "hitmm/train/train_data.h"
#include "hitmm/train/training_state.h"
#include "train_test_support.h"

namespace hitmm {
namespace {

namespace fs = std::filesystem;

std::string tiny_transformer_config() {
  const std::string path = ::testing::TempDir() + "/tiny_transformer_" + std::to_string(::getpid()) + ".json";
  write_file_atomic(path, R"({"name": "tiny", "latent": 32, "layers": 1, "heads": 2, "ff": 64})");
  return path;
}

GeneratorTrainOptions options(GeneratorStage stage, const std::string& dir) {
  GeneratorTrainOptions o;
  o.stage = stage;
  o.config = tiny_transformer_config();
  o.data = {test::tiny_dataset()};
  o.model_dir = dir;
  o.steps = 6;
  o.batch_size = 4;
  o.warmup = 2;
  o.lr = 1e-3;
  o.checkpoint_every = 2;
  o.quiet = true;
  return o;
}

void expect_same_weights(const torch::nn::Module& a, const torch::nn::Module& b, const std::string& what) {
  auto pa = a.named_parameters(), pb = b.named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& p : pa) EXPECT_TRUE(p.value().equal(pb[p.key()])) << what << " " << p.key();
}

TEST(GeneratorTrainer, EveryStageResumesExactlyAndTheFolderLoads) {
  const auto whole = test::tokenizer_only_model("gen_whole"), split = test::tokenizer_only_model("gen_split");
  auto in = [](const std::string& dir, const char* f) { return (fs::path(dir) / f).string(); };
  {  // as a trained tokenizer's: metadata the recipe must carry
    auto t = load_tokenizer(in(whole, "tokenizer.ckpt"));
    save_tokenizer(in(whole, "tokenizer.ckpt"), t.model, t.normalizer.to_json(), R"({"steps_done": 7})");
  }
  for (auto stage : {GeneratorStage::tmt, GeneratorStage::trt, GeneratorStage::length}) {
    auto r = train_generator_stage(options(stage, whole));
    EXPECT_TRUE(r.finished);
    EXPECT_TRUE(std::isfinite(r.last_loss));
    auto first = options(stage, split);
    first.stop_after = 3;
    EXPECT_FALSE(train_generator_stage(first).finished);
    auto rest = options(stage, split);
    rest.resume = true;
    EXPECT_EQ(train_generator_stage(rest).steps_done, 6);
  }
  expect_same_weights(*load_tmt(in(whole, "tmt.ckpt")), *load_tmt(in(split, "tmt.ckpt")), "tmt");
  expect_same_weights(*load_trt(in(whole, "trt.ckpt")), *load_trt(in(split, "trt.ckpt")), "trt");
  expect_same_weights(*load_length_estimator(in(whole, "length.ckpt")),
                      *load_length_estimator(in(split, "length.ckpt")), "length");
  expect_same_weights(*load_placement_estimator(in(whole, "placement.ckpt")),
                      *load_placement_estimator(in(split, "placement.ckpt")), "placement");
  ASSERT_TRUE(fs::exists(in(whole, "manifest.json")));
  const auto recipe = nlohmann::json::parse(read_file(in(whole, "manifest.json"), hitmm::file_limits::checkpoint))["recipe"];
  for (const char* stage : {"tokenizer", "tmt", "trt", "length"}) ASSERT_TRUE(recipe.contains(stage)) << stage;
  EXPECT_EQ(recipe.at("tmt").at("steps_done"), 6);
  EXPECT_EQ(recipe.at("tokenizer").at("steps_done"), 7);
  EXPECT_EQ(recipe.at("tokenizer").at("config").at("conv").at("width"), 16);  // tokenizer_only_model's
  EXPECT_EQ(recipe.at("tokenizer").at("config").at("quantizer").at("n_layers"), 3);
  GenerateOptions g;
  g.text = "two people wave";
  g.frames = 40;
  EXPECT_EQ(Pipeline::load(whole).generate(g).interactions[0].n_frames(), 40);
}

TEST(GeneratorTrainer, TheWallTimeAndItsBudgetSpanResumedRuns) {
  const auto dir = test::tokenizer_only_model("gen_budget");
  auto first = options(GeneratorStage::tmt, dir);
  first.stop_after = 2;
  train_generator_stage(first);
  const double spent = peek_training_state((fs::path(dir) / "tmt.state").string(), "hitmm.train.tmt").seconds;
  EXPECT_GT(spent, 0.0);
  auto spent_budget = options(GeneratorStage::tmt, dir);
  spent_budget.resume = true;
  spent_budget.max_minutes = spent / 2 / 60;  // half of what the first run already spent
  auto stopped = train_generator_stage(spent_budget);
  EXPECT_EQ(stopped.steps_done, 2);
  auto rest = options(GeneratorStage::tmt, dir);
  rest.resume = true;
  auto done = train_generator_stage(rest);
  EXPECT_TRUE(done.finished);
  EXPECT_GT(done.seconds, spent);
  const auto recipe = nlohmann::json::parse(read_file((fs::path(dir) / "recipe.json").string(), hitmm::file_limits::checkpoint));
  EXPECT_DOUBLE_EQ(recipe.at("tmt").at("seconds").get<double>(), done.seconds);
}

TEST(TokenDataset, MirroredCopiesFollowTheMirrorPolicy) {
  auto tokenizer = load_tokenizer((fs::path(test::tokenizer_only_model("mirror_policy")) / "tokenizer.ckpt").string());
  const auto data = load_training_data({test::tiny_dataset()}, "train");  // 5 clips, no side named
  auto count = [&](MirrorPolicy p) {
    return TokenDataset::encode(data, tokenizer.model, tokenizer.normalizer, 301, p).size();
  };
  EXPECT_EQ(count(MirrorPolicy::all), 10u);
  EXPECT_EQ(count(MirrorPolicy::sided), 5u);
  EXPECT_EQ(count(MirrorPolicy::none), 5u);
  const fs::path root = fs::path(::testing::TempDir()) / ("train_sided_" + std::to_string(::getpid()));
  const char* captions[] = {"two people wave with the left hand", "two people wave"};
  for (int i = 0; i < 2; ++i) {
    write_interhuman_clip(root.string(), std::to_string(i), Interaction::from_joints(test::smooth_pair(70, 40 + i)),
                          {captions[i]});
  }
  write_file_atomic((root / "train.txt").string(), "0\n1\n");
  const auto sided = load_training_data({root.string()}, "train");
  const auto with_side = TokenDataset::encode(sided, tokenizer.model, tokenizer.normalizer, 301, MirrorPolicy::sided);
  ASSERT_EQ(with_side.size(), 3u);
  EXPECT_EQ(with_side.clip(1).captions.front(), "two people wave with the right hand");
}

TEST(GeneratorTrainer, ResumingWithOtherOptionsOrWithoutATokenizerIsRefused) {
  const auto dir = test::tokenizer_only_model("gen_refuse");
  auto first = options(GeneratorStage::tmt, dir);
  first.stop_after = 2;
  train_generator_stage(first);
  auto other = options(GeneratorStage::tmt, dir);
  other.resume = true;
  other.lr = 5e-4;
  EXPECT_THROW(train_generator_stage(other), InvalidArgument);
  auto none = options(GeneratorStage::tmt, (fs::path(::testing::TempDir()) / "no_model_here").string());
  EXPECT_THROW(train_generator_stage(none), Error);
  auto bad = options(GeneratorStage::trt, dir);
  bad.batch_size = 0;
  EXPECT_THROW(train_generator_stage(bad), InvalidArgument);
}

TEST(GeneratorTrainer, InitStartsFromAnotherFolderAndFreezeTextKeepsItsEncoder) {
  auto in = [](const std::string& dir, const char* f) { return (fs::path(dir) / f).string(); };
  const auto base = test::tokenizer_only_model("gen_init_base");
  for (auto stage : {GeneratorStage::tmt, GeneratorStage::trt}) train_generator_stage(options(stage, base));
  auto text_of = [&](const std::string& dir) { return BuiltinTextEncoder::load(in(dir, "text_encoder.pt")); };

  const auto still = test::tokenizer_only_model("gen_init_still");
  for (auto stage : {GeneratorStage::tmt, GeneratorStage::trt}) {
    auto o = options(stage, still);
    o.init_from = base;
    o.freeze_text = stage == GeneratorStage::tmt;
    o.steps = 2;
    o.lr = 1e-10;  // AdamW moves each weight by about lr: the start is what is left
    train_generator_stage(o);
  }
  auto close = [](const torch::nn::Module& a, const torch::nn::Module& b) {
    auto pa = a.named_parameters(), pb = b.named_parameters();
    for (const auto& p : pa) {
      if (!torch::allclose(p.value(), pb[p.key()], 0, 1e-6)) return false;
    }
    return pa.size() == pb.size();
  };
  EXPECT_TRUE(close(*load_tmt(in(base, "tmt.ckpt")), *load_tmt(in(still, "tmt.ckpt"))));
  EXPECT_TRUE(close(*load_trt(in(base, "trt.ckpt")), *load_trt(in(still, "trt.ckpt"))));
  expect_same_weights(*text_of(base).network(), *text_of(still).network(), "frozen text encoder");
  const auto recipe = nlohmann::json::parse(read_file(in(still, "recipe.json"), hitmm::file_limits::checkpoint));
  EXPECT_EQ(recipe.at("tmt").at("run").at("init_from"), base);
  EXPECT_EQ(recipe.at("tmt").at("run").at("freeze_text"), true);
  EXPECT_EQ(recipe.at("tmt").at("init").at("steps_done"), 6);  // how the starting weights were trained

  const auto moved = test::tokenizer_only_model("gen_init_moved");
  auto trained = options(GeneratorStage::tmt, moved);
  trained.init_from = base;
  trained.lr = 1e-2;
  train_generator_stage(trained);
  EXPECT_FALSE(close(*text_of(base).network(), *text_of(moved).network())) << "not frozen: trained with the TMT";
  EXPECT_FALSE(close(*load_tmt(in(base, "tmt.ckpt")), *load_tmt(in(moved, "tmt.ckpt"))));

  auto no_init = options(GeneratorStage::tmt, moved);
  no_init.freeze_text = true;
  EXPECT_THROW(train_generator_stage(no_init), InvalidArgument);
  auto missing = options(GeneratorStage::tmt, moved);
  missing.init_from = in(base, "not_a_folder");
  EXPECT_THROW(train_generator_stage(missing), InvalidArgument);
  auto itself = options(GeneratorStage::tmt, moved);
  itself.init_from = moved;
  EXPECT_THROW(train_generator_stage(itself), InvalidArgument);
  auto other_codes = test::tokenizer_only_model("gen_init_other", 48);
  auto mismatch = options(GeneratorStage::tmt, other_codes);
  mismatch.init_from = base;
  EXPECT_THROW(train_generator_stage(mismatch), InvalidArgument);
}

}  // namespace
}  // namespace hitmm
