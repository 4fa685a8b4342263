// Learning-rate schedule: linear warm-up over `warmup` steps, then cosine decay to
// base * min_ratio at `total` steps.
#pragma once
#include <cstdint>

namespace hitmm {

struct LrSchedule {
  double base = 2e-4;
  int64_t warmup = 500;
  int64_t total = 10000;
  double min_ratio = 0.05;

  void validate() const;
  double at(int64_t step) const;  // step counted from 0
};

}  // namespace hitmm
