// hitmm train <stage>: trains one stage of the model on InterHuman-format folders.
#include <iostream>
#include <map>

#include "commands.h"
#include "hitmm/eval/evaluator_trainer.h"
#include "hitmm/train/generator_trainer.h"
#include "hitmm/train/tokenizer_trainer.h"

namespace hitmm::cli {

namespace {

// --mirror all|sided|none (augment.h's MirrorPolicy; default sided).
void add_mirror_option(CLI::App& cmd, MirrorPolicy& policy) {
  cmd.add_option("--mirror", policy, "which clips are also trained mirrored: sided (those whose captions name a side), all, none")
      ->transform(CLI::CheckedTransformer(std::map<std::string, MirrorPolicy>{
          {"all", MirrorPolicy::all}, {"sided", MirrorPolicy::sided}, {"none", MirrorPolicy::none}}))
      ->default_str("sided");
}

// --rank, --world-size, --master-addr, --master-port, --dist-timeout; unset flags come from the
// torchrun environment variables (RANK, WORLD_SIZE, MASTER_ADDR, MASTER_PORT).
struct DistFlags {
  int64_t rank = -1, world_size = -1, master_port = -1;
  double timeout = -1;
  std::string master_addr;
  DistOptions resolve() const {
    auto d = DistOptions::from_environment();
    if (rank >= 0) d.rank = rank;
    if (world_size >= 0) d.world_size = world_size;
    if (master_port >= 0) d.master_port = master_port;
    if (timeout >= 0) d.timeout_seconds = timeout;
    if (!master_addr.empty()) d.master_addr = master_addr;
    return d;
  }
};

std::shared_ptr<DistFlags> add_dist_flags(CLI::App& cmd) {
  auto f = std::make_shared<DistFlags>();
  cmd.add_option("--rank", f->rank, "this process's rank (default: $RANK, else 0)");
  cmd.add_option("--world-size", f->world_size, "processes in the job (default: $WORLD_SIZE, else 1)");
  cmd.add_option("--master-addr", f->master_addr, "rank 0's address (default: $MASTER_ADDR, else 127.0.0.1)");
  cmd.add_option("--master-port", f->master_port, "rank 0's store port (default: $MASTER_PORT, else 29500)");
  cmd.add_option("--dist-timeout", f->timeout, "seconds before a silent peer is an error (default 120)");
  return f;
}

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
  cmd->add_option("--max-minutes", o->max_minutes, "stop (with a checkpoint) after this training wall time, resumed runs included");
  cmd->add_flag("--resume", o->resume, "continue from <out>/tokenizer.state when it exists");
  cmd->add_flag("--quiet", o->quiet, "no progress bar");
  auto dist = add_dist_flags(*cmd);
  cmd->callback([o, dist] {
    run_guarded("train tokenizer", [&] {
      o->dist = dist->resolve();
      auto result = train_tokenizer(*o);
      if (o->dist.rank != 0) return;
      std::cout << (result.finished ? "finished" : "stopped") << " at step " << result.steps_done
                << " (" << result.windows_per_second << " windows/s)\n";
      for (const auto& e : result.evals) std::cout << e.summary() << "\n";
    });
  });
}

void add_generator_stage(CLI::App& train, GeneratorStage stage, const std::string& help) {
  auto o = std::make_shared<GeneratorTrainOptions>();
  o->stage = stage;
  auto* cmd = train.add_subcommand(stage_name(stage), help);
  if (stage != GeneratorStage::length) {
    cmd->add_option("--config", o->config, "paper, default, or a config JSON file")->capture_default_str();
  }
  cmd->add_option("--data", o->data, "InterHuman-format folder(s); their train splits are merged")->required();
  cmd->add_option("--model", o->model_dir, "the model folder: reads tokenizer.ckpt, writes this stage")->required();
  cmd->add_option("--steps", o->steps, "training steps (the schedule's length)")->capture_default_str();
  cmd->add_option("--batch", o->batch_size, "sequences per step")->capture_default_str();
  cmd->add_option("--lr", o->lr, "peak learning rate")->capture_default_str();
  cmd->add_option("--warmup", o->warmup, "linear warm-up steps")->capture_default_str();
  cmd->add_option("--weight-decay", o->weight_decay, "AdamW weight decay")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the data order, masks and weights")->capture_default_str();
  cmd->add_option("--checkpoint-every", o->checkpoint_every, "steps between checkpoints")->capture_default_str();
  cmd->add_option("--stop-after", o->stop_after, "stop (with a checkpoint) after this step");
  cmd->add_option("--max-minutes", o->max_minutes, "stop (with a checkpoint) after this training wall time, resumed runs included");
  cmd->add_option("--crop-tokens", o->crop_tokens, "tmt/trt: train on windows of at most this many tokens per person (0 = whole clips)")
      ->capture_default_str();
  if (stage == GeneratorStage::tmt) {
    cmd->add_flag("--step-unroll", o->step_unroll, "also train on remasked first-pass predictions (2x the cost)");
    cmd->add_flag("--freeze-text", o->freeze_text, "with --init: keep its text encoder, so its other stages stay valid");
    cmd->add_option("--region-masks", o->region_masks,
                    "share of samples masked only inside a time region, as edits are (0 to 1)")
        ->capture_default_str();
    cmd->add_option("--reaction-masks", o->reaction_masks,
                    "share of samples masking one person's whole timeline, as reactions do (0 to 1, with --region-masks at most 1)")
        ->capture_default_str();
    cmd->add_option("--splice-masks", o->splice_masks,
                    "share of samples that follow or precede another sample's tokens, masked in their own part, "
                    "as a sequence's next segment or an edit with a new text is (0 to 1)")
        ->capture_default_str();
    cmd->add_option("--partner-swaps", o->partner_swaps,
                    "share of samples whose other person comes from another sample, a stretch of one person masked, "
                    "as a one-person edit with a new text meets a partner doing another kind (0 to 1)")
        ->capture_default_str();
  }
  add_mirror_option(*cmd, o->mirror);
  cmd->add_option("--note", o->recipe_note, "free text kept in the model's recipe");
  cmd->add_flag("--resume", o->resume, "continue from <model>/<stage>.state when it exists");
  cmd->add_flag("--quiet", o->quiet, "no progress bar");
  cmd->add_option("--text-config", o->text_config, "tmt: the built-in text encoder's config JSON (default sizes)");
  cmd->add_option("--init", o->init_from, "start from this model folder's weights of the stage (its architecture too)");
  auto dist = add_dist_flags(*cmd);
  cmd->callback([o, dist] {
    run_guarded("train " + stage_name(o->stage), [&] {
      o->dist = dist->resolve();
      auto r = train_generator_stage(*o);
      if (o->dist.rank != 0) return;
      std::cout << (r.finished ? "finished" : "stopped") << " at step " << r.steps_done << " ("
                << r.sequences_per_second << " sequences/s), loss " << r.last_loss << "\n";
    });
  });
}

void add_evaluator(CLI::App& train) {
  auto o = std::make_shared<EvaluatorTrainOptions>();
  auto* cmd = train.add_subcommand("evaluator", "the contrastive motion/text evaluator that `hitmm eval` grades with");
  cmd->add_option("--data", o->data, "InterHuman-format folder(s); their train splits are merged")->required();
  cmd->add_option("--out", o->out, "the evaluator file to write (e.g. <model>/evaluator.ckpt)")->required();
  cmd->add_option("--steps", o->steps, "training steps")->capture_default_str();
  cmd->add_option("--batch", o->batch_size, "pairs per step")->capture_default_str();
  cmd->add_option("--lr", o->lr, "peak learning rate")->capture_default_str();
  cmd->add_option("--warmup", o->warmup, "linear warm-up steps")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the weights and the data order")->capture_default_str();
  cmd->add_option("--width", o->config.width, "GRU and convolution width")->capture_default_str();
  cmd->add_option("--max-minutes", o->max_minutes, "stop (and save) after this wall time");
  add_mirror_option(*cmd, o->mirror);
  cmd->add_flag("--quiet", o->quiet, "no progress lines");
  cmd->callback([o] {
    run_guarded("train evaluator", [&] {
      auto r = train_evaluator(*o);
      std::cout << "trained " << r.steps << " steps in " << r.seconds << " s, loss " << r.final_loss
                << "; ground-truth R-precision on " << r.test_clips << " test clips (batch 32): top-1 "
                << r.test_top[0] << ", top-3 " << r.test_top[2] << "\n";
    });
  });
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto* train = app.add_subcommand("train", "train a stage of the model");
  train->require_subcommand(1);
  add_tokenizer(*train);
  add_generator_stage(*train, GeneratorStage::tmt, "the Temporal Masked Transformer and the text encoder (stage 2)");
  add_generator_stage(*train, GeneratorStage::trt, "the Temporal Residual Transformer (stage 3)");
  add_generator_stage(*train, GeneratorStage::length, "the length and placement estimators");
  add_evaluator(*train);
}

}  // namespace hitmm::cli
