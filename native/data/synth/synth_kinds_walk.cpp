// Walking together and past each other: arm in arm, side by side, leading by the hand, passing
// each other, bumping into each other.
#include "hitmm/motion/skeleton.h"
#include "synth_kinds.h"

namespace hitmm::synth {

namespace {

// Both walk `length` metres straight ahead, a first and b `delay` frames later, with one gait.
double walk_together(Scene& s, double t0, double length, double delay, const Gait& g, double lead = 0.0) {
  const V3 ahead = yaw_forward(s.a.stance_yaw);
  const double a_done = walk_to(s.a, t0, stance_centre(s.a) + ahead * (length + lead), s.a.stance_yaw, g);
  const double b_done = walk_to(s.b, t0 + delay, stance_centre(s.b) + ahead * length, s.b.stance_yaw, g);
  return std::max(a_done, b_done);
}

}  // namespace

void kind_arm_in_arm(Scene& s) {
  Rng& r = s.rng;
  s.first_realised = 1;
  const int b_side = chance(r, 0.5) ? kLeft : kRight;  // where b walks, seen from a
  s.facts.variant = b_side;
  const int ha = b_side, hb = 1 - b_side;
  side_by_side(s, b_side, uniform(r, 0.52, 0.58) * 0.5 * (s.a.body.scale + s.b.body.scale));
  const double ta = uniform(r, 6, 14), linked = ta + uniform(r, 14, 18);
  Arm& bent = s.b.arms[hb];
  arm_to(bent, s.react(ta, 2, 6), linked, ArmPose{0.2, -0.62, 0.35, 0.9, -0.6, -0.2});
  bent.swing.move(ta, linked, 0.1);
  const Person* b = &s.b;
  const int elbow_b = elbow_joint(hb);
  Arm& hook = s.a.arms[ha];
  hook.world = [b, elbow_b](int t) { return b->joints[t][elbow_b] + yaw_forward(b->yaw_at(t)) * 0.05 + V3{0, -0.02, 0}; };
  arm_to(hook, ta, linked, ArmPose{-0.05, -0.55, 0.4, 0.9, -0.8, -0.2});
  grab(hook, ta + 4, linked);
  Gait g = Gait::walk(r, 0.85);
  const double done = walk_together(s, linked + uniform(r, 4, 10), uniform(r, 2.0, 4.0), uniform(r, 2, 4), g);
  const double tr = done + uniform(r, 10, 20);
  let_go(hook, tr, tr + 14);
  arm_to(hook, tr, tr + 18, rest_pose(hook));
  arm_to(bent, tr + 4, tr + 20, rest_pose(bent));
  for (Person* p : {&s.a, &s.b}) p->look_w = Curve(0.3);
  s.add_contact(wrist_joint(ha), elbow_b, linked, tr);
  s.end = tr + 22;
}

void kind_side_by_side(Scene& s) {
  Rng& r = s.rng;
  s.facts.variant = chance(r, 0.5) ? kLeft : kRight;
  side_by_side(s, s.facts.variant, uniform(r, 0.6, 0.9));
  Gait g = Gait::walk(r, s.facts.emotion == kShy ? 0.8 : 1.0);
  const double done = walk_together(s, uniform(r, 6, 16), uniform(r, 2.5, 5.0), uniform(r, 4, 12), g);
  for (Person* p : {&s.a, &s.b}) p->look_w = Curve(uniform(r, 0.15, 0.35));
  const double glance = uniform(r, 20, std::max(25.0, done - 20));
  s.a.look_w.pulse(glance, glance + 8, glance + 20, glance + 30, 0.8);
  s.b.look_w.pulse(glance + 6, glance + 14, glance + 24, glance + 34, 0.8);
  s.end = done + uniform(r, 12, 24);
}

void kind_lead_by_hand(Scene& s) {
  Rng& r = s.rng;
  const int b_side = chance(r, 0.5) ? kLeft : kRight;
  s.facts.variant = b_side;
  const int ha = b_side, hb = 1 - b_side;
  side_by_side(s, b_side, uniform(r, 0.62, 0.7) * 0.5 * (s.a.body.scale + s.b.body.scale));
  const double h = s.hand_height(uniform(r, 0.62, 0.7));
  const double ta = uniform(r, 6, 14), arrive_a = ta + uniform(r, 12, 16);
  const double tb = s.react(ta + 2, 3, 8), arrive_b = tb + uniform(r, 10, 14);
  const double tc = std::max(arrive_a, arrive_b);
  const Scene* sp = &s;
  auto point = [sp, ha, hb, h](int t) { return live_meeting_point(*sp, ha, hb, h, t); };
  Gait g = Gait::walk(r, 0.9);
  const double done = walk_together(s, tc + uniform(r, 4, 8), uniform(r, 2.5, 4.5), uniform(r, 2, 4), g,
                                    uniform(r, 0.05, 0.12));
  const double tr = done + uniform(r, 8, 16);
  for (int who = 0; who < 2; ++who) {
    Person& p = who == 0 ? s.a : s.b;
    Arm& arm = p.arms[who == 0 ? ha : hb];
    arm.world = point;
    arm_to(arm, who == 0 ? ta : tb, who == 0 ? arrive_a : arrive_b, pose::reach);
    grab(arm, (who == 0 ? ta : tb) + 4, who == 0 ? arrive_a : arrive_b);
    let_go(arm, tr + who * 2, tr + who * 2 + 14);
    arm_to(arm, tr + who * 2, tr + who * 2 + 20, rest_pose(arm));
    arm.swing = Curve(0.1);
  }
  s.b.look_w = Curve(0.2);
  s.add_contact(wrist_joint(ha), wrist_joint(hb), tc, tr);
  s.end = tr + 22;
}

void kind_pass_by(Scene& s) {
  Rng& r = s.rng;
  const double gap = uniform(r, 4.0, 6.0), lateral = (chance(r, 0.5) ? 1 : -1) * uniform(r, 0.7, 1.0);
  s.facts.variant = uniform_int(r, 0, 1);  // 1: they nod as they pass
  s.a.place({0, 0, 0}, uniform(r, -0.05, 0.05));
  s.b.place({lateral, 0, gap}, kPi + uniform(r, -0.05, 0.05));
  const double t0 = uniform(r, 5, 15), tb = s.react(t0, 6, 18);
  Gait ga = Gait::walk(r), gb = Gait::walk(r);
  const double beyond = uniform(r, 0.8, 1.5);
  const double a_done = walk_to(s.a, t0, {0, 0, gap + beyond}, 0.0, ga);
  const double b_done = walk_to(s.b, tb, {lateral, 0, -beyond}, kPi, gb);
  for (Person* p : {&s.a, &s.b}) p->look_w = Curve(uniform(r, 0.2, 0.5));
  if (s.facts.variant == 1) {
    const double mid = 0.5 * (t0 + a_done) - 10;
    s.a.look_w.pulse(mid - 10, mid, mid + 10, mid + 20, 0.9);
    s.b.look_w.pulse(mid - 6, mid + 4, mid + 12, mid + 22, 0.9);
    s.a.neck_pitch.pulse(mid, mid + 5, mid + 7, mid + 13, 0.2);
    s.b.neck_pitch.pulse(mid + 4, mid + 9, mid + 11, mid + 17, 0.2);
  }
  s.end = std::max(a_done, b_done) + uniform(r, 8, 16);
}

void kind_bump(Scene& s) {
  Rng& r = s.rng;
  const double gap = uniform(r, 3.0, 4.5);
  // Right shoulders meet: a faces +Z, b faces -Z on a line to a's right, and b's stance ends where
  // its right shoulder is just ahead of a's (offset: from a's final centre to b's).
  const V3 sa = s.a.body.rest(r_shoulder), sb = rotate(rot_y(kPi), s.b.body.rest(r_shoulder));
  const V3 offset = flat(sa - sb) + V3{0, 0, 0.1 * 0.5 * (s.a.body.scale + s.b.body.scale)};
  const double reach_x = offset.x, z_gap = offset.z;
  s.a.place({0, 0, 0}, 0.0);
  s.b.place({reach_x, 0, gap}, kPi);
  const double meet = uniform(r, 0.55, 0.65) * gap;
  Gait ga = Gait::walk(r), gb = Gait::walk(r);
  const double t0 = uniform(r, 5, 12);
  const double a_done = walk_to(s.a, t0, {0, 0, meet - 0.5 * z_gap}, 0.0, ga);
  Person probe = s.b;
  const double b_len = walk_to(probe, 0, {reach_x, 0, meet + 0.5 * z_gap}, kPi, gb);
  const double tb = std::max(t0 + 8, a_done - b_len);
  const double b_done = walk_to(s.b, tb, {reach_x, 0, meet + 0.5 * z_gap}, kPi, gb);
  const double hit = std::max(a_done, b_done);
  // Neither looks where they go until the bump.
  s.a.look_w = Curve(0.0);
  s.b.look_w = Curve(0.0);
  s.a.neck_pitch = Curve(uniform(r, 0.25, 0.4));
  s.b.neck_yaw = Curve(uniform(r, -0.6, -0.3));
  for (Person* p : {&s.a, &s.b}) {
    const double t = p == &s.a ? hit + 4 : hit + 5;
    p->twist.pulse(t, t + 5, t + 12, t + 28, -uniform(r, 0.3, 0.5));
    p->side.pulse(t, t + 5, t + 12, t + 26, uniform(r, 0.05, 0.1));
    p->neck_pitch.move(t + 2, t + 10, 0.0);
    p->neck_yaw.move(t + 2, t + 10, 0.0);
    p->look_w.move(t + 4, t + 14, 0.8);
    for (Arm& arm : p->arms) {
      arm_to(arm, t + 1, t + 6, pose::flail);
      arm_to(arm, t + 14, t + 30, rest_pose(arm));
    }
  }
  Gait back = Gait::shuffle(r);
  const double a_back = walk_to(s.a, hit + 10, {0, 0, meet - 0.5 * z_gap - uniform(r, 0.2, 0.35)}, 0.0, back);
  const double b_back = walk_to(s.b, hit + 12, {reach_x, 0, meet + 0.5 * z_gap + uniform(r, 0.2, 0.35)}, kPi, back);
  s.add_contact(r_shoulder, r_shoulder, hit, hit + 4);
  s.end = std::max(a_back, b_back) + uniform(r, 20, 35);
}

}  // namespace hitmm::synth
