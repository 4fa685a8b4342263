#include "hitmm/sample/approach.h"

#include <algorithm>
#include <cmath>

#include "hitmm/sample/pipeline.h"

namespace hitmm {

int64_t approach_frames(const Pipeline& pipeline, double gap_m, double turn_rad, int64_t frames, bool both_walk) {
  const bool walk_up = gap_m > approach_margin_m, turn = std::abs(turn_rad) > approach_turn_rad;
  if (!walk_up && !turn) return 0;
  const int64_t ds = pipeline.frames_per_token();
  const double seconds = both_walk ? 0.5 * gap_m / approach_speed_m_s : gap_m / approach_speed_alone_m_s;
  const auto walk = static_cast<int64_t>(
      std::ceil(std::max(walk_up ? seconds : 0.0, turn ? approach_turn_seconds : 0.0) * pipeline.fps()));
  const int64_t room = (frames - pipeline.min_frames()) / ds * ds;  // the text keeps its shortest length
  const int64_t approach = std::min(room, (walk + ds - 1) / ds * ds);
  return approach >= ds ? approach : 0;
}

}  // namespace hitmm
