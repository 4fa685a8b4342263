// A training progress bar on stderr: step / total, named losses, throughput and ETA. On a terminal
// it redraws one line; otherwise (logs, CI) it prints a line every `log_every` steps.
#pragma once
#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hitmm {

class ProgressBar {
 public:
  // total: steps to run in all; first: the step the run starts at (after a resume);
  // unit: what throughput counts ("windows", "sequences").
  ProgressBar(std::string label, int64_t first, int64_t total, std::string unit, int64_t log_every = 50);
  // After finishing step `step` (1-based count of steps done), having processed `items` items.
  void update(int64_t step, int64_t items, const std::vector<std::pair<std::string, double>>& values);
  // Counts items for items_per_second() without drawing (a quiet run, or a rank other than 0).
  void count(int64_t items) { items_ += items; }
  // A message on its own line (the bar is redrawn after it).
  void note(const std::string& message);
  void finish();
  double items_per_second() const;
  double elapsed_seconds() const;

 private:
  std::string line(int64_t step, const std::vector<std::pair<std::string, double>>& values) const;
  std::string label_, unit_;
  int64_t first_, total_, log_every_;
  int64_t items_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

// "1h02m", "3m05s", "12s".
std::string format_duration(double seconds);

}  // namespace hitmm
