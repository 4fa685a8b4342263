// Rough play: push (the other staggers back), punch (blocked or dodged), kick (the other steps back).
#include "hitmm/motion/skeleton.h"
#include "synth_kinds.h"

namespace hitmm::synth {

void kind_push(Scene& s) {
  Rng& r = s.rng;
  s.first_realised = 1;
  s.facts.variant = chance(r, 0.65) ? 0 : 1;  // 0: both hands, 1: one hand
  s.facts.hand = s.facts.variant == 1 ? (chance(r, 0.7) ? kRight : kLeft) : -1;
  const double d = uniform(r, 0.5, 0.6) * 0.5 * (s.a.body.scale + s.b.body.scale);
  const bool far = chance(r, 0.5);
  s.facts.distance = far ? 1 : -1;
  s.face_to_face(d + (far ? uniform(r, 0.8, 2.0) : 0.0), far ? 0.25 : 0.1);
  const double stand = s.approach(uniform(r, 8, 20), d);
  const double ta = stand + uniform(r, 0, 8), ready = ta + uniform(r, 8, 12);
  const double impact = ready + uniform(r, 5, 8);
  const Person* b = &s.b;
  for (int side = 0; side < 2; ++side) {
    if (s.facts.variant == 1 && side != s.facts.hand) continue;
    Arm& arm = s.a.arms[side];
    const double lateral = s.facts.variant == 1 ? 0.0 : 0.11;
    // a's left hand lands on b's right side of the chest.
    arm.world = [b, side, lateral](int t) {
      const double yaw = b->yaw_at(t);
      return b->joints[t][spine3] + yaw_forward(yaw) * (0.12 * b->body.scale) +
             yaw_left(yaw) * (-side_sign(side) * lateral) + V3{0, -0.06, 0};
    };
    arm_to(arm, ta, ready, ArmPose{0.15, -0.3, 0.45, 0.8, -1.0, -0.2});
    grab(arm, ready, impact);
    s.add_contact(wrist_joint(side), spine3, impact, impact + 3);
    let_go(arm, impact + 3, impact + uniform(r, 12, 18));
    arm_to(arm, impact + 6, impact + 26, rest_pose(arm));
  }
  s.a.bend.pulse(ready - 4, impact, impact + 4, impact + 22, s.amp(0.14, 0.3));
  // b: the push throws the trunk back and the arms out, then quick steps back to catch balance.
  const double back = s.amp(0.35, 1.0);
  const V3 cb = (s.b.stance[0] + s.b.stance[1]) * 0.5;
  Gait g = Gait::shuffle(r);
  g.step = uniform(r, 0.28, 0.36);
  g.swing = uniform(r, 8, 10);
  const double settle = walk_to(s.b, impact + 2, cb - yaw_forward(s.b.stance_yaw) * back, s.b.stance_yaw, g);
  s.b.bend.pulse(impact, impact + 5, impact + 12, settle + 10, -uniform(r, 0.18, 0.3));
  s.b.look_w.pulse(impact, impact + 4, settle, settle + 10, 0.2);
  s.b.neck_pitch.pulse(impact, impact + 4, impact + 10, settle + 8, -0.2);
  for (int side = 0; side < 2; ++side) {
    Arm& arm = s.b.arms[side];
    arm_to(arm, impact + 1, impact + 7, pose::flail);
    arm_to(arm, settle - 4, settle + 14, rest_pose(arm));
  }
  s.end = settle + 20;
}

void kind_punch(Scene& s) {
  Rng& r = s.rng;
  s.facts.hand = chance(r, 0.7) ? kRight : kLeft;
  s.facts.variant = chance(r, 0.5) ? 0 : 1 + uniform_int(r, 0, 2);  // 0 block; 1 lean back, 2 aside, 3 duck
  const double d = uniform(r, 0.62, 0.72) * 0.5 * (s.a.body.scale + s.b.body.scale);
  const bool far = chance(r, 0.3);
  s.facts.distance = far ? 1 : -1;
  s.face_to_face(d + (far ? uniform(r, 0.5, 1.5) : 0.0), 0.1);
  const double stand = s.approach(uniform(r, 6, 15), d);
  // a raises the guard and punches; b's guard comes up only in reaction.
  const double tg = stand + uniform(r, 0, 6);
  for (int side = 0; side < 2; ++side) arm_to(s.a.arms[side], tg, tg + uniform(r, 9, 13), pose::guard);
  s.a.crouch.move(tg, tg + 12, uniform(r, 0.02, 0.05));
  const int side = s.facts.hand;
  const bool block = s.facts.variant == 0;
  const int punches = s.count(3);
  // b: the incoming fist comes at b's side opposite to a's hand.
  const int near = 1 - side;
  double tp = tg + uniform(r, 16, 28), back = tp;
  const double tr0 = s.react(tp, 2, 5);
  for (int k = 0; k < 2; ++k) arm_to(s.b.arms[k], tr0, tr0 + 7, k == near && block ? pose::block : pose::guard);
  s.b.crouch.move(tr0, tr0 + 10, uniform(r, 0.02, 0.05));
  for (int n = 0; n < punches; ++n) {
    const double tr = n == 0 ? tr0 : s.react(tp, 2, 5);
    const Strike hit = strike(s.a, s.b, side, tp, block, r);
    back = hit.done - 12;
    if (block) block_fist(s, s.b, near, side, hit, tr);
    s.a.bend.pulse(tp, tp + 6, back, back + 10, s.amp(0.04, 0.16));
    if (block) {
      s.b.bend.pulse(tr, tr + 5, back, back + 8, 0.08);
      s.b.neck_pitch.pulse(tr, tr + 5, back, back + 8, 0.15);
    } else if (s.facts.variant == 1) {
      s.b.bend.pulse(tr, tr + 6, back + 2, back + 12, -uniform(r, 0.25, 0.35));
      s.b.shift_fwd.pulse(tr, tr + 6, back + 2, back + 12, -0.06);
    } else if (s.facts.variant == 2) {
      const double lean = (near == kLeft ? 1.0 : -1.0) * uniform(r, 0.22, 0.32);
      s.b.side.pulse(tr, tr + 6, back + 2, back + 12, lean);
      s.b.shift_lat.pulse(tr, tr + 6, back + 2, back + 12, -side_sign(near) * 0.06);
    } else {
      s.b.crouch.pulse(tr, tr + 6, back + 2, back + 14, uniform(r, 0.16, 0.22));
      s.b.bend.pulse(tr, tr + 6, back + 2, back + 14, uniform(r, 0.3, 0.4));
      s.b.look_w.pulse(tr, tr + 6, back + 2, back + 14, 0.3);
    }
    tp = back + uniform(r, 14, 22);
  }
  if (block) arm_to(s.b.arms[near], back + 4, back + 14, pose::guard);
  const double relax = back + uniform(r, 20, 35);
  relax_after_exchange(s, relax);
}

void kind_kick(Scene& s) {
  Rng& r = s.rng;
  s.facts.leg = chance(r, 0.5) ? kRight : kLeft;
  const int leg = s.facts.leg, support = 1 - leg;
  const double d = uniform(r, 1.05, 1.2) * 0.5 * (s.a.body.scale + s.b.body.scale);
  const bool far = chance(r, 0.3);
  s.facts.distance = far ? 1 : -1;
  s.face_to_face(d + (far ? uniform(r, 0.6, 1.5) : 0.0), 0.1);
  const double stand = s.approach(uniform(r, 6, 15), d);
  const double tk = stand + uniform(r, 2, 12);
  Person& a = s.a;
  const double L = a.body.leg_length;
  // Weight onto the support leg, chamber the knee, extend, retract, put the foot back.
  a.shift_lat.pulse(tk, tk + 8, tk + 40, tk + 50, side_sign(support) * 0.07 * a.body.scale);
  a.side.pulse(tk, tk + 8, tk + 40, tk + 50, side_sign(support) * -0.05);
  FootLift& f = a.feet[leg];
  f.out = Curve(a.body.stance_half_width);
  const double chamber = tk + 8, extend = chamber + uniform(r, 7, 10), hold = extend + uniform(r, 2, 5);
  const double retract = hold + uniform(r, 7, 10), down = retract + uniform(r, 8, 12);
  f.w.move(chamber - 2, chamber + 6, 1.0);
  f.up.move(chamber - 2, chamber + 6, 0.42 * L);
  f.fwd.move(chamber - 2, chamber + 6, 0.2 * L);
  f.up.move(chamber + 6, extend, s.amp(0.45, 0.85) * L);
  f.fwd.move(chamber + 6, extend, uniform(r, 0.72, 0.82) * L);
  f.pitch.move(chamber + 6, extend, uniform(r, -0.3, 0.3));
  f.up.move(hold, retract, 0.42 * L);
  f.fwd.move(hold, retract, 0.2 * L);
  f.pitch.move(hold, retract, 0.0);
  f.w.move(retract, down, 0.0);
  f.up.move(retract, down, 0.0);
  f.fwd.move(retract, down, 0.0);
  a.bend.pulse(chamber, extend, hold, down, -uniform(r, 0.1, 0.2));
  for (int side = 0; side < 2; ++side) {
    arm_to(a.arms[side], tk, chamber + 4, ArmPose{0.35, -0.55, side == leg ? -0.2 : 0.3, 0.4, -0.5, -1.0});
    arm_to(a.arms[side], down, down + 14, rest_pose(a.arms[side]));
  }
  // b sees it coming and steps back, guarding the belly.
  const double tb = s.react(tk, 4, 9);
  const V3 cb = (s.b.stance[0] + s.b.stance[1]) * 0.5;
  Gait g = Gait::shuffle(r);
  g.swing = uniform(r, 8, 10);
  const double settle = walk_to(s.b, tb, cb - yaw_forward(s.b.stance_yaw) * uniform(r, 0.4, 0.7), s.b.stance_yaw, g);
  for (int side = 0; side < 2; ++side) {
    arm_to(s.b.arms[side], tb, tb + 8, pose::protect);
    arm_to(s.b.arms[side], settle + 6, settle + 20, rest_pose(s.b.arms[side]));
  }
  s.b.bend.pulse(tb, tb + 8, settle, settle + 14, uniform(r, 0.12, 0.25));
  s.end = std::max(down + 18, settle + 22);
}

}  // namespace hitmm::synth
