// Greetings: handshake, hug, wave and wave back, high-five, fist bump, bow to each other.
#include "hitmm/motion/skeleton.h"
#include "synth_kinds.h"

namespace hitmm::synth {

namespace {


// Starts at a contact distance, or further away with a walk up to it.
double start_and_approach(Scene& s, double d_contact, double p_far = 0.5) {
  const bool far = chance(s.rng, p_far);
  s.facts.distance = far ? 1 : -1;
  s.face_to_face(d_contact + (far ? uniform(s.rng, 0.8, 2.5) : uniform(s.rng, 0.0, 0.06)), far ? 0.3 : 0.12);
  return s.approach(uniform(s.rng, 8, 25), d_contact);
}

int wrist(int side) { return side == kLeft ? l_wrist : r_wrist; }

}  // namespace

void kind_handshake(Scene& s) {
  Rng& r = s.rng;
  s.facts.hand = s.facts.other_hand = kRight;
  const double h = s.hand_height(uniform(r, 0.38, 0.48));
  const double d = s.contact_distance(kRight, kRight, h, uniform(r, 0.84, 0.9));
  const double stand = start_and_approach(s, d);
  const V3 m = s.meeting_point(kRight, kRight, h);
  const double ta = std::max(5.0, stand - uniform(r, 0, 10)), arrive_a = ta + uniform(r, 12, 18);
  const double tb = s.react(ta + 4), arrive_b = tb + uniform(r, 10, 16);
  const double tc = std::max(arrive_a, arrive_b), tr = tc + uniform(r, 30, 65);
  const double amp = s.amp(0.01, 0.045), freq = uniform(r, 1.8, 3.0);
  auto shake = [m, tc, tr, amp, freq](int t) {
    const double env = window(t, tc, tc + 4, tr - 6, tr);
    return m + V3{0, env * amp * std::sin(2 * kPi * freq * (t - tc) / kFps), 0};
  };
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    const double t0 = who == 0 ? ta : tb, t1 = who == 0 ? arrive_a : arrive_b;
    Arm& arm = p.arms[kRight];
    arm.world = shake;
    arm_to(arm, t0, t1, pose::reach);
    grab(arm, t0 + 0.3 * (t1 - t0), t1);
    const double release = tr + (who == 0 ? 0 : uniform(r, 1, 4));
    let_go(arm, release, release + uniform(r, 12, 18));
    arm_to(arm, release + 2, release + 20, rest_pose(arm));
    p.bend.pulse(t0, t1, release, release + 18, uniform(r, 0.05, 0.15));
    p.neck_pitch.oscillate(tc, tr, uniform(r, 0.03, 0.08), uniform(r, 0.8, 1.5));
  }
  s.add_contact(r_wrist, r_wrist, tc, tr);
  s.end = tr + 22;
}

void kind_hug(Scene& s) {
  Rng& r = s.rng;
  const double d = uniform(r, 0.36, 0.42) * 0.5 * (s.a.body.scale + s.b.body.scale);
  const double stand = start_and_approach(s, d);
  s.facts.variant = uniform_int(r, 0, 1);  // which of a's arms goes over the shoulder
  const int high = s.facts.variant == 0 ? kRight : kLeft;
  auto wrap_target = [](const Person* other, int side_of_other, bool over) {
    return [other, side_of_other, over](int t) {
      const V3 c = rest_point(other->body, other->root_at(t), other->yaw_at(t), spine3);
      const double yaw = other->yaw_at(t);
      return c - yaw_forward(yaw) * (0.12 * other->body.scale) +
             yaw_left(yaw) * (side_sign(side_of_other) * 0.12 * other->body.scale) +
             V3{0, over ? 0.06 : -0.14, 0};
    };
  };
  const double ta = std::max(5.0, stand - uniform(r, 5, 15));
  const double arrive_a = stand + uniform(r, 6, 14);
  const double tb = s.react(ta + 6), arrive_b = std::max(arrive_a, tb + 14) + uniform(r, 0, 6);
  const double hold = uniform(r, 40, 90), tr = arrive_b + hold;
  const double sway = uniform(r, 0.03, 0.08), sway_f = uniform(r, 0.3, 0.6);
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    const Person* other = who == 0 ? &s.b : &s.a;
    const double t0 = who == 0 ? ta : tb, t1 = who == 0 ? arrive_a : arrive_b;
    for (int side = 0; side < 2; ++side) {
      Arm& arm = p.arms[side];
      // Facing each other, my right side is the other's left: a's high arm lands on b's low side,
      // whose arm goes under it, and b's high arm goes over a's low one.
      const bool over = side == high;
      arm.world = wrap_target(other, 1 - side, over);
      arm_to(arm, t0, 0.5 * (t0 + t1), pose::open);
      arm_to(arm, 0.5 * (t0 + t1), t1, ArmPose{0.3, over ? -0.05 : -0.45, 0.6, 1.0, over ? 0.4 : -0.2, 0.0});
      grab(arm, 0.5 * (t0 + t1), t1);
      const double release = tr + (who == 0 ? 0 : uniform(r, 2, 6));
      // The hand on the other's upper back (person 1's joint first in a contact row).
      if (who == 0) {
        s.add_contact(wrist(side), spine3, t1, release);
      } else {
        s.add_contact(spine3, wrist(side), t1, release);
      }
      let_go(arm, release, release + 18);
      arm_to(arm, release, release + 24, rest_pose(arm));
    }
    p.bend.pulse(t0, t1, tr, tr + 20, uniform(r, 0.08, 0.16));
    p.side.oscillate(t1, tr, (who == 0 ? 1 : -1) * sway, sway_f, 0, 12);
    p.look_w.pulse(t0, t1, tr, tr + 15, 0.1);
    p.neck_yaw.pulse(t0, t1, tr, tr + 15, (who == 0) == (high == kRight) ? 0.5 : -0.5);
  }
  s.end = tr + 28;
}

void kind_wave(Scene& s) {
  Rng& r = s.rng;
  s.facts.hand = chance(r, 0.7) ? kRight : kLeft;
  s.facts.other_hand = chance(r, 0.7) ? kRight : kLeft;
  const double gap = uniform(r, 1.6, 5.0);
  s.facts.distance = gap > 3.6 ? 1 : (gap < 2.2 ? -1 : 0);
  s.face_to_face(gap, 0.5);
  const double swing = s.amp(0.08, 0.26);
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    const int side = who == 0 ? s.facts.hand : s.facts.other_hand;
    double t0 = who == 0 ? uniform(r, 8, 30) : s.react(s.end, 6, 16);
    if (who == 1) {
      const V3 cb = (p.stance[0] + p.stance[1]) * 0.5;
      const double face = yaw_towards(cb, s.a.start);
      if (std::abs(wrap_angle(face - p.stance_yaw)) > 0.2) t0 = walk_to(p, t0, cb, face, Gait::shuffle(r)) - 6;
    }
    const double up = t0 + uniform(r, 9, 15), dur = uniform(r, 40, 75), down = up + dur;
    Arm& arm = p.arms[side];
    ArmPose w = pose::wave;
    w.up += uniform(r, -0.12, 0.08) + 0.6 * (swing - 0.17);
    arm_to(arm, t0, up, w);
    arm.out.oscillate(up - 3, down, swing * uniform(r, 0.9, 1.1), uniform(r, 1.5, 2.6), 0, 8);
    arm_to(arm, down, down + uniform(r, 12, 18), rest_pose(arm));
    p.side.pulse(t0, up, down, down + 15, -side_sign(side) * uniform(r, 0.02, 0.06));
    p.neck_pitch.pulse(t0 + 3, up + 3, down, down + 10, -0.05);
    s.end = down + 18;
    if (who == 0) s.end = up + uniform(r, 0, 12);
  }
}

namespace {

// A quick hand meeting (high-five or fist bump) at `height`, the contact lasting a few frames.
void hand_tap(Scene& s, double height_over_shoulder, const ArmPose& ready, double frac) {
  Rng& r = s.rng;
  s.facts.hand = chance(r, 0.7) ? kRight : kLeft;
  s.facts.other_hand = chance(r, 0.6) ? s.facts.hand : 1 - s.facts.hand;
  const int ha = s.facts.hand, hb = s.facts.other_hand;
  const double h = s.hand_height(-height_over_shoulder);
  const double d = s.contact_distance(ha, hb, h, frac);
  const double stand = start_and_approach(s, d, 0.4);
  const V3 m = s.meeting_point(ha, hb, h);
  const double ta = std::max(5.0, stand - uniform(r, 0, 8)), ready_a = ta + uniform(r, 10, 16);
  const double tb = s.react(ta + 3), ready_b = tb + uniform(r, 8, 14);
  const double tc = std::max(ready_a, ready_b) + uniform(r, 4, 10), hold = uniform(r, 3, 6);
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    Arm& arm = p.arms[who == 0 ? ha : hb];
    const double t0 = who == 0 ? ta : tb, t1 = who == 0 ? ready_a : ready_b;
    arm.world = [m](int) { return m; };
    arm_to(arm, t0, t1, ready);
    grab(arm, tc - uniform(r, 7, 10), tc);
    let_go(arm, tc + hold, tc + hold + uniform(r, 8, 12));
    arm_to(arm, tc + hold + 4, tc + hold + uniform(r, 18, 26), rest_pose(arm));
    p.bend.pulse(tc - 8, tc, tc + hold, tc + hold + 14, uniform(r, 0.04, 0.12));
  }
  s.add_contact(wrist(ha), wrist(hb), tc, tc + hold);
  s.end = tc + hold + 28;
}

}  // namespace

void kind_high_five(Scene& s) { hand_tap(s, uniform(s.rng, 0.3, 0.45), pose::high, 0.86); }

void kind_fist_bump(Scene& s) { hand_tap(s, -uniform(s.rng, 0.2, 0.35), pose::fist, 0.84); }

void kind_bow(Scene& s) {
  Rng& r = s.rng;
  s.face_to_face(uniform(r, 1.0, 2.2), 0.12);
  s.facts.variant = uniform_int(r, 0, 1);  // 1: hands together in front
  double t0 = uniform(r, 8, 25);
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    if (who == 1) t0 = s.react(t0 + 6, 6, 18);
    const double down = t0 + uniform(r, 14, 24), hold = down + uniform(r, 8, 24), up = hold + uniform(r, 14, 24);
    const double depth = s.amp(0.3, 1.0);
    p.bend.pulse(t0, down, hold, up, depth);
    p.look_w.pulse(t0, down - 6, hold, up, 0.0);
    p.neck_pitch.pulse(t0 + 3, down + 3, hold, up + 3, uniform(r, 0.15, 0.35));
    for (int side = 0; side < 2; ++side) {
      Arm& arm = p.arms[side];
      const ArmPose rest = rest_pose(arm);
      ArmPose hold_pose = s.facts.variant == 1 ? pose::clasp : ArmPose{0.02, -0.95, 0.0, 0.3, 0, -1};
      arm_to(arm, t0, down, hold_pose);
      arm_to(arm, hold, up + 6, rest);
    }
    s.end = up + 10;
  }
}

}  // namespace hitmm::synth
