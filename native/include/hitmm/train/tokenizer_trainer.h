// `hitmm train tokenizer`: trains the RVQ-VAE on single-person windows of InterHuman-format data,
// with warm-up + cosine lr, periodic evaluation, atomic checkpoints and exact resume.
//
// Outputs in out_dir:
//   tokenizer.ckpt        the trained model (hitmm/tokenizer/tokenizer_checkpoint.h)
//   tokenizer.state       the resumable training state (hitmm/train/training_state.h)
//   tokenizer_eval.json   the last evaluation (MPJPE, usage, perplexity per eval set)
// A run stopped (stop_after, max_minutes, or killed) and resumed from its last state ends with the
// same weights as an uninterrupted run with the same seed and options.
// Data-parallel (dist.world_size > 1, train/distributed.h): every rank makes its share of each
// batch, gradients and codebook statistics are summed over the ranks, rank 0 alone evaluates and
// writes files; a run may resume with another number of ranks.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "hitmm/train/distributed.h"
#include "hitmm/train/tokenizer_eval.h"

namespace hitmm {

struct TokenizerTrainOptions {
  std::string config = "default";          // a named config, or a path to a config JSON file
  std::vector<std::string> data;           // training folders (their train splits are merged)
  std::vector<std::string> eval_data;      // extra evaluation folders (all their clips)
  std::string out_dir;
  int64_t steps = 20000;                   // the schedule's length
  int64_t batch_size = 64;
  int64_t window = 64;
  double lr = 2e-4;
  int64_t warmup = 1000;
  double weight_decay = 0.0;
  uint64_t seed = 1;
  int64_t eval_every = 1000;
  int64_t eval_clips = 200;                // test clips used by the periodic evaluations
  int64_t checkpoint_every = 500;
  int64_t stop_after = -1;                 // stop (with a checkpoint) after this step; -1: at steps
  double max_minutes = -1;                 // stop (with a checkpoint) after this training wall time,
                                           // resumed runs included
  bool resume = false;
  bool quiet = false;                      // no progress bar
  DistOptions dist;                        // one process unless world_size > 1
  void validate() const;
};

struct TokenizerTrainResult {
  int64_t steps_done = 0;
  bool finished = false;                   // reached `steps`
  double windows_per_second = 0.0;
  double seconds = 0.0;                    // training wall time, resumed runs included
  std::vector<TokenizerEval> evals;        // the final evaluation of every eval set
};

TokenizerTrainResult train_tokenizer(const TokenizerTrainOptions& options);

}  // namespace hitmm
