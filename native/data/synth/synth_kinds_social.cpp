// Social kinds: pull by the hand, walk toward each other, hand an object over, dance holding
// hands, chase, pat the shoulder, point and look.
#include "hitmm/motion/skeleton.h"
#include "synth_kinds.h"

namespace hitmm::synth {

namespace {

int wrist(int side) { return side == kLeft ? l_wrist : r_wrist; }
V3 centre_of(const Person& p) { return (p.stance[0] + p.stance[1]) * 0.5; }

}  // namespace

void kind_pull(Scene& s) {
  Rng& r = s.rng;
  s.facts.hand = chance(r, 0.7) ? kRight : kLeft;
  s.facts.other_hand = 1 - s.facts.hand;  // facing each other: the hand on the same side
  const int ha = s.facts.hand, hb = s.facts.other_hand;
  const double h = s.hand_height(uniform(r, 0.42, 0.52));
  const double d = s.contact_distance(ha, hb, h, uniform(r, 0.72, 0.76));
  s.face_to_face(d + uniform(r, 0.0, 0.05), 0.08);
  const double stand = s.approach(uniform(r, 6, 14), d);
  const double ta = stand + uniform(r, 0, 6), arrive_a = ta + uniform(r, 12, 16);
  const double tb = s.react(ta + 3), arrive_b = tb + uniform(r, 10, 14);
  const double tc = std::max(arrive_a, arrive_b);
  const Scene* sp = &s;
  auto point = [sp, ha, hb, h](int t) { return live_meeting_point(*sp, ha, hb, h, t); };
  // a walks backward pulling; b resists for a moment, then follows.
  Gait g = Gait::walk(r, 0.7);
  g.step = uniform(r, 0.3, 0.4);
  const V3 back = yaw_forward(s.a.stance_yaw) * -uniform(r, 0.8, 1.6);
  const double pull = tc + uniform(r, 4, 10);
  const double a_done = walk_to(s.a, pull, centre_of(s.a) + back, s.a.stance_yaw, g);
  const double follow = s.react(pull + 2, 2, 6);
  const double b_done = walk_to(s.b, follow, centre_of(s.b) + back, s.b.stance_yaw, g);
  const double tr = std::max(a_done, b_done) + uniform(r, 6, 16);
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    Arm& arm = p.arms[who == 0 ? ha : hb];
    const double t0 = who == 0 ? ta : tb, t1 = who == 0 ? arrive_a : arrive_b;
    arm.world = point;
    arm_to(arm, t0, t1, pose::reach);
    grab(arm, t0 + 0.3 * (t1 - t0), t1);
    let_go(arm, tr + who * 2, tr + who * 2 + 14);
    arm_to(arm, tr + who * 2, tr + who * 2 + 20, rest_pose(arm));
  }
  s.a.bend.pulse(pull - 4, pull + 6, a_done - 6, a_done + 6, -uniform(r, 0.03, 0.06));
  s.b.bend.pulse(pull, pull + 6, follow + 2, follow + 12, -uniform(r, 0.05, 0.1));
  s.b.bend.move(follow + 14, follow + 24, uniform(r, 0.04, 0.1));
  s.b.bend.move(b_done, b_done + 12, 0.0);
  s.add_contact(wrist(ha), wrist(hb), tc, tr);
  s.end = tr + 22;
}

void kind_walk_toward(Scene& s) {
  Rng& r = s.rng;
  const double d0 = uniform(r, 3.0, 6.0), stop = uniform(r, 0.6, 0.95);
  s.face_to_face(d0, 0.35);
  const V3 ca = centre_of(s.a), cb = centre_of(s.b);
  const V3 dir = normalized(flat(cb - ca));
  const double share = uniform(r, 0.45, 0.62) * (norm(flat(cb - ca)) - stop);
  const V3 ga = ca + dir * share;
  const V3 gb = ga + dir * stop;
  const double t0 = uniform(r, 5, 20);
  const double a_done = walk_to(s.a, t0, ga, yaw_towards(ga, gb), Gait::walk(r));
  const double b_done = walk_to(s.b, s.react(t0, 6, 20), gb, yaw_towards(gb, ga), Gait::walk(r));
  const double done = std::max(a_done, b_done);
  s.facts.variant = uniform_int(r, 0, 1);  // 1: they nod to each other at the end
  if (s.facts.variant == 1) {
    s.a.neck_pitch.pulse(done, done + 8, done + 10, done + 18, 0.2);
    s.b.neck_pitch.pulse(done + 5, done + 13, done + 15, done + 23, 0.2);
  }
  s.end = done + uniform(r, 15, 30);
}

void kind_give(Scene& s) {
  Rng& r = s.rng;
  s.facts.hand = chance(r, 0.7) ? kRight : kLeft;
  s.facts.other_hand = chance(r, 0.7) ? kRight : kLeft;
  const int ha = s.facts.hand, hb = s.facts.other_hand;
  const double h = s.hand_height(uniform(r, 0.42, 0.55));
  const double d = s.contact_distance(ha, hb, h, uniform(r, 0.84, 0.9));
  const bool far = chance(r, 0.4);
  s.facts.distance = far ? 1 : -1;
  s.face_to_face(d + (far ? uniform(r, 0.8, 2.0) : uniform(r, 0.0, 0.05)), far ? 0.3 : 0.1);
  const double stand = s.approach(uniform(r, 6, 15), d);
  const V3 m = s.meeting_point(ha, hb, h);
  const double ta = std::max(5.0, stand - uniform(r, 0, 6)), arrive_a = ta + uniform(r, 14, 20);
  const double tb = s.react(ta + 6, 4, 12), arrive_b = std::max(arrive_a, tb + uniform(r, 12, 16));
  const double tc = arrive_b, tr = tc + uniform(r, 10, 22);
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    Arm& arm = p.arms[who == 0 ? ha : hb];
    const double t0 = who == 0 ? ta : tb, t1 = who == 0 ? arrive_a : arrive_b;
    arm.world = [m](int) { return m; };
    arm_to(arm, t0, t1, pose::reach);
    grab(arm, t0 + 0.3 * (t1 - t0), t1);
    if (who == 0) {
      let_go(arm, tr, tr + 14);
      arm_to(arm, tr, tr + 20, rest_pose(arm));
    } else {
      let_go(arm, tr + 2, tr + 16);
      arm_to(arm, tr + 2, tr + 16, pose::chest);
      arm_to(arm, tr + uniform(r, 30, 45), tr + uniform(r, 50, 60), rest_pose(arm));
    }
    p.bend.pulse(t0, t1, tr, tr + 16, uniform(r, 0.05, 0.14));
    look_toward(p, who == 0 ? s.b : s.a, m, t0 - 4, t0 + 6, tr + 4, tr + 16);
  }
  s.add_contact(wrist(ha), wrist(hb), tc, tr);
  s.end = tr + 40;
}

void kind_dance(Scene& s) {
  Rng& r = s.rng;
  s.facts.turn = chance(r, 0.5) ? 1 : -1;
  const double h = s.hand_height(uniform(r, 0.35, 0.45));
  const double d = std::min(s.contact_distance(kRight, kLeft, h, 0.8), s.contact_distance(kLeft, kRight, h, 0.8));
  s.face_to_face(d, 0.03);
  s.b.place(s.a.start + V3{0, 0, d}, kPi);
  const double ta = uniform(r, 8, 18), arrive_a = ta + uniform(r, 12, 16);
  const double tb = s.react(ta + 2, 3, 8), arrive_b = tb + uniform(r, 10, 14);
  const double tc = std::max(arrive_a, arrive_b);
  const V3 c = (centre_of(s.a) + centre_of(s.b)) * 0.5;
  const int segments = uniform_int(r, 3, 6);
  const double step_angle = s.facts.turn * uniform(r, 0.55, 0.8);
  Gait g = Gait::shuffle(r);
  g.step = 0.4;
  g.swing = uniform(r, 10, 13);
  g.max_turn = 0.9;
  double t = tc + uniform(r, 4, 10);
  for (int k = 1; k <= segments; ++k) {
    const Quat q = rot_y(step_angle * k);
    const V3 pa = c + rotate(q, s.a.start - c), pb = c + rotate(q, s.b.start - c);
    const double ea = walk_to(s.a, t, pa, yaw_towards(pa, pb), g);
    const double eb = walk_to(s.b, t + uniform(r, 1, 3), pb, yaw_towards(pb, pa), g);
    t = std::max(ea, eb) + uniform(r, 0, 3);
  }
  const double tr = t + uniform(r, 6, 14);
  const Scene* sp = &s;
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    for (int side = 0; side < 2; ++side) {
      const int other = 1 - side;  // facing each other: my right holds the other's left
      const int sa = who == 0 ? side : other, sb = who == 0 ? other : side;
      Arm& arm = p.arms[side];
      arm.world = [sp, sa, sb, h](int t) { return live_meeting_point(*sp, sa, sb, h, t); };
      const double t0 = who == 0 ? ta : tb, t1 = who == 0 ? arrive_a : arrive_b;
      arm_to(arm, t0, t1, pose::reach);
      grab(arm, t0 + 0.3 * (t1 - t0), t1);
      let_go(arm, tr + who * 3, tr + who * 3 + 14);
      arm_to(arm, tr + who * 3, tr + who * 3 + 20, rest_pose(arm));
    }
    p.crouch.oscillate(tc, tr, 0.015, 1.3, 0, 10);
    p.side.oscillate(tc, tr, (who == 0 ? 1 : -1) * uniform(r, 0.03, 0.07), 0.65, 0, 12);
    p.bend.pulse(tc - 6, tc + 4, tr, tr + 14, uniform(r, -0.05, 0.05));
  }
  s.add_contact(r_wrist, l_wrist, tc, tr);
  s.add_contact(l_wrist, r_wrist, tc, tr);
  s.end = tr + 24;
}

void kind_chase(Scene& s) {
  Rng& r = s.rng;
  s.facts.variant = uniform_int(r, 0, 1);  // 0: b starts facing away, 1: b faces a and turns to flee
  const double gap = s.facts.variant == 0 ? uniform(r, 2.2, 3.2) : uniform(r, 3.2, 4.2);
  s.a.place({0, 0, 0}, uniform(r, -0.1, 0.1));
  s.b.place({uniform(r, -0.3, 0.3), 0, gap}, s.facts.variant == 0 ? uniform(r, -0.2, 0.2) : kPi + uniform(r, -0.3, 0.3));
  Gait run_a = Gait::run(r);
  Gait run_b = Gait::run(r);
  run_b.step = std::max(run_b.step, run_a.step);
  Gait turn = Gait::shuffle(r);
  turn.max_turn = 1.6;
  turn.swing = uniform(r, 8, 10);
  const double flee = uniform(r, 3.5, 6.5), end_gap = uniform(r, 0.9, 1.4);
  const V3 b_goal = centre_of(s.b) + V3{0, 0, flee};
  const V3 a_goal = b_goal - V3{0, 0, end_gap};
  const double t0 = uniform(r, 5, 12), notice = t0 + uniform(r, 6, 14);
  const Person a0 = s.a, b0 = s.b;
  // a starts first; when a would run into b, a runs a little slower.
  for (int attempt = 0; attempt < 12; ++attempt) {
    s.a = a0;
    s.b = b0;
    const double ta_end = walk_to(s.a, t0, a_goal, 0.0, run_a);
    double tb = notice;
    if (s.facts.variant == 1) tb = walk_to(s.b, tb, centre_of(s.b), 0.0, turn) - 4;
    const double tb_end = walk_to(s.b, tb, b_goal, 0.0, run_b);
    s.end = std::max(ta_end, tb_end);
    if (min_root_distance(s, static_cast<int>(s.end) + 5) > 0.75) break;
    run_a.step *= 0.93;
    run_a.swing *= 1.04;
  }
  for (Person* p : {&s.a, &s.b}) {
    const double start = p->steps.empty() ? 0 : p->steps.front().t0;
    const double stop = p->plan_end;
    for (int side = 0; side < 2; ++side) {
      arm_to(p->arms[side], start - 4, start + 8, pose::run);
      arm_to(p->arms[side], stop - 10, stop + 8, rest_pose(p->arms[side]));
    }
    p->arm_swing_gain.move(start - 4, start + 8, 0.9);
    p->arm_swing_gain.move(stop - 10, stop + 8, 0.45);
    p->bend.pulse(start - 4, start + 10, stop - 12, stop + 6, uniform(r, 0.12, 0.22));
  }
  const double flee_start = s.b.steps.empty() ? 0.0 : s.b.steps.back().t0 - 20;
  s.b.look_w.move(flee_start, flee_start + 10, 0.25);
  s.end += uniform(r, 10, 20);
}

void kind_pat_shoulder(Scene& s) {
  Rng& r = s.rng;
  s.first_realised = 1;
  s.facts.hand = chance(r, 0.7) ? kRight : kLeft;
  const int ha = s.facts.hand, shoulder_b = ha == kRight ? l_shoulder : r_shoulder;
  // The distance at which a's shoulder is 0.86 arm lengths from the top of b's shoulder (upright).
  const double reach = 0.86 * s.a.body.arm_length;
  double lo = 0.2, hi = 1.5;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    const V3 sa = rest_point(s.a.body, {0, 0, 0}, 0, ha == kLeft ? l_shoulder : r_shoulder);
    const V3 sb = rest_point(s.b.body, {0, 0, mid}, kPi, shoulder_b) + V3{0, 0.06 * s.b.body.scale, -0.03};
    (norm(sb - sa) > reach ? hi : lo) = mid;
  }
  const double d = std::max(0.38 * 0.5 * (s.a.body.scale + s.b.body.scale), 0.5 * (lo + hi));
  const bool far = chance(r, 0.5);
  s.facts.distance = far ? 1 : -1;
  s.face_to_face(d + (far ? uniform(r, 0.8, 2.0) : uniform(r, 0.0, 0.04)), far ? 0.25 : 0.08);
  // b is downcast from the start.
  s.b.bend = Curve(uniform(r, 0.15, 0.28));
  s.b.neck_pitch = Curve(uniform(r, 0.25, 0.4));
  s.b.look_w = Curve(0.0);
  const double stand = s.approach(uniform(r, 6, 15), d);
  const double ta = stand + uniform(r, 0, 8), arrive = ta + uniform(r, 14, 20);
  s.facts.repeats = uniform_int(r, 2, 4);
  const double amp = s.amp(0.015, 0.045), freq = uniform(r, 1.5, 2.5);
  const double tr = arrive + s.facts.repeats * kFps / freq;
  const Person* b = &s.b;
  Arm& arm = s.a.arms[ha];
  arm.world = [b, shoulder_b, arrive, tr, amp, freq](int t) {
    const double yaw = b->yaw_at(t);
    const double tap = window(t, arrive, arrive + 4, tr - 4, tr) * amp *
                       (0.5 + 0.5 * std::sin(2 * kPi * freq * (t - arrive) / kFps - kPi / 2));
    return b->joints[t][shoulder_b] + yaw_forward(yaw) * 0.03 + V3{0, 0.06 * b->body.scale + tap, 0};
  };
  arm_to(arm, ta, arrive, ArmPose{0.0, -0.1, 0.7, 0.8, -1.0, -0.2});
  grab(arm, ta + 4, arrive);
  let_go(arm, tr, tr + 16);
  arm_to(arm, tr, tr + 20, rest_pose(arm));
  s.a.bend.pulse(ta, arrive, tr, tr + 16, uniform(r, 0.1, 0.18));
  s.a.neck_pitch.pulse(ta, arrive, tr, tr + 16, 0.1);
  // b looks up at a after a moment and straightens once the hand is gone.
  const double up = s.react(arrive, 10, 25);
  s.b.neck_pitch.move(up, up + 18, 0.0);
  s.b.look_w.move(up, up + 18, 0.7);
  s.b.bend.move(tr + 4, tr + 24, uniform(r, 0.0, 0.06));
  s.add_contact(wrist(ha), shoulder_b, arrive, tr);
  s.end = std::max(tr + 30, up + 26);
}

void kind_point(Scene& s) {
  Rng& r = s.rng;
  s.facts.hand = chance(r, 0.7) ? kRight : kLeft;
  s.facts.turn = chance(r, 0.75) ? (s.facts.hand == kLeft ? 1 : -1) : (s.facts.hand == kLeft ? -1 : 1);
  s.face_to_face(uniform(r, 1.0, 2.2), 0.2);
  const double angle = s.a.start_yaw + s.facts.turn * uniform(r, 0.7, 1.5);
  const V3 target = s.a.start + yaw_forward(angle) * uniform(r, 3.0, 8.0) + V3{0, uniform(r, 0.3, 2.5), 0};
  const double ta = uniform(r, 8, 25), up = ta + uniform(r, 10, 16), hold = up + uniform(r, 35, 60);
  const Person* a = &s.a;
  const int side = s.facts.hand;
  Arm& arm = s.a.arms[side];
  arm.world = [a, target, side](int t) {
    const V3 sh = rest_point(a->body, a->root_at(t), a->yaw_at(t), side == kLeft ? l_shoulder : r_shoulder);
    return sh + normalized(target - sh) * (0.95 * a->body.arm_length);
  };
  arm_to(arm, ta, up, ArmPose{0.3, 0.0, 0.6, 0.6, -1.0, -0.2});
  grab(arm, ta + 3, up);
  let_go(arm, hold, hold + 14);
  arm_to(arm, hold, hold + 18, rest_pose(arm));
  look_toward(s.a, s.b, target, ta - 6, ta + 4, hold + 10, hold + 24);
  s.a.twist.pulse(ta, up, hold, hold + 16, s.facts.turn * uniform(r, 0.1, 0.25));
  // b turns to look: head and trunk, and the feet when the target is far round.
  const double tb = s.react(up - 4, 6, 16);
  const V3 cb = centre_of(s.b);
  const double want = yaw_towards(cb, target);
  const double rel = wrap_angle(want - s.b.stance_yaw);
  double look_end = hold + uniform(r, 10, 30);
  if (std::abs(rel) > 1.0) {
    const double turned = walk_to(s.b, tb + 4, cb, s.b.stance_yaw + rel * uniform(r, 0.6, 0.85), Gait::shuffle(r));
    look_end = std::max(look_end, turned + 20);
  } else {
    s.b.twist.pulse(tb, tb + 14, look_end, look_end + 16, rel * 0.5);
  }
  look_toward(s.b, s.a, target, tb, tb + 12, look_end, look_end + 16);
  s.b.look_w.pulse(tb, tb + 12, look_end, look_end + 16, 1.0);
  s.end = look_end + 20;
}

}  // namespace hitmm::synth
