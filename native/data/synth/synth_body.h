// One synthetic person: proportions, a footstep plan, animation channels, and the realisation
// of all of it into 22 joint positions per frame (forward kinematics for the trunk, analytic
// two-bone IK for arms and legs, planted feet).
#pragma once
#include <array>
#include <functional>
#include <vector>

#include "synth_curve.h"
#include "synth_math.h"

namespace hitmm::synth {

using Pose = std::array<V3, 22>;  // joint positions of one frame, metres, world
constexpr int kLeft = 0;
constexpr int kRight = 1;
inline double side_sign(int side) { return side == kLeft ? 1.0 : -1.0; }  // left is +X

struct Body {
  std::array<V3, 22> offsets;  // rest offsets from the parent, metres (default directions)
  double scale = 1.0;          // overall size relative to the default skeleton
  double arm_length = 0.5;     // shoulder -> elbow -> wrist
  double leg_length = 0.8;     // hip -> knee -> ankle
  double ankle_rest_y = 0.07;  // ankle height with the foot flat
  double stance_half_width = 0.09;
  double pelvis_rest_y = 0.95;
  // Rest-pose position of joint j relative to the standing root (pelvis at y = pelvis_rest_y).
  V3 rest(int j) const;
};
// Overall scale x0.88-1.12 with small per-limb variation; every bone stays within x0.86-1.14.
Body make_body(Rng& rng);

struct Step {
  int foot;          // kLeft or kRight
  double t0, t1;     // swing start and landing, frames
  V3 to;             // ankle landing position (y ignored)
  double yaw;        // foot yaw after landing
  double lift;       // peak ankle lift, metres
};

// How a person walks: step length, swing and double-support frames, lift, turn per step.
struct Gait {
  double step = 0.55;
  double swing = 13;
  double support = 4;
  double lift = 0.10;
  double max_turn = 0.75;
  static Gait walk(Rng& rng, double speed = 1.0);
  static Gait run(Rng& rng);
  static Gait shuffle(Rng& rng);
};

// A hand channel: a target relative to the shoulder in the chest frame, in arm lengths
// (out, up, forward; "out" is away from the body's midline), blended toward a world target.
struct Arm {
  Curve out{0.10}, up{-0.93}, fwd{0.06};
  Curve pole_out{0.35}, pole_up{-0.1}, pole_fwd{-1.0};
  Curve world_w{0.0};
  Curve swing{1.0};  // how much the hand swings with the gait
  std::function<V3(int)> world;
};

// A foot channel: blends the planted/stepping ankle toward a target relative to the root
// (out, up, forward in metres), e.g. for a kick.
struct FootLift {
  Curve w{0.0};
  Curve out{0.0}, up{0.0}, fwd{0.0};
  Curve pitch{0.0};
};

struct Person {
  Body body;
  int frames = 0;
  // Stance at frame 0.
  V3 start;             // root position on the ground
  double start_yaw = 0;
  std::vector<Step> steps;
  // Where the plan stands after its last step (used to chain walks).
  V3 stance[2];
  double stance_yaw = 0;
  double plan_end = 0;

  Curve bend{0.0};     // trunk pitch, radians (positive bends forward)
  Curve side{0.0};     // trunk roll, radians
  Curve twist{0.0};    // trunk yaw relative to the feet, radians
  Curve crouch{0.0};   // pelvis lowered, metres
  Curve shift_fwd{0.0}, shift_lat{0.0};  // pelvis moved relative to the feet, metres
  Curve neck_pitch{0.0}, neck_yaw{0.0};
  Curve look_w{0.6};   // how much the head turns toward look_at
  double lean = 0;       // constant trunk pitch added to bend (an emotion's posture), radians
  double head_down = 0;  // constant neck pitch added to neck_pitch, radians
  std::function<V3(int)> look_at;
  Curve arm_swing_gain{0.45};
  std::array<Arm, 2> arms;
  std::array<FootLift, 2> feet;
  double breath_phase = 0, sway_phase = 0, breath_rate = 0.25, sway_amp = 0.012;

  // Phase 1 results.
  std::vector<V3> ankle[2];
  std::vector<double> foot_yaw[2];
  std::vector<bool> planted[2];
  std::vector<V3> root;      // ground point under the pelvis
  std::vector<double> yaw;   // facing of the feet
  // Phase 2 result.
  std::vector<Pose> joints;

  void place(V3 root_position, double facing_yaw);
  V3 forward(double t) const { return yaw_forward(yaw_at(t)); }
  double yaw_at(double t) const;
  V3 root_at(double t) const;
};

// Steps from the current stance to a stance centred on `centre` facing `yaw`, from frame t0.
// Returns the frame at which the last foot lands (t0 when no step is needed).
double walk_to(Person& p, double t0, V3 centre, double yaw, const Gait& gait);

// Phase 1: feet, root and facing for frames [0, p.frames).
void plan_locomotion(Person& p);
// Phase 2: joint positions for every frame (needs phase 1 of every person a world target uses).
void realise(Person& p);

// Analytic two-bone IK: from `base`, with segment lengths l1 and l2, the middle joint bent
// toward `pole`; the end is the target, pulled in to the reachable range when needed.
void two_bone_ik(V3 base, V3 target, double l1, double l2, V3 pole, V3& middle, V3& end);

}  // namespace hitmm::synth
