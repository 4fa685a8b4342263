#include "hitmm/train/training_loop.h"

#include <deque>
#include <numeric>

#include <torch/nn/utils/clip_grad.h>

namespace hitmm {

void set_learning_rate(torch::optim::Optimizer& optimizer, double lr) {
  for (auto& group : optimizer.param_groups()) group.options().set_lr(lr);
}

TrainingLoopResult run_training_loop(const TrainingLoop& loop, int64_t first, double seconds_before,
                                     ProcessGroup& group, torch::optim::Optimizer& optimizer,
                                     GradientReducer& reducer, const TrainingHooks& hooks) {
  ProgressBar bar(loop.label, first, loop.schedule.total, loop.unit);
  auto trained_seconds = [&] { return seconds_before + bar.elapsed_seconds(); };
  std::vector<torch::Tensor> parameters;
  for (const auto& g : optimizer.param_groups()) parameters.insert(parameters.end(), g.params().begin(), g.params().end());
  std::deque<double> recent;
  int64_t step = first;
  while (step < loop.last_step) {
    if (agreed_stop(group, loop.max_minutes > 0 && trained_seconds() > loop.max_minutes * 60)) break;
    set_learning_rate(optimizer, loop.schedule.at(step));
    StepLoss loss = hooks.step(step);
    optimizer.zero_grad();
    reducer.arm();
    loss.total.backward();  // this rank's share of the whole batch's loss
    reducer.finish();        // the gradients summed over the ranks
    if (loop.clip_grad_norm > 0) torch::nn::utils::clip_grad_norm_(parameters, loop.clip_grad_norm);
    optimizer.step();
    ++step;
    sum_over_ranks(group, loss.values, loss.average_from);  // every rank calls it
    recent.push_back(loss.values.front().second);
    if (recent.size() > 50) recent.pop_front();
    if (loop.show) {
      bar.update(step, loop.batch_size, loss.values);
    } else {
      bar.count(loop.batch_size);
    }
    if (step % loop.checkpoint_every == 0) hooks.save(step, trained_seconds());
    if (hooks.after_step) hooks.after_step(step, bar);
  }
  if (loop.show) bar.finish();
  hooks.save(step, trained_seconds());
  TrainingLoopResult result;
  result.steps_done = step;
  result.finished = step >= loop.schedule.total;
  result.seconds = trained_seconds();
  result.items_per_second = bar.items_per_second();
  if (!recent.empty()) result.last_loss = std::accumulate(recent.begin(), recent.end(), 0.0) / recent.size();
  return result;
}

}  // namespace hitmm
