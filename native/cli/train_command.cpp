// hitmm train <stage>: trains one stage of the model on InterHuman-format folders.
#include <iostream>

#include "commands.h"
#include "hitmm/train/tokenizer_trainer.h"

namespace hitmm::cli {

namespace {

void add_tokenizer(CLI::App& train) {
  auto o = std::make_shared<TokenizerTrainOptions>();
  auto* cmd = train.add_subcommand("tokenizer", "the RVQ-VAE (stage 1) on single-person windows");
  cmd->add_option("--config", o->config, "paper, default, or a config JSON file")
      ->capture_default_str();
  cmd->add_option("--data", o->data, "InterHuman-format folder(s); their train splits are merged")
      ->required();
  cmd->add_option("--eval-data", o->eval_data, "extra folders evaluated on all their clips (e.g. CMU)");
  cmd->add_option("--out", o->out_dir, "output folder (tokenizer.ckpt, tokenizer.state, eval JSON)")
      ->required();
  cmd->add_option("--steps", o->steps, "training steps (the schedule's length)")->capture_default_str();
  cmd->add_option("--batch", o->batch_size, "windows per step")->capture_default_str();
  cmd->add_option("--window", o->window, "frames per window (multiple of 4)")->capture_default_str();
  cmd->add_option("--lr", o->lr, "peak learning rate")->capture_default_str();
  cmd->add_option("--warmup", o->warmup, "linear warm-up steps")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the data order and the model")->capture_default_str();
  cmd->add_option("--eval-every", o->eval_every, "steps between evaluations")->capture_default_str();
  cmd->add_option("--eval-clips", o->eval_clips, "test clips per periodic evaluation")
      ->capture_default_str();
  cmd->add_option("--checkpoint-every", o->checkpoint_every, "steps between checkpoints")
      ->capture_default_str();
  cmd->add_option("--stop-after", o->stop_after, "stop (with a checkpoint) after this step");
  cmd->add_option("--max-minutes", o->max_minutes, "stop (with a checkpoint) after this wall time");
  cmd->add_flag("--resume", o->resume, "continue from <out>/tokenizer.state when it exists");
  cmd->add_flag("--quiet", o->quiet, "no progress bar");
  cmd->callback([o] {
    run_guarded("train tokenizer", [&] {
      auto result = train_tokenizer(*o);
      std::cout << (result.finished ? "finished" : "stopped") << " at step " << result.steps_done
                << " (" << result.windows_per_second << " windows/s)\n";
      for (const auto& e : result.evals) std::cout << e.summary() << "\n";
    });
  });
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto* train = app.add_subcommand("train", "train a stage of the model");
  train->require_subcommand(1);
  add_tokenizer(*train);
}

}  // namespace hitmm::cli
