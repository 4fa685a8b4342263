// Walking up before an action. The tokens are root-relative: a text's motion made from kept
// context (a sequence's next segment, an edit's region) happens wherever the persons stand, while
// the text's own generation starts them at its kind's distance (a push about 0.5 m apart). Where
// the persons stand farther apart than that, or face otherwise, the motion is first made alone,
// placed where they stand (turned and moved as a whole), and the frames before it are regenerated
// as a walk toward each other, the frames before and after the walk kept (sequence.h,
// Pipeline::edit; an edit of one person walks that person alone).
#pragma once
#include <cstdint>

namespace hitmm {

class Pipeline;

constexpr double approach_margin_m = 0.5;  // a farther gap than the text's own start is walked
constexpr double approach_speed_m_s = 0.8;  // the frames the approach gets per metre each walks
constexpr double approach_speed_alone_m_s = 1.2;  // the same when one person walks the whole gap
constexpr double approach_turn_rad = 1.0472;  // 60 degrees: a person facing otherwise turns first
constexpr double approach_turn_seconds = 1.0;  // the shortest approach for a turn
constexpr const char* approach_text = "two people walk toward each other";  // both walk
constexpr const char* approach_text_first = "the first person walks toward the second";  // one walks

// The frames of the approach a stretch of `frames` frames begins with when its persons stand
// gap_m farther apart than its text's own generation starts them, and one of them faces turn_rad
// otherwise (relative to the other) than there: 0 within approach_margin_m and approach_turn_rad,
// or when the stretch has no whole token to spare beyond the model's shortest length; else the
// whole tokens covering half the gap at approach_speed_m_s when both walk, the whole gap at
// approach_speed_alone_m_s when one walks (at least
// approach_turn_seconds for a turn), at most that spare.
int64_t approach_frames(const Pipeline& pipeline, double gap_m, double turn_rad, int64_t frames,
                        bool both_walk = true);

}  // namespace hitmm
