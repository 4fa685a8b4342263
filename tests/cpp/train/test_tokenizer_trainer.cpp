#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <torch/torch.h>

#include "hitmm/data/interhuman_files.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/interaction.h"
#include "hitmm/tokenizer/tokenizer_checkpoint.h"
#include "hitmm/train/lr_schedule.h"
#include "hitmm/train/tokenizer_trainer.h"
#include "hitmm/train/training_state.h"
#include "train_test_support.h"

namespace hitmm {
namespace {

namespace fs = std::filesystem;

TokenizerTrainOptions tiny_options(const std::string& out) {
  TokenizerTrainOptions o;
  o.config = test::tiny_tokenizer_config();
  o.data = {test::tiny_dataset()};
  o.out_dir = (fs::path(::testing::TempDir()) / out).string();
  fs::remove_all(o.out_dir);
  o.steps = 12;
  o.batch_size = 8;
  o.warmup = 3;
  o.lr = 1e-3;
  o.eval_every = 5;
  o.checkpoint_every = 4;
  o.quiet = true;
  o.seed = 11;
  return o;
}

void expect_same_weights(const std::string& a, const std::string& b) {
  auto x = load_tokenizer(a), y = load_tokenizer(b);
  auto px = x.model->named_parameters(), py = y.model->named_parameters();
  for (const auto& p : px) {
    EXPECT_TRUE(torch::equal(p.value(), py[p.key()])) << p.key();
  }
  auto bx = x.model->named_buffers(), by = y.model->named_buffers();
  for (const auto& b : bx) {
    EXPECT_TRUE(torch::equal(b.value(), by[b.key()])) << b.key();
  }
}

TEST(TokenizerTrainer, StopAndResumeEqualsAnUninterruptedRun) {
  auto whole = tiny_options("run_whole");
  auto result = train_tokenizer(whole);
  EXPECT_TRUE(result.finished);
  EXPECT_EQ(result.steps_done, 12);
  ASSERT_EQ(result.evals.size(), 1u);
  EXPECT_GT(result.evals[0].mpjpe_mm, 0.0);

  auto split = tiny_options("run_split");
  split.stop_after = 6;
  auto first = train_tokenizer(split);
  EXPECT_FALSE(first.finished);
  EXPECT_EQ(first.steps_done, 6);
  const double first_seconds = peek_training_state(split.out_dir + "/tokenizer.state", "hitmm.train.tokenizer").seconds;
  EXPECT_GT(first_seconds, 0.0);
  split.stop_after = -1;
  split.resume = true;
  auto second = train_tokenizer(split);
  EXPECT_TRUE(second.finished);
  EXPECT_GT(second.seconds, first_seconds);  // the recorded wall time is both runs'
  expect_same_weights(whole.out_dir + "/tokenizer.ckpt", split.out_dir + "/tokenizer.ckpt");
  EXPECT_TRUE(fs::exists(split.out_dir + "/tokenizer_eval.json"));
}

TEST(TokenizerTrainer, AResumedRunSpendsOnlyWhatIsLeftOfTheBudget) {
  auto o = tiny_options("run_budget");
  o.stop_after = 2;
  train_tokenizer(o);
  const double spent = peek_training_state(o.out_dir + "/tokenizer.state", "hitmm.train.tokenizer").seconds;
  o.stop_after = -1;
  o.resume = true;
  o.max_minutes = spent / 2 / 60;  // half of what the first run already spent
  auto r = train_tokenizer(o);
  EXPECT_EQ(r.steps_done, 2);
  EXPECT_FALSE(r.finished);
}

TEST(TokenizerTrainer, ResumeWithOtherOptionsIsRefused) {
  auto o = tiny_options("run_refuse");
  o.stop_after = 2;
  train_tokenizer(o);
  o.resume = true;
  o.seed = 12;
  EXPECT_THROW(train_tokenizer(o), InvalidArgument);
}

TEST(TokenizerTrainer, BadOptionsNameTheFlag) {
  auto o = tiny_options("run_bad");
  o.window = 30;
  try {
    train_tokenizer(o);
    FAIL() << "window 30 was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("--window"), std::string::npos) << e.what();
  }
  o = tiny_options("run_bad");
  o.data.clear();
  EXPECT_THROW(train_tokenizer(o), InvalidArgument);
}

TEST(LrSchedule, WarmsUpThenDecays) {
  LrSchedule s{1.0, 10, 110, 0.1};
  EXPECT_NEAR(s.at(0), 0.1, 1e-12);
  EXPECT_NEAR(s.at(9), 1.0, 1e-12);
  EXPECT_NEAR(s.at(10), 1.0, 1e-12);
  EXPECT_NEAR(s.at(60), 0.55, 1e-12);
  EXPECT_NEAR(s.at(110), 0.1, 1e-12);
  EXPECT_GT(s.at(30), s.at(40));
  EXPECT_THROW((LrSchedule{0.0, 1, 10}.validate()), InvalidArgument);
}

}  // namespace
}  // namespace hitmm
