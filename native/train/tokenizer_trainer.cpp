#include "hitmm/train/tokenizer_trainer.h"

#include <iostream>
#include <filesystem>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "hitmm/data/batches.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/runtime.h"
#include "hitmm/tokenizer/quantizer.h"
#include "hitmm/tokenizer/tokenizer_checkpoint.h"
#include "hitmm/train/train_data.h"
#include "hitmm/train/training_loop.h"
#include "hitmm/train/training_state.h"

namespace hitmm {

namespace fs = std::filesystem;

namespace {

constexpr const char* state_kind = "hitmm.train.tokenizer";

TokenizerConfig resolve_config(const std::string& config) {
  if (config == "paper" || config == "default") return TokenizerConfig::named(config);
  return TokenizerConfig::from_json(read_file(config, file_limits::config), config);
}

// Everything that must agree between a run and its resume.
nlohmann::json run_identity(const TokenizerTrainOptions& o) {
  return {{"data", o.data},   {"steps", o.steps},         {"batch_size", o.batch_size},
          {"window", o.window}, {"lr", o.lr},             {"warmup", o.warmup},
          {"weight_decay", o.weight_decay}, {"seed", o.seed}};
}

void write_evals(const std::string& path, const std::vector<TokenizerEval>& evals, int64_t step) {
  nlohmann::json j = {{"step", step}, {"evals", nlohmann::json::array()}};
  for (const auto& e : evals) j["evals"].push_back(nlohmann::json::parse(e.to_json()));
  write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace

void TokenizerTrainOptions::validate() const {
  if (data.empty()) throw InvalidArgument("--data: give at least one InterHuman-format folder");
  if (out_dir.empty()) throw InvalidArgument("--out: an output folder is required");
  if (steps < 1) throw InvalidArgument("--steps must be >= 1");
  if (batch_size < 1 || batch_size > 4096) throw InvalidArgument("--batch must be in [1, 4096]");
  if (window < 4 || window % 4 != 0) throw InvalidArgument("--window must be a multiple of 4, >= 4");
  if (eval_every < 1 || checkpoint_every < 1) {
    throw InvalidArgument("--eval-every and --checkpoint-every must be >= 1");
  }
  LrSchedule{lr, warmup, steps}.validate();
  dist.validate();
  batch_shard(batch_size, dist);
}

TokenizerTrainResult train_tokenizer(const TokenizerTrainOptions& options) {
  options.validate();
  init_runtime();
  const TokenizerConfig config = resolve_config(options.config);
  config.validate();
  const auto group = ProcessGroup::connect(options.dist);
  const bool main_rank = group->is_main();
  const Shard shard = batch_shard(options.batch_size, options.dist);
  if (main_rank) fs::create_directories(options.out_dir);
  const std::string state_path = (fs::path(options.out_dir) / "tokenizer.state").string();
  const std::string model_path = (fs::path(options.out_dir) / "tokenizer.ckpt").string();
  const std::string eval_path = (fs::path(options.out_dir) / "tokenizer_eval.json").string();

  InterHumanDataset train = load_training_data(options.data, "train");
  InterHumanDataset test = load_training_data({options.data.front()}, "test");
  std::vector<std::pair<std::string, InterHumanDataset>> extra;
  for (const auto& root : options.eval_data) extra.emplace_back(root, load_training_data({root}, "all"));

  torch::manual_seed(options.seed);  // the initial weights come from libtorch's default generator
  RvqVae model(config);
  if (options.dist.distributed()) model->set_collectives(codebook_collectives(group));
  GradientReducer reducer(group, model->parameters());
  torch::optim::AdamW optimizer(model->parameters(), torch::optim::AdamWOptions(options.lr)
                                                         .betas({0.9, 0.99})
                                                         .weight_decay(options.weight_decay));
  at::Generator generator = seeded_generator(options.seed);
  Normalizer normalizer;
  int64_t step = 0;
  double seconds_before = 0;  // the wall time of the runs this one resumes
  const nlohmann::json identity = run_identity(options);
  if (options.resume) {
    for (const auto& orphan : remove_orphaned_temp_files(options.out_dir)) {
      std::cerr << "removed " << orphan << ", a temporary file of an interrupted run\n";
    }
  }
  if (options.resume && fs::exists(state_path)) {
    auto info = load_training_state(state_path, state_kind, *model, optimizer, generator);
    if (TokenizerConfig::from_json(info.config_json, state_path) != config) {
      throw InvalidArgument(state_path + ": was trained with another config; resume with the same one");
    }
    if (nlohmann::json::parse(info.metadata_json).value("run", nlohmann::json()) != identity) {
      throw InvalidArgument(state_path + ": was trained with other options (" + info.metadata_json +
                            "); resume with the same data, steps, batch, lr, warmup and seed");
    }
    normalizer = Normalizer::from_json(info.normalizer_json, state_path);
    step = info.step;
    seconds_before = info.seconds;
  } else {
    normalizer = train.fit_normalizer(config.feature_space());
  }
  const auto mean = normalizer.mean(), std = normalizer.std();

  BatchOptions batches;
  batches.batch_size = options.batch_size;
  batches.window = options.window;
  batches.seed = options.seed;
  batches.space = config.feature_space();
  batches.rows_begin = shard.begin;
  batches.rows_end = shard.end;
  Prefetcher<WindowBatch> fetch(
      [&](int64_t k) { return make_window_batch(train, normalizer, batches, k); }, step);
  const bool show = main_rank && !options.quiet;
  auto save_state = [&](int64_t steps_done, double seconds) {
    if (!main_rank) return;
    TrainingStateInfo info{state_kind, config.to_json(), normalizer.to_json(),
                           nlohmann::json{{"run", identity}}.dump(), steps_done, seconds};
    save_training_state(state_path, info, *model, optimizer, generator);
  };
  auto evaluate = [&](int64_t max_clips) {
    std::vector<TokenizerEval> evals{evaluate_tokenizer(model, test, normalizer, "test", max_clips)};
    for (auto& [root, data] : extra) evals.push_back(evaluate_tokenizer(model, data, normalizer, root));
    return evals;
  };
  TrainingLoop loop;
  loop.label = "tokenizer";
  loop.unit = "windows";
  loop.schedule = LrSchedule{options.lr, options.warmup, options.steps};
  loop.last_step = options.stop_after >= 0 ? std::min(options.stop_after, options.steps) : options.steps;
  loop.batch_size = options.batch_size;
  loop.checkpoint_every = options.checkpoint_every;
  loop.max_minutes = options.max_minutes;
  loop.show = show;
  TrainingHooks hooks;
  hooks.step = [&](int64_t) {
    WindowBatch batch = fetch.next();
    auto out = model->forward(batch.windows, mean, std, generator);
    return StepLoss{out.losses.total, out.losses.values()};  // this rank's shares
  };
  hooks.save = save_state;
  hooks.after_step = [&](int64_t done, ProgressBar& bar) {
    if (main_rank && done % options.eval_every == 0 && done < options.steps) {
      for (const auto& e : evaluate(options.eval_clips)) bar.note("eval @" + std::to_string(done) + " " + e.summary());
    }
  };

  model->train();
  const TrainingLoopResult done = run_training_loop(loop, step, seconds_before, *group, optimizer, reducer, hooks);
  TokenizerTrainResult result;
  result.steps_done = done.steps_done;
  result.finished = done.finished;
  result.seconds = done.seconds;
  result.windows_per_second = done.items_per_second;
  if (!main_rank) return result;
  result.evals = evaluate(-1);
  write_evals(eval_path, result.evals, result.steps_done);
  nlohmann::json metadata = {{"run", identity}, {"steps_done", result.steps_done}, {"finished", result.finished},
                             {"seconds", result.seconds}};
  save_tokenizer(model_path, model, normalizer.to_json(), metadata.dump());
  return result;
}

}  // namespace hitmm
