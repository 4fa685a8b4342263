// Ceremony and play: bowing together, a salute returned, a fight exchange (punch, block,
// counter), a jump-and-hug celebration, tag (touch and run away).
#include "hitmm/motion/skeleton.h"
#include "synth_kinds.h"

namespace hitmm::synth {

void kind_bow_together(Scene& s) {
  Rng& r = s.rng;
  s.face_to_face(uniform(r, 1.2, 2.0), 0.1);
  const int bows = s.count(2);
  s.facts.variant = uniform_int(r, 0, 1);  // 1: right hand on the chest
  double t = uniform(r, 8, 20);
  const double depth = s.amp(0.3, 1.0);
  for (int k = 0; k < bows; ++k) {
    const double lag = s.react(0, 3, 7);
    for (int who = 0; who < 2; ++who) {
      Person& p = who == 0 ? s.a : s.b;
      const double t0 = t + who * lag, down = t0 + uniform(r, 12, 18), hold = down + uniform(r, 4, 12);
      const double up = hold + uniform(r, 12, 18);
      p.bend.pulse(t0, down, hold, up, depth * uniform(r, 0.9, 1.1));
      p.look_w.pulse(t0, down - 4, hold, up, 0.0);
      p.neck_pitch.pulse(t0 + 3, down + 3, hold, up + 3, uniform(r, 0.15, 0.3));
      if (k == 0) {
        for (int side = 0; side < 2; ++side) {
          const bool chest = s.facts.variant == 1 && side == kRight;
          arm_to(p.arms[side], t0, down, chest ? pose::chest : ArmPose{0.02, -0.95, 0.0, 0.3, 0, -1});
        }
      }
      if (who == 1) t = up + uniform(r, 6, 14);
    }
  }
  for (Person* p : {&s.a, &s.b}) {
    for (Arm& arm : p->arms) arm_to(arm, t - 6, t + 10, ArmPose{0.1, -0.93, 0.06, 0.35, -0.1, -1.0});
  }
  s.end = t + 14;
}

void kind_salute(Scene& s) {
  Rng& r = s.rng;
  s.face_to_face(uniform(r, 1.5, 3.5), 0.15);
  s.facts.hand = kRight;
  double t = uniform(r, 8, 24);
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    const Person* self = &p;
    if (who == 1) t = s.react(t, 4, 12);
    const double up = t + uniform(r, 8, 12), hold = up + uniform(r, 25, 45), down = hold + uniform(r, 8, 12);
    Arm& arm = p.arms[kRight];
    arm.world = [self](int f) {
      const double yaw = self->yaw_at(f);
      return rest_point(self->body, self->root_at(f), yaw, head) + yaw_forward(yaw) * 0.09 +
             yaw_left(yaw) * (-0.07 * self->body.scale) + V3{0, 0.06 * self->body.scale, 0};
    };
    arm_to(arm, t, up, ArmPose{0.55, 0.1, 0.2, 1.0, 0.0, 0.0});
    grab(arm, t + 2, up);
    let_go(arm, hold, down);
    arm_to(arm, hold, down + 4, rest_pose(arm));
    p.look_w.move(t, up, 1.0);
    p.neck_pitch.pulse(t, up, hold, down, -0.05);
    p.arms[kLeft].out.move(t, up, 0.04);
    if (who == 0) t = up + uniform(r, 0, 10);
    s.end = down + 16;
  }
}

void kind_fight(Scene& s) {
  Rng& r = s.rng;
  s.facts.hand = chance(r, 0.7) ? kRight : kLeft;
  s.facts.other_hand = chance(r, 0.7) ? kRight : kLeft;
  const double scale = 0.5 * (s.a.body.scale + s.b.body.scale);
  s.face_to_face(uniform(r, 0.64, 0.72) * scale, 0.08);
  const double tg = uniform(r, 6, 12);
  for (int side = 0; side < 2; ++side) arm_to(s.a.arms[side], tg, tg + 10, pose::guard);
  const double tgb = s.react(tg, 3, 8);
  for (int side = 0; side < 2; ++side) arm_to(s.b.arms[side], tgb, tgb + 10, pose::guard);
  s.a.crouch.move(tg, tg + 12, uniform(r, 0.02, 0.05));
  s.b.crouch.move(tgb, tgb + 12, uniform(r, 0.02, 0.05));
  // a punches, b blocks; b counters, a blocks or leans back.
  const double tp = std::max(tg, tgb) + uniform(r, 10, 18);
  const int near_b = 1 - s.facts.hand;
  const double tr = s.react(tp, 2, 4);
  arm_to(s.b.arms[near_b], tr, tr + 6, pose::block);
  const Strike first = strike(s.a, s.b, s.facts.hand, tp, true, r);
  block_fist(s, s.b, near_b, s.facts.hand, first, tr);
  const double back = first.done;
  arm_to(s.b.arms[near_b], back - 6, back + 2, pose::guard);
  const double tc = back + uniform(r, 0, 6);
  const int near_a = 1 - s.facts.other_hand;
  s.facts.variant = uniform_int(r, 0, 1);  // a's answer to the counter: 0 block, 1 lean back
  const double ra = s.react(tc, 2, 4);
  if (s.facts.variant == 0) {
    arm_to(s.a.arms[near_a], ra, ra + 6, pose::block);
  } else {
    s.a.bend.pulse(ra, ra + 6, ra + 14, ra + 24, -uniform(r, 0.25, 0.35));
    s.a.shift_fwd.pulse(ra, ra + 6, ra + 14, ra + 24, -0.06);
  }
  const Strike counter = strike(s.b, s.a, s.facts.other_hand, tc, s.facts.variant == 0, r);
  if (s.facts.variant == 0) block_fist(s, s.a, near_a, s.facts.other_hand, counter, ra);
  const double back2 = counter.done;
  if (s.facts.variant == 0) arm_to(s.a.arms[near_a], back2 - 6, back2 + 2, pose::guard);
  const double relax = back2 + uniform(r, 15, 30);
  relax_after_exchange(s, relax);
}

void kind_celebrate(Scene& s) {
  Rng& r = s.rng;
  s.first_realised = 1;
  const double scale = 0.5 * (s.a.body.scale + s.b.body.scale);
  const double d_hug = uniform(r, 0.38, 0.42) * scale;
  s.face_to_face(uniform(r, 1.6, 2.8), 0.15);
  const int jumps = s.count(2);
  const double height = s.amp(0.08, 0.2);
  double ta = uniform(r, 8, 16), tb = s.react(ta, 4, 10);
  for (int k = 0; k < jumps; ++k) {
    ta = jump(s.a, ta, height * uniform(r, 0.9, 1.1));
    tb = jump(s.b, tb, height * uniform(r, 0.8, 1.0));
  }
  for (Person* p : {&s.a, &s.b}) {
    const double t0 = p == &s.a ? uniform(r, 6, 8) : s.react(8, 2, 8);
    for (Arm& arm : p->arms) {
      arm_to(arm, t0, t0 + 8, pose::high);
      arm.up.oscillate(t0 + 8, (p == &s.a ? ta : tb) - 4, 0.06, 2.0);
    }
  }
  // a runs up to b and they hug.
  const V3 ca = stance_centre(s.a), cb = stance_centre(s.b);
  const V3 goal = cb + normalized(flat(ca - cb)) * d_hug;
  const double start = std::max(ta, tb) - 4;
  const double stand = walk_to(s.a, start, goal, yaw_towards(goal, cb), Gait::walk(r, 1.3));
  s.facts.approach = true;
  const double arrive_a = stand + uniform(r, 4, 8);
  const double tb_arms = s.react(start, 6, 12), arrive_b = std::max(arrive_a, tb_arms + 16);
  const double tr = arrive_b + uniform(r, 35, 60);
  const int high = chance(r, 0.5) ? kRight : kLeft;
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    const Person* other = who == 0 ? &s.b : &s.a;
    const double t0 = who == 0 ? start + 4 : tb_arms, t1 = who == 0 ? arrive_a : arrive_b;
    for (int side = 0; side < 2; ++side) {
      Arm& arm = p.arms[side];
      const bool over = side == high;
      const int other_side = 1 - side;
      if (who == 0 && over) {
        // a's upper arm ends on b's shoulder blade (the defining contact).
        arm.world = [other, other_side](int t) {
          return other->joints[t][shoulder_joint(other_side)] - yaw_forward(other->yaw_at(t)) * 0.07 + V3{0, -0.03, 0};
        };
      } else {
        arm.world = [other, other_side, over](int t) {
          const double yaw = other->yaw_at(t);
          return rest_point(other->body, other->root_at(t), yaw, spine3) - yaw_forward(yaw) * (0.12 * other->body.scale) +
                 yaw_left(yaw) * (side_sign(other_side) * 0.12 * other->body.scale) + V3{0, over ? 0.06 : -0.14, 0};
        };
      }
      arm_to(arm, t0, 0.5 * (t0 + t1), pose::open);
      arm_to(arm, 0.5 * (t0 + t1), t1, ArmPose{0.3, over ? -0.05 : -0.45, 0.6, 1.0, over ? 0.4 : -0.2, 0.0});
      grab(arm, 0.5 * (t0 + t1), t1);
      const double release = tr + who * uniform(r, 2, 6);
      let_go(arm, release, release + 18);
      arm_to(arm, release, release + 24, rest_pose(arm));
    }
    p.bend.pulse(t0, t1, tr, tr + 20, uniform(r, 0.08, 0.16));
    p.side.oscillate(t1, tr, (who == 0 ? 1 : -1) * uniform(r, 0.04, 0.08), uniform(r, 0.4, 0.7), 0, 12);
    p.look_w.pulse(t0, t1, tr, tr + 15, 0.1);
  }
  s.add_contact(wrist_joint(high), shoulder_joint(1 - high), arrive_a, tr);
  s.end = tr + 28;
}

void kind_tag(Scene& s) {
  Rng& r = s.rng;
  s.first_realised = 1;
  s.facts.hand = chance(r, 0.7) ? kRight : kLeft;
  const int ha = s.facts.hand;
  // b stands with its back to a; a runs up behind b.
  const double yaw = uniform(r, -0.15, 0.15);
  s.a.place({0, 0, 0}, yaw);
  s.b.place(yaw_forward(yaw) * uniform(r, 2.5, 4.0), yaw + uniform(r, -0.3, 0.3));
  s.b.look_w = Curve(0.0);
  const int shoulder_b = shoulder_joint(ha);
  const V3 cb = stance_centre(s.b);
  const V3 behind = cb - yaw_forward(s.b.stance_yaw) * (0.55 * s.a.body.scale) +
                    yaw_left(s.b.stance_yaw) * (side_sign(ha) * 0.12);
  Gait run = Gait::run(r);
  run.step = uniform(r, 0.6, 0.75);
  const double t0 = uniform(r, 5, 12);
  const double there = walk_to(s.a, t0, behind, yaw_towards(behind, cb + yaw_forward(s.b.stance_yaw) * 0.5), run);
  const double touch = there - 2, touch_end = touch + uniform(r, 5, 8);
  const Person* b = &s.b;
  Arm& arm = s.a.arms[ha];
  arm.world = [b, shoulder_b](int t) { return b->joints[t][shoulder_b] + V3{0, 0.06 * b->body.scale, 0}; };
  arm_to(arm, touch - 12, touch - 2, ArmPose{0.05, -0.1, 0.7, 0.8, -1.0, -0.2});
  grab(arm, touch - 6, touch);
  let_go(arm, touch_end, touch_end + 8);
  arm_to(arm, touch_end, touch_end + 14, rest_pose(arm));
  // a turns and runs back; b turns round and gives chase for a few steps.
  Gait turn = Gait::shuffle(r);
  turn.max_turn = 1.7;
  turn.swing = uniform(r, 8, 10);
  const V3 ca = stance_centre(s.a);
  const double away = s.a.stance_yaw + kPi;
  const double turned = walk_to(s.a, touch_end + 2, ca, s.a.stance_yaw + 0.999 * kPi, turn);
  const double fled = walk_to(s.a, turned, ca + yaw_forward(away) * uniform(r, 3.0, 4.0), away, run);
  for (Arm& a_arm : s.a.arms) arm_to(a_arm, turned, turned + 8, pose::run);
  const double notice = s.react(touch, 10, 16);
  s.b.look_w.move(notice, notice + 8, 0.7);
  const double b_turned = walk_to(s.b, notice, cb, s.b.stance_yaw - 0.999 * kPi, turn);
  Gait chase = Gait::run(r);
  chase.step = uniform(r, 0.55, 0.7);
  const double b_done = walk_to(s.b, b_turned, cb + yaw_forward(s.b.stance_yaw) * uniform(r, 1.2, 2.0), s.b.stance_yaw, chase);
  s.add_contact(wrist_joint(ha), shoulder_b, touch, touch_end);
  s.end = std::max(fled, b_done) + uniform(r, 8, 16);
}

}  // namespace hitmm::synth
