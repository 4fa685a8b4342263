// The one training loop every stage runs (tokenizer, TMT, TRT, length and placement estimators,
// evaluator). A stage gives it the loss of each step and the way to save its state; the loop owns
// the rest: the learning-rate schedule, backward with the gradients summed over the ranks,
// gradient clipping, the optimizer step, the losses summed over the ranks for the progress bar,
// a checkpoint every `checkpoint_every` steps and at the end, and the stop every rank agrees on
// (the wall-time budget, counted across resumed runs).
//
//   TrainingLoop loop{...};
//   auto done = run_training_loop(loop, resumed_step, resumed_seconds, *group, optimizer, reducer,
//                                 {[&](int64_t step) { return StepLoss{...}; },
//                                  [&](int64_t step, double seconds) { save_state(step, seconds); }});
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <torch/optim/optimizer.h>

#include "hitmm/train/distributed.h"
#include "hitmm/train/lr_schedule.h"
#include "hitmm/train/progress.h"

namespace hitmm {

struct TrainingLoop {
  std::string label;            // the progress bar's name ("tokenizer", "tmt", ...)
  std::string unit;             // what the throughput counts ("windows", "sequences", "pairs")
  LrSchedule schedule;          // its total is the whole schedule's step count
  int64_t last_step = 0;        // stop before this step (--stop-after), at most schedule.total
  int64_t batch_size = 1;       // items per step, the whole batch over all ranks
  int64_t checkpoint_every = 500;
  double max_minutes = -1;      // stop (after a checkpoint) past this training wall time; <= 0: none
  double clip_grad_norm = 0;    // max gradient norm; 0: no clipping
  bool show = true;             // draw the progress bar (rank 0, not quiet)
};

struct StepLoss {
  at::Tensor total;             // this rank's share of the batch's loss: backward runs on it
  std::vector<std::pair<std::string, double>> values;  // the progress bar's figures, total first
  size_t average_from = SIZE_MAX;  // values from this index on are per-rank means, the rest shares
};

struct TrainingHooks {
  std::function<StepLoss(int64_t step)> step;                   // the loss of step `step` (from 0)
  std::function<void(int64_t steps_done, double seconds)> save;  // the stage's resumable state
  std::function<void(int64_t steps_done, ProgressBar& bar)> after_step;  // optional (e.g. evals)
};

struct TrainingLoopResult {
  int64_t steps_done = 0;
  bool finished = false;        // the whole schedule is done
  double seconds = 0.0;         // training wall time, resumed runs included
  double items_per_second = 0.0;
  double last_loss = 0.0;       // mean of the last 50 steps' first value
};

// Runs steps [first, loop.last_step) and saves at the end; seconds_before: the wall time of the
// runs this one resumes.
TrainingLoopResult run_training_loop(const TrainingLoop& loop, int64_t first, double seconds_before,
                                     ProcessGroup& group, torch::optim::Optimizer& optimizer,
                                     GradientReducer& reducer, const TrainingHooks& hooks);

// Sets every parameter group's learning rate.
void set_learning_rate(torch::optim::Optimizer& optimizer, double lr);

}  // namespace hitmm
