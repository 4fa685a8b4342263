#include "hitmm/train/lr_schedule.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hitmm/core/errors.h"

namespace hitmm {

void LrSchedule::validate() const {
  if (!(base > 0)) throw InvalidArgument("lr must be > 0");
  if (warmup < 0) throw InvalidArgument("warmup must be >= 0");
  if (total < 1) throw InvalidArgument("steps must be >= 1");
  if (!(min_ratio >= 0 && min_ratio <= 1)) throw InvalidArgument("min_ratio must be in [0, 1]");
}

double LrSchedule::at(int64_t step) const {
  if (step < warmup) return base * static_cast<double>(step + 1) / static_cast<double>(warmup);
  const double span = static_cast<double>(std::max<int64_t>(total - warmup, 1));
  const double progress = std::clamp(static_cast<double>(step - warmup) / span, 0.0, 1.0);
  const double cosine = 0.5 * (1.0 + std::cos(M_PI * progress));
  return base * (min_ratio + (1.0 - min_ratio) * cosine);
}

}  // namespace hitmm
