// Data-parallel training on c10d/Gloo: shards and options, the collectives and the gradient
// reducer (two ranks as threads), and whole training runs as processes on loopback: 2 ranks follow
// the 1-process trajectory (tokenizer and TMT), a run resumes with another number of ranks, a dead
// or missing rank is an error within the timeout.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <thread>

#include <torch/torch.h>

#include "hitmm/model/stage_files.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/errors.h"
#include "hitmm/text/builtin_text_encoder.h"
#include "hitmm/tokenizer/quantizer.h"
#include "hitmm/tokenizer/tokenizer_checkpoint.h"
#include "hitmm/train/distributed.h"
#include "process_runner.h"
#include "train_test_support.h"
#include "../test_errors.h"

namespace hitmm {
namespace {

namespace fs = std::filesystem;

// A port per test process and purpose, so that parallel test processes do not collide.
int port_for(int purpose) { return 20000 + static_cast<int>(::getpid() % 2000) * 20 + purpose; }

std::string temp_path(const std::string& name) {
  return (fs::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()))).string();
}

TEST(Distributed, BatchShardsAndOptions) {
  DistOptions o;
  o.world_size = 2;
  o.rank = 1;
  auto s = batch_shard(8, o);
  EXPECT_EQ(s.begin, 4);
  EXPECT_EQ(s.end, 8);
  test::expect_error<InvalidArgument>([&] { batch_shard(7, o); }, {"multiple of the world size"});
  o.rank = 2;
  test::expect_error<InvalidArgument>([&] { o.validate(); }, {"rank = 2", "[0, 1]"});
  setenv("RANK", "1", 1);
  setenv("WORLD_SIZE", "3", 1);
  setenv("MASTER_ADDR", "10.0.0.5", 1);
  setenv("MASTER_PORT", "1234", 1);
  auto e = DistOptions::from_environment();
  EXPECT_EQ(e.rank, 1);
  EXPECT_EQ(e.world_size, 3);
  EXPECT_EQ(e.master_addr, "10.0.0.5");
  EXPECT_EQ(e.master_port, 1234);
  setenv("RANK", "one", 1);
  test::expect_error<InvalidArgument>([] { DistOptions::from_environment(); }, {"RANK", "not an integer"});
  for (const char* v : {"RANK", "WORLD_SIZE", "MASTER_ADDR", "MASTER_PORT"}) unsetenv(v);
}

// Rank r of two ranks run as threads of this process, on `port`.
DistOptions thread_rank(int r, int port) {
  DistOptions o;
  o.rank = r;
  o.world_size = 2;
  o.master_port = port;
  o.timeout_seconds = 30;
  return o;
}

// Two ranks as threads of this process: sums, gathers, and gradients summed by the reducer equal
// the gradients of the whole batch.
TEST(Distributed, CollectivesAndGradientReducerMatchTheWholeBatch) {
  const int port = port_for(1);
  auto weight = torch::randn({3, 4}), bias = torch::randn({3});
  auto x = torch::randn({6, 4});  // rows 0-2 for rank 0, 3-5 for rank 1
  torch::nn::Linear whole(4, 3);
  {
    torch::NoGradGuard g;
    whole->weight.copy_(weight);
    whole->bias.copy_(bias);
  }
  whole->forward(x).pow(2).sum().backward();
  std::vector<torch::Tensor> grads(2), biases(2), sums(2), gathered(2);
  std::vector<int64_t> buckets(2);
  auto rank = [&](int r) {
    auto group = ProcessGroup::connect(thread_rank(r, port));
    auto t = torch::full({3}, static_cast<float>(r + 1));
    group->all_reduce_sum(t);
    sums[r] = t;
    gathered[r] = group->all_gather_rows(torch::full({1, 2}, static_cast<float>(r)));
    torch::nn::Linear part(4, 3);
    {
      torch::NoGradGuard g;
      part->weight.copy_(weight);
      part->bias.copy_(bias);
    }
    GradientReducer reducer(group, part->parameters(), 1e-6);  // a bucket per parameter
    buckets[r] = reducer.buckets();
    reducer.arm();
    part->forward(x.slice(0, 3 * r, 3 * r + 3)).pow(2).sum().backward();
    reducer.finish();
    grads[r] = part->weight.grad().clone();
    biases[r] = part->bias.grad().clone();
  };
  std::thread second(rank, 1);
  rank(0);
  second.join();
  for (int r = 0; r < 2; ++r) {
    EXPECT_TRUE(torch::allclose(sums[r], torch::full({3}, 3.0f)));
    EXPECT_TRUE(torch::equal(gathered[r], torch::tensor({{0.0f, 0.0f}, {1.0f, 1.0f}})));
    EXPECT_TRUE(torch::allclose(grads[r], whole->weight.grad(), 1e-5, 1e-5));
    EXPECT_TRUE(torch::allclose(biases[r], whole->bias.grad(), 1e-5, 1e-5));
    EXPECT_EQ(buckets[r], 2);
  }
}

// Two ranks as threads, each quantizing its own rows: dead-code resets draw from both ranks' rows
// and leave the two codebooks identical.
TEST(Distributed, QuantizerResetsAgreeAcrossRanks) {
  const int port = port_for(10);
  QuantizerConfig config;
  config.n_codes = 16;
  config.code_dim = 4;
  config.dead_code_threshold = 1.0;
  std::vector<torch::Tensor> codebooks(2), counts(2);
  torch::Tensor rank1_rows;  // [8, 4] rank 1's rows of the last step
  auto rank = [&](int r) {
    Quantizer q(config);
    q->set_collectives(codebook_collectives(ProcessGroup::connect(thread_rank(r, port))));
    q->train();
    auto generator = seeded_generator(11);  // the same on every rank, as in training
    for (int step = 0; step < 4; ++step) {
      auto rows = torch::randn({8, 4}, seeded_generator(100 * step + r));  // [8, 4] this rank's
      q->forward(rows, generator);
      if (r == 1) rank1_rows = rows;
    }
    codebooks[r] = q->codebook.clone();
    counts[r] = q->code_count.clone();
  };
  std::thread second(rank, 1);
  rank(0);
  second.join();
  EXPECT_TRUE(torch::equal(codebooks[0], codebooks[1]));
  EXPECT_TRUE(torch::equal(counts[0], counts[1]));
  // [16 codes, 8 rows]: a code reset at the last step to one of rank 1's rows holds it exactly
  auto same = (codebooks[0].unsqueeze(1) == rank1_rows.unsqueeze(0)).all(-1);
  EXPECT_GT(same.any(1).sum().item<int64_t>(), 0) << "no code was reset to another rank's row";
}

// Runs `hitmm <args>` as world_size ranks on loopback; every rank must exit 0 within 120 s.
void run_ranks(const std::vector<std::string>& args, int world_size, int port, const std::string& tag) {
  std::vector<pid_t> pids;
  for (int r = 0; r < world_size; ++r) {
    pids.push_back(test::spawn_hitmm(args, {{"RANK", std::to_string(r)}, {"WORLD_SIZE", std::to_string(world_size)},
                                            {"MASTER_ADDR", "127.0.0.1"}, {"MASTER_PORT", std::to_string(port)},
                                            {"HITMM_NUM_THREADS", "1"}},
                                     temp_path(tag + "_rank" + std::to_string(r)) + ".log"));
    ASSERT_GT(pids.back(), 0);
  }
  for (int r = 0; r < world_size; ++r) {
    const auto log = temp_path(tag + "_rank" + std::to_string(r)) + ".log";
    EXPECT_EQ(test::wait_for(pids[r], 120), 0) << tag << " rank " << r << ":\n" << test::read_log(log);
  }
}

// Without dead-code resets: a reset is a random draw taken when a code's count falls under the
// threshold, and the counts depend on which of two identical codes (reset from the same row) a row
// goes to; GEMMs over 4 and over 8 windows can break that tie differently (seen on an AMD EPYC
// machine), and the trajectories then part at the next draw. The ranks still agree with each other.
std::vector<std::string> tokenizer_args(const std::string& out, int64_t steps) {
  return {"train", "tokenizer", "--config", test::tiny_tokenizer_config(false), "--data", test::tiny_dataset(), "--out", out,
          "--steps", std::to_string(steps), "--batch", "8", "--window", "16", "--warmup", "2", "--lr", "1e-3",
          "--eval-every", "100", "--checkpoint-every", "2", "--seed", "5", "--quiet"};
}

// Within a tenth of one step at the runs' learning rate (1e-3): summing two half-batch gradients
// rounds differently from one whole-batch sum, and AdamW, which scales each weight's step to about
// the learning rate, carries that to ~1e-5 in weights whose gradient terms nearly cancel (seen on
// an AMD EPYC machine). A rank that trained on other rows or skipped the reduction would be off by
// about a step in most weights.
void expect_close_modules(const torch::nn::Module& a, const torch::nn::Module& b, const std::string& what) {
  auto pa = a.named_parameters(), pb = b.named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& p : pa) {
    EXPECT_TRUE(torch::allclose(p.value(), pb[p.key()], 1e-4, 1e-4))
        << what << " " << p.key() << ": max difference " << (p.value() - pb[p.key()]).abs().max().item<double>();
  }
  auto ba = a.named_buffers(), bb = b.named_buffers();
  for (const auto& x : ba) {
    EXPECT_TRUE(torch::allclose(x.value(), bb[x.key()], 1e-4, 1e-5)) << what << " buffer " << x.key();
  }
}

void expect_close_tokenizers(const std::string& a, const std::string& b) {
  auto x = load_tokenizer((fs::path(a) / "tokenizer.ckpt").string());
  auto y = load_tokenizer((fs::path(b) / "tokenizer.ckpt").string());
  expect_close_modules(*x.model, *y.model, "tokenizer");
}

TEST(Distributed, TokenizerTwoProcessesFollowOneProcess) {
  const auto one = temp_path("tok_one"), two = temp_path("tok_two");
  run_ranks(tokenizer_args(one, 6), 1, port_for(2), "tok_one");
  run_ranks(tokenizer_args(two, 6), 2, port_for(3), "tok_two");
  expect_close_tokenizers(one, two);
  EXPECT_TRUE(fs::exists(fs::path(two) / "tokenizer_eval.json"));  // rank 0 wrote its files
}

TEST(Distributed, TokenizerResumesWithAnotherNumberOfRanks) {
  const auto one = temp_path("tok_resume_one"), split = temp_path("tok_resume_split");
  run_ranks(tokenizer_args(one, 6), 1, port_for(4), "resume_one");
  auto first = tokenizer_args(split, 6);
  first.insert(first.end(), {"--stop-after", "3"});
  run_ranks(first, 2, port_for(5), "resume_first");
  auto rest = tokenizer_args(split, 6);
  rest.push_back("--resume");
  run_ranks(rest, 1, port_for(6), "resume_rest");
  expect_close_tokenizers(one, split);
}

TEST(Distributed, TmtTwoProcessesFollowOneProcess) {
  // Without dropout the trajectories agree step by step (dropout draws per rank).
  const auto tmt_config = temp_path("dist_tmt") + ".json", text_config = temp_path("dist_text") + ".json";
  write_file_atomic(tmt_config, R"({"name": "tiny", "latent": 32, "layers": 1, "heads": 2, "ff": 64, "dropout": 0.0})");
  write_file_atomic(text_config, R"({"width": 32, "n_layers": 1, "n_heads": 2, "ffn_width": 64, "dropout": 0.0})");
  const auto one = test::tokenizer_only_model("tmt_one"), two = test::tokenizer_only_model("tmt_two");
  auto args = [&](const std::string& dir) {
    return std::vector<std::string>{"train", "tmt", "--config", tmt_config, "--text-config", text_config, "--data",
                                    test::tiny_dataset(), "--model", dir, "--steps", "5", "--batch", "4", "--warmup",
                                    "2", "--lr", "1e-3", "--seed", "3", "--quiet"};
  };
  run_ranks(args(one), 1, port_for(7), "tmt_one");
  run_ranks(args(two), 2, port_for(8), "tmt_two");
  auto in = [](const std::string& dir, const char* f) { return (fs::path(dir) / f).string(); };
  expect_close_modules(*load_tmt(in(one, "tmt.ckpt")), *load_tmt(in(two, "tmt.ckpt")), "tmt");
  auto ta = BuiltinTextEncoder::load(in(one, "text_encoder.pt")), tb = BuiltinTextEncoder::load(in(two, "text_encoder.pt"));
  expect_close_modules(*ta.network(), *tb.network(), "text encoder");
}

TEST(Distributed, ADeadRankStopsTheOthersWithAClearError) {
  const auto out = temp_path("tok_dead");
  fs::remove_all(out);
  auto args = tokenizer_args(out, 100000);
  args.insert(args.end(), {"--dist-timeout", "20"});
  const int port = port_for(9);
  std::vector<pid_t> pids;
  for (int r = 0; r < 2; ++r) {
    pids.push_back(test::spawn_hitmm(args, {{"RANK", std::to_string(r)}, {"WORLD_SIZE", "2"},
                                            {"MASTER_PORT", std::to_string(port)}, {"HITMM_NUM_THREADS", "1"}},
                                     temp_path("dead_rank" + std::to_string(r)) + ".log"));
  }
  const auto state = fs::path(out) / "tokenizer.state";
  for (int i = 0; i < 1200 && !fs::exists(state); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(state)) << test::read_log(temp_path("dead_rank0") + ".log");
  kill(pids[1], SIGKILL);
  test::wait_for(pids[1], 10);
  const auto start = std::chrono::steady_clock::now();
  const int code = test::wait_for(pids[0], 60);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto log = test::read_log(temp_path("dead_rank0") + ".log");
  EXPECT_EQ(code, 2) << log;
  EXPECT_LT(seconds, 30.0);
  EXPECT_NE(log.find("another rank died"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(state));  // the last checkpoint is kept for a resume
}

TEST(Distributed, AMissingRankIsAnErrorWithinTheTimeout) {
  auto args = tokenizer_args(temp_path("tok_missing"), 4);
  args.insert(args.end(), {"--dist-timeout", "3"});
  const auto log_path = temp_path("missing_rank0") + ".log";
  auto pid = test::spawn_hitmm(args, {{"RANK", "0"}, {"WORLD_SIZE", "2"}, {"MASTER_PORT", std::to_string(port_for(0))}},
                               log_path);
  EXPECT_EQ(test::wait_for(pid, 60), 2);
  const auto log = test::read_log(log_path);
  EXPECT_NE(log.find("connecting to 127.0.0.1"), std::string::npos) << log;
}

}  // namespace
}  // namespace hitmm
