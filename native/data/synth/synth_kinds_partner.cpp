// Partner kinds with held hands or arms: a waltz with a twirl, helping the other up from a
// kneel, pat-a-cake, pulling by the elbow while the other resists.
#include "hitmm/motion/skeleton.h"
#include "synth_kinds.h"

namespace hitmm::synth {

void kind_waltz(Scene& s) {
  Rng& r = s.rng;
  s.first_realised = 1;
  s.facts.turn = chance(r, 0.5) ? 1 : -1;
  const double scale = 0.5 * (s.a.body.scale + s.b.body.scale);
  const double d = uniform(r, 0.4, 0.44) * scale;
  s.a.place({0, 0, 0}, uniform(r, -0.1, 0.1));
  s.b.place(s.a.start + yaw_forward(s.a.start_yaw) * d, s.a.start_yaw + kPi);
  const double h = s.hand_height(uniform(r, 0.02, 0.12));
  const double ta = uniform(r, 8, 16), hold_a = ta + uniform(r, 14, 18);
  const double tb = s.react(ta + 2, 3, 8), hold_b = tb + uniform(r, 12, 16);
  const double tc = std::max(hold_a, hold_b);
  // Turning box steps round the couple's centre.
  const V3 c = (stance_centre(s.a) + stance_centre(s.b)) * 0.5;
  const int segments = uniform_int(r, 3, 5);
  const double step_angle = s.facts.turn * uniform(r, 0.5, 0.7);
  Gait g = Gait::shuffle(r);
  g.step = 0.4;
  g.swing = uniform(r, 11, 13);
  g.max_turn = 0.9;
  const V3 a0 = s.a.start, b0 = s.b.start;
  double t = tc + uniform(r, 4, 8);
  const double dance_start = t;
  for (int k = 1; k <= segments; ++k) {
    const Quat q = rot_y(step_angle * k);
    const V3 pa = c + rotate(q, a0 - c), pb = c + rotate(q, b0 - c);
    const double ea = walk_to(s.a, t, pa, yaw_towards(pa, pb), g);
    const double eb = walk_to(s.b, t + uniform(r, 1, 2), pb, yaw_towards(pb, pa), g);
    t = std::max(ea, eb) + uniform(r, 0, 2);
  }
  const double dance_end = t;
  // The twirl: a lifts the joined hands, b turns a full circle in place under them.
  const double twirl = dance_end + uniform(r, 4, 8);
  Gait spin = Gait::shuffle(r);
  spin.max_turn = 1.1;
  spin.swing = uniform(r, 8, 10);
  double tw = twirl + 8;
  const V3 cb = stance_centre(s.b);
  const double yaw_b = s.b.stance_yaw;
  for (int k = 1; k <= 3; ++k) tw = walk_to(s.b, tw, cb, yaw_b + s.facts.turn * 2.0 * kPi * k / 3.0, spin);
  const double twirl_end = tw + 4, tr = twirl_end + uniform(r, 8, 14);
  const Scene* sp = &s;
  const Person* a = &s.a;
  const Person* b = &s.b;
  const double lift = s.shoulder_height() + 0.28 * scale;
  auto joined = [sp, a, b, h, lift, twirl, twirl_end](int t) {
    V3 p = live_meeting_point(*sp, kLeft, kRight, h, t) + yaw_left(a->yaw_at(t)) * 0.18;
    const V3 high = lerp(rest_point(a->body, a->root_at(t), a->yaw_at(t), l_shoulder), b->root_at(t), 0.55);
    const double u = window(t, twirl, twirl + 8, twirl_end - 4, twirl_end + 4);
    return lerp(p, V3{high.x, lift, high.z}, u);
  };
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    Arm& arm = p.arms[who == 0 ? kLeft : kRight];
    arm.world = joined;
    arm_to(arm, who == 0 ? ta : tb, who == 0 ? hold_a : hold_b, pose::reach);
    grab(arm, (who == 0 ? ta : tb) + 4, who == 0 ? hold_a : hold_b);
    let_go(arm, tr + who * 2, tr + who * 2 + 14);
    arm_to(arm, tr + who * 2, tr + who * 2 + 20, rest_pose(arm));
    p.crouch.oscillate(dance_start, dance_end, 0.02, kFps / (g.swing + g.support), 0, 8);
  }
  // a's right hand on b's left shoulder blade, b's left hand on a's right shoulder, until the twirl.
  Arm& back = s.a.arms[kRight];
  back.world = [b](int t) {
    return b->joints[t][l_shoulder] - yaw_forward(b->yaw_at(t)) * 0.02 + V3{0, -0.04, 0};
  };
  arm_to(back, ta, hold_a, ArmPose{0.3, -0.2, 0.6, 1.0, -0.2, 0.0});
  grab(back, ta + 4, hold_a);
  let_go(back, twirl, twirl + 10);
  arm_to(back, twirl, twirl + 14, rest_pose(back));
  Arm& rest = s.b.arms[kLeft];
  rest.world = [a](int t) { return rest_point(a->body, a->root_at(t), a->yaw_at(t), r_shoulder) + V3{0, 0.05, 0}; };
  arm_to(rest, tb, hold_b, ArmPose{0.2, 0.0, 0.6, 1.0, -0.6, 0.0});
  grab(rest, tb + 4, hold_b);
  let_go(rest, twirl - 2, twirl + 8);
  arm_to(rest, twirl - 2, twirl + 12, rest_pose(rest));
  s.add_contact(l_wrist, r_wrist, tc, tr);
  s.add_contact(r_wrist, l_shoulder, hold_a, twirl);
  s.end = tr + 22;
}

void kind_help_up(Scene& s) {
  Rng& r = s.rng;
  s.first_realised = 1;
  s.facts.hand = chance(r, 0.7) ? kRight : kLeft;
  s.facts.other_hand = 1 - s.facts.hand;
  const int ha = s.facts.hand, hb = s.facts.other_hand;
  const double scale = 0.5 * (s.a.body.scale + s.b.body.scale);
  const double d = uniform(r, 0.58, 0.66) * scale;
  const bool far = chance(r, 0.4);
  s.facts.distance = far ? 1 : 0;
  s.face_to_face(d + (far ? uniform(r, 0.8, 2.0) : 0.0), far ? 0.2 : 0.06);
  // b kneels on one knee: the front foot forward, the other foot back with the knee down.
  Person& b = s.b;
  const int back_foot = chance(r, 0.5) ? kLeft : kRight;
  const double L = b.body.leg_length;
  b.crouch = Curve(0.5 * L);
  b.bend = Curve(uniform(r, 0.15, 0.3));
  b.neck_pitch = Curve(uniform(r, 0.1, 0.3));
  for (int f = 0; f < 2; ++f) {
    FootLift& lift = b.feet[f];
    lift.w = Curve(1.0);
    lift.out = Curve(b.body.stance_half_width);
    lift.fwd = Curve(f == back_foot ? -0.48 * L : 0.32 * L);
    lift.up = Curve(f == back_foot ? 0.03 : 0.0);
  }
  // a walks up to b's front (b, kneeling, does not turn).
  const V3 ca = stance_centre(s.a), cb = stance_centre(b);
  const V3 goal = cb + normalized(flat(ca - cb)) * d;
  s.facts.approach = far;
  const double stand = far ? walk_to(s.a, uniform(r, 6, 14), goal, yaw_towards(goal, cb), Gait::walk(r)) : uniform(r, 6, 14);
  const double ta = stand + uniform(r, 0, 6), arrive_a = ta + uniform(r, 14, 18);
  const double tb = s.react(ta + 4, 4, 10), arrive_b = tb + uniform(r, 12, 16);
  const double tc = std::max(arrive_a, arrive_b), rise = tc + uniform(r, 8, 14), risen = rise + uniform(r, 24, 34);
  const Scene* sp = &s;
  const double h_low = s.shoulder_height() - 0.55 * s.a.body.arm_length, h_high = s.hand_height(0.45);
  auto point = [sp, ha, hb, h_low, h_high, rise, risen](int t) {
    return live_meeting_point(*sp, ha, hb, h_low + (h_high - h_low) * ramp(t, rise, risen), t);
  };
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    Arm& arm = p.arms[who == 0 ? ha : hb];
    arm.world = point;
    arm_to(arm, who == 0 ? ta : tb, who == 0 ? arrive_a : arrive_b, pose::reach);
    grab(arm, (who == 0 ? ta : tb) + 4, who == 0 ? arrive_a : arrive_b);
  }
  s.a.bend.move(ta, arrive_a, uniform(r, 0.3, 0.42));
  s.a.bend.move(rise, rise + 10, -uniform(r, 0.08, 0.14));
  s.a.bend.move(risen, risen + 12, 0.0);
  s.a.crouch.pulse(ta, arrive_a, rise, risen, 0.06);
  b.crouch.move(rise, risen, 0.0);
  b.bend.move(rise, rise + 10, 0.35);
  b.bend.move(rise + 10, risen, 0.05);
  b.neck_pitch.move(rise, risen, 0.0);
  // The feet come back under b in the air, one after the other, once b is up.
  for (int k = 0; k < 2; ++k) {
    FootLift& lift = b.feet[k == 0 ? back_foot : 1 - back_foot];
    const double t0 = risen - 12 + k * 14;
    lift.up.move(t0, t0 + 4, 0.12);
    lift.w.move(t0 + 4, t0 + 14, 0.0);
  }
  const double tr = risen + 14 + uniform(r, 8, 16);
  for (int who = 0; who < 2; ++who) {
    Arm& arm = (who == 0 ? s.a : s.b).arms[who == 0 ? ha : hb];
    let_go(arm, tr + who * 2, tr + who * 2 + 14);
    arm_to(arm, tr + who * 2, tr + who * 2 + 20, rest_pose(arm));
  }
  s.add_contact(wrist_joint(ha), wrist_joint(hb), tc, tr);
  s.end = tr + 24;
}

void kind_pat_a_cake(Scene& s) {
  Rng& r = s.rng;
  const double h = s.hand_height(uniform(r, 0.3, 0.4));
  const double d = std::min(s.contact_distance(kRight, kLeft, h, 0.72), s.contact_distance(kLeft, kRight, h, 0.72));
  s.face_to_face(d, 0.03);
  s.b.place(s.a.start + V3{0, 0, d}, kPi);
  s.facts.repeats = uniform_int(r, 2, 4);
  const double beat = uniform(r, 16, 22);
  const double ta = uniform(r, 8, 16), ready_a = ta + 12;
  const double tb = s.react(ta + 2, 3, 8), ready_b = tb + 10;
  const double t1 = std::max(ready_a, ready_b) + beat;  // first meeting; a claps its own hands before it
  // mix: 0 at the own clap, 1 at a meeting with the other's hands.
  Curve mix(0.0);
  for (int k = 0; k < s.facts.repeats; ++k) {
    const double tm = t1 + 2 * beat * k;
    mix.move(tm - beat * 0.5, tm, 1.0);
    mix.move(tm + 2, tm + beat * 0.8, 0.0);
    s.add_contact(r_wrist, l_wrist, tm, tm + 2);
    s.add_contact(l_wrist, r_wrist, tm, tm + 2);
  }
  const double last = t1 + 2 * beat * (s.facts.repeats - 1), tr = last + beat;
  const Scene* sp = &s;
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    const Person* self = &p;
    for (int side = 0; side < 2; ++side) {
      const int sa = who == 0 ? side : 1 - side, sb = who == 0 ? 1 - side : side;
      Arm& arm = p.arms[side];
      arm.world = [sp, self, sa, sb, side, h, mix](int t) {
        const V3 meet = live_meeting_point(*sp, sa, sb, h, t);
        const double yaw = self->yaw_at(t);
        const V3 own = rest_point(self->body, self->root_at(t), yaw, spine3) + yaw_forward(yaw) * 0.3 +
                       yaw_left(yaw) * (side_sign(side) * 0.03) + V3{0, -0.12, 0};
        return lerp(own, meet, mix.at(t));
      };
      arm_to(arm, who == 0 ? ta : tb, who == 0 ? ready_a : ready_b, pose::high);
      grab(arm, (who == 0 ? ta : tb) + 2, who == 0 ? ready_a : ready_b);
      let_go(arm, tr + who * 2, tr + who * 2 + 12);
      arm_to(arm, tr + who * 2, tr + who * 2 + 18, rest_pose(arm));
    }
    p.bend.pulse(ready_a, ready_a + 8, tr, tr + 12, uniform(r, 0.03, 0.08));
  }
  s.end = tr + 24;
}

void kind_pull_elbow(Scene& s) {
  Rng& r = s.rng;
  s.first_realised = 1;
  s.facts.hand = chance(r, 0.7) ? kRight : kLeft;
  const int ha = s.facts.hand, hb = 1 - ha;  // facing each other: a's right takes b's left arm
  const double scale = 0.5 * (s.a.body.scale + s.b.body.scale);
  const double d = uniform(r, 0.36, 0.4) * scale;
  const bool far = chance(r, 0.4);
  s.facts.distance = far ? 1 : 0;
  s.face_to_face(d + (far ? uniform(r, 0.8, 1.8) : 0.0), far ? 0.2 : 0.06);
  const double stand = s.approach(uniform(r, 6, 14), d);
  const double ta = stand + uniform(r, 0, 6), grip = ta + uniform(r, 12, 16);
  const Person* b = &s.b;
  const int elbow_b = elbow_joint(hb);
  Arm& arm = s.a.arms[ha];
  arm.world = [b, elbow_b](int t) { return b->joints[t][elbow_b] + yaw_forward(b->yaw_at(t)) * 0.04; };
  arm_to(arm, ta, grip, pose::reach);
  grab(arm, ta + 4, grip);
  // a leans back and pulls; b leans back resisting, then gives in and is pulled a few steps.
  const double pull = grip + uniform(r, 4, 8), resist = s.react(pull, 3, 6), give = resist + uniform(r, 20, 35);
  s.a.bend.move(pull, pull + 8, -uniform(r, 0.04, 0.08));
  s.b.bend.move(resist, resist + 12, -uniform(r, 0.08, 0.14));
  arm_to(s.b.arms[hb], resist, resist + 14, ArmPose{0.05, -0.6, 0.4, 0.6, -1.0, -0.2});
  Gait g = Gait::shuffle(r);
  g.step = uniform(r, 0.25, 0.32);
  const V3 back = yaw_forward(s.a.stance_yaw) * -uniform(r, 0.6, 1.1);
  const double a_done = walk_to(s.a, give, stance_centre(s.a) + back, s.a.stance_yaw, g);
  const double b_done = walk_to(s.b, give + uniform(r, 1, 3), stance_centre(s.b) + back, s.b.stance_yaw, g);
  s.b.bend.move(give, give + 10, uniform(r, 0.05, 0.12));
  const double tr = std::max(a_done, b_done) + uniform(r, 4, 12);
  s.a.bend.move(tr, tr + 12, 0.0);
  s.b.bend.move(tr, tr + 14, 0.0);
  let_go(arm, tr, tr + 12);
  arm_to(arm, tr, tr + 18, rest_pose(arm));
  arm_to(s.b.arms[hb], tr + 2, tr + 18, rest_pose(s.b.arms[hb]));
  s.add_contact(wrist_joint(ha), elbow_b, grip, tr);
  s.end = tr + 22;
}

}  // namespace hitmm::synth
