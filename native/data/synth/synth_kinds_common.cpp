#include <algorithm>

#include "hitmm/motion/skeleton.h"
#include "synth_kinds.h"

namespace hitmm::synth {

ArmPose rest_pose(const Arm& arm) {
  return {arm.out.at(-1), arm.up.at(-1), arm.fwd.at(-1), arm.pole_out.at(-1), arm.pole_up.at(-1),
          arm.pole_fwd.at(-1)};
}

void arm_to(Arm& arm, double t0, double t1, const ArmPose& p) {
  arm.out.move(t0, t1, p.out);
  arm.up.move(t0, t1, p.up);
  arm.fwd.move(t0, t1, p.fwd);
  arm.pole_out.move(t0, t1, p.pole_out);
  arm.pole_up.move(t0, t1, p.pole_up);
  arm.pole_fwd.move(t0, t1, p.pole_fwd);
  arm.swing.move(t0, t1, p.up > -0.7 ? 0.2 : 1.0);
}

void grab(Arm& arm, double t0, double t1) { arm.world_w.move(t0, t1, 1.0); }
void let_go(Arm& arm, double t0, double t1) { arm.world_w.move(t0, t1, 0.0); }

V3 live_meeting_point(const Scene& s, int side_a, int side_b, double height, int t) {
  const V3 sa = rest_point(s.a.body, s.a.root_at(t), s.a.yaw_at(t), side_a == kLeft ? l_shoulder : r_shoulder);
  const V3 sb = rest_point(s.b.body, s.b.root_at(t), s.b.yaw_at(t), side_b == kLeft ? l_shoulder : r_shoulder);
  const double la = s.a.body.arm_length, lb = s.b.body.arm_length;
  const V3 m = sa + (sb - sa) * (la / (la + lb));
  return {m.x, height, m.z};
}

void look_toward(Person& p, const Person& other, V3 target, double t0, double t1, double t2, double t3) {
  const Person* o = &other;
  p.look_at = [o, target, t0, t1, t2, t3](int t) {
    return lerp(head_point(*o, t), target, window(t, t0, t1, t2, t3));
  };
}

double min_root_distance(const Scene& s, int frames) {
  Person a = s.a, b = s.b;
  a.frames = b.frames = frames;
  plan_locomotion(a);
  plan_locomotion(b);
  double best = 1e9;
  for (int t = 0; t < frames; ++t) best = std::min(best, norm(a.root[t] - b.root[t]));
  return best;
}

}  // namespace hitmm::synth

namespace hitmm::synth {

void side_by_side(Scene& s, int side, double gap) {
  const double yaw = uniform(s.rng, -0.2, 0.2);
  s.a.place({0, 0, 0}, yaw);
  s.b.place(yaw_left(yaw) * (side_sign(side) * gap) + yaw_forward(yaw) * uniform(s.rng, -0.05, 0.05), yaw);
}

double jump(Person& p, double t0, double height) {
  const double dip = t0 + 8, take = dip + 5, top = take + 7, land = top + 7, settle = land + 10;
  const double s = p.body.scale;
  p.crouch.move(t0, dip, 0.1 * s);
  p.crouch.move(dip, take, 0.0);
  p.crouch.move(take, top, -height);
  p.crouch.move(top, land, 0.0);
  p.crouch.move(land, land + 4, 0.07 * s);
  p.crouch.move(land + 4, settle, 0.0);
  for (FootLift& f : p.feet) {
    f.out = Curve(p.body.stance_half_width);
    f.w.move(take - 3, take, 1.0);
    f.up.move(take - 1, top, height);
    f.up.move(top, land, 0.0);
    f.w.move(land, land + 2, 0.0);
  }
  p.bend.pulse(t0, dip, dip + 2, take, 0.25);
  return settle;
}

Strike strike(Person& att, const Person& def, int side, double tp, bool blocked, Rng& r) {
  const double hit = tp + uniform(r, 5, 8), back = hit + uniform(r, 3, 6);
  const V3 aim = head_point(def, 0) - V3{0, 0.05, 0};
  const V3 from = normalized(flat(att.root_at(0) - aim));
  const double stop = (blocked ? 0.16 : 0.0) * def.body.scale;
  Arm& fist = att.arms[side];
  fist.world = [aim, from, stop](int) { return aim + from * stop; };
  grab(fist, tp, hit);
  let_go(fist, back, back + uniform(r, 8, 12));
  att.twist.pulse(tp - 2, hit, back, back + 12, side_sign(side) * -uniform(r, 0.25, 0.4));
  return {hit, back, back + 12, aim + from * stop};
}

void block_fist(Scene& s, Person& def, int def_side, int att_side, const Strike& hit, double from) {
  Arm& guard = def.arms[def_side];
  const Person& att = &def == &s.b ? s.a : s.b;
  const bool att_first = (&att == &s.a) == (s.first_realised == 0);
  const V3 at = hit.fist;
  const Person* a = &att;
  const int fist = wrist_joint(att_side);
  // The fist as realised when the attacker is realised first, else where it was aimed to stop.
  guard.world = [a, fist, at, att_first](int t) { return att_first ? a->joints[t][fist] : at; };
  grab(guard, std::min(from, hit.hit - 3), hit.hit);
  let_go(guard, hit.back, hit.back + 8);
  const bool def_is_b = &def == &s.b;
  s.add_contact(wrist_joint(def_is_b ? att_side : def_side), wrist_joint(def_is_b ? def_side : att_side), hit.hit,
                hit.back);
}

void relax_after_exchange(Scene& s, double relax) {
  for (int k = 0; k < 2; ++k) {
    arm_to(s.a.arms[k], relax, relax + 15, rest_pose(s.a.arms[k]));
    arm_to(s.b.arms[k], relax + 3, relax + 18, rest_pose(s.b.arms[k]));
  }
  s.a.crouch.move(relax, relax + 15, 0.0);
  s.b.crouch.move(relax + 3, relax + 18, 0.0);
  s.end = relax + 20;
}

}  // namespace hitmm::synth
