// The interaction kinds: each script fills a Scene (timing, steps, arm and trunk channels,
// contacts and the facts the captions need), from the scene's random generator only.
#pragma once
#include <string>
#include <vector>

#include "synth_scene.h"

namespace hitmm::synth {

// An arm pose relative to the shoulder in the chest frame, in arm lengths (see Arm).
struct ArmPose {
  double out, up, fwd;
  double pole_out, pole_up, pole_fwd;
};
namespace pose {
constexpr ArmPose guard{-0.18, 0.35, 0.55, 0.4, -1.0, -0.1};
constexpr ArmPose wave{0.45, 0.72, 0.25, 1.0, -0.8, -0.2};
constexpr ArmPose reach{0.05, -0.55, 0.55, 0.5, -1.0, -0.3};
constexpr ArmPose high{0.3, 0.75, 0.4, 0.8, -0.6, -0.2};
constexpr ArmPose fist{0.0, -0.35, 0.6, 0.5, -1.0, -0.2};
constexpr ArmPose block{-0.05, 0.55, 0.45, 1.0, -0.4, 0.0};
constexpr ArmPose flail{0.65, -0.15, 0.3, 0.2, -1.0, -0.6};
constexpr ArmPose protect{-0.15, -0.45, 0.6, 0.6, -1.0, 0.0};
constexpr ArmPose chest{-0.3, -0.55, 0.45, 0.6, -1.0, -0.2};
constexpr ArmPose open{0.6, -0.25, 0.5, 0.6, 0.2, -0.6};
constexpr ArmPose run{0.08, -0.6, 0.4, 0.2, -0.3, -1.0};
constexpr ArmPose clasp{-0.18, -0.8, 0.35, 0.6, -0.6, -0.6};
}  // namespace pose

// The arm's own rest pose (its channels' initial values).
ArmPose rest_pose(const Arm& arm);
// Eases an arm's channels to a pose over [t0, t1].
void arm_to(Arm& arm, double t0, double t1, const ArmPose& p);
// Eases the arm onto / off its world target over [t0, t1].
void grab(Arm& arm, double t0, double t1);
void let_go(Arm& arm, double t0, double t1);
// A hand-meeting point between the two persons' current rest shoulders, at a fixed height.
V3 live_meeting_point(const Scene& s, int side_a, int side_b, double height, int t);
// Looks blend from the default (the other's head) toward `target` on the window's ramps.
void look_toward(Person& p, const Person& other, V3 target, double t0, double t1, double t2, double t3);
// After a fight exchange: both persons ease their arms to rest and stand up out of the crouch
// from `relax` on (the passive one 3 frames later); the action ends 20 frames after it.
void relax_after_exchange(Scene& s, double relax);
// The smallest distance between the two roots over the planned motion (plans copies).
double min_root_distance(const Scene& s, int frames);

inline int wrist_joint(int side) { return side == kLeft ? 20 : 21; }
inline int elbow_joint(int side) { return side == kLeft ? 18 : 19; }
inline int shoulder_joint(int side) { return side == kLeft ? 16 : 17; }
inline V3 stance_centre(const Person& p) { return (p.stance[0] + p.stance[1]) * 0.5; }
// Places b beside a (both facing +Z): on a's left when `side` is kLeft, `gap` between the roots.
void side_by_side(Scene& s, int side, double gap);
// A vertical jump from frame t0 (dip, take-off, flight, landing); returns the frame it settles.
double jump(Person& p, double t0, double height);
// A punch of `side` from `att` at `def`'s head from frame tp, stopping short when `blocked`.
struct Strike {
  double hit = 0, back = 0;  // the fist arrives at `fist` on frame hit, starts back on frame back
  double done = 0;           // the frame the fist is back
  V3 fist;                   // where it stops (world)
};
Strike strike(Person& att, const Person& def, int side, double tp, bool blocked, Rng& r);
// The defender's hand of `def_side` meets the blocked fist of `att_side` from frame `from`, holds
// it until the fist goes back, and the contact is recorded (person 1's wrist first).
void block_fist(Scene& s, Person& def, int def_side, int att_side, const Strike& hit, double from);

void kind_handshake(Scene& s);
void kind_hug(Scene& s);
void kind_wave(Scene& s);
void kind_high_five(Scene& s);
void kind_fist_bump(Scene& s);
void kind_bow(Scene& s);
void kind_push(Scene& s);
void kind_punch(Scene& s);
void kind_kick(Scene& s);
void kind_pull(Scene& s);
void kind_walk_toward(Scene& s);
void kind_give(Scene& s);
void kind_dance(Scene& s);
void kind_chase(Scene& s);
void kind_pat_shoulder(Scene& s);
void kind_point(Scene& s);
void kind_converse(Scene& s);
void kind_quarrel(Scene& s);
void kind_comfort(Scene& s);
void kind_arm_in_arm(Scene& s);
void kind_side_by_side(Scene& s);
void kind_pull_elbow(Scene& s);
void kind_lead_by_hand(Scene& s);
void kind_waltz(Scene& s);
void kind_help_up(Scene& s);
void kind_bow_together(Scene& s);
void kind_salute(Scene& s);
void kind_pat_a_cake(Scene& s);
void kind_fight(Scene& s);
void kind_bump(Scene& s);
void kind_pass_by(Scene& s);
void kind_celebrate(Scene& s);
void kind_tag(Scene& s);

}  // namespace hitmm::synth
