// Talking kinds: a conversation with hand gestures, a quarrel with angry gestures, comforting
// with one hand or both hands on the other's shoulders.
#include "hitmm/motion/skeleton.h"
#include "synth_kinds.h"

namespace hitmm::synth {

namespace {

constexpr ArmPose gesture{0.22, -0.5, 0.45, 0.6, -1.0, -0.2};
constexpr ArmPose jab{0.05, -0.2, 0.7, 0.6, -1.0, -0.2};

// One speaking turn of `p` on [t0, t0 + dur]: one or both hands gesture with `gain` (arm lengths)
// at `freq` Hz; the listener nods now and then. Returns the end of the turn.
double speak(Person& p, Person& listener, double t0, double dur, double gain, double freq, bool angry, Rng& r) {
  const bool both = chance(r, 0.5);
  const int main_side = chance(r, 0.6) ? kRight : kLeft;
  const double t1 = t0 + dur;
  for (int side = 0; side < 2; ++side) {
    if (!both && side != main_side) continue;
    Arm& arm = p.arms[side];
    const ArmPose rest = rest_pose(arm);
    arm_to(arm, t0, t0 + uniform(r, 8, 12), angry && side == main_side ? jab : gesture);
    arm.up.oscillate(t0 + 6, t1, gain * uniform(r, 0.7, 1.0), freq * uniform(r, 0.85, 1.15), uniform(r, 0, 6.28), 6);
    arm.out.oscillate(t0 + 6, t1, 0.5 * gain, 0.5 * freq, uniform(r, 0, 6.28), 6);
    if (angry) arm.fwd.oscillate(t0 + 6, t1, 0.8 * gain, freq, 0, 4);
    arm_to(arm, t1, t1 + uniform(r, 10, 14), rest);
  }
  p.neck_pitch.oscillate(t0, t1, uniform(r, 0.03, 0.06), uniform(r, 0.8, 1.4));
  if (angry) {
    p.bend.pulse(t0, t0 + 8, t1 - 6, t1 + 6, uniform(r, 0.12, 0.2));
    listener.bend.pulse(t0 + 4, t0 + 12, t1 - 6, t1 + 6, -uniform(r, 0.05, 0.12));
  } else {
    const double nod = t0 + uniform(r, 10, 25);
    listener.neck_pitch.pulse(nod, nod + 6, nod + 8, nod + 14, uniform(r, 0.1, 0.18));
  }
  return t1;
}

void talk(Scene& s, bool angry) {
  Rng& r = s.rng;
  s.face_to_face(angry ? uniform(r, 0.9, 1.3) : uniform(r, 1.0, 1.6), 0.2);
  const int turns = uniform_int(r, 3, 4);
  const double gain = angry ? s.amp(0.18, 0.3) : s.amp(0.06, 0.2);
  const double freq = angry ? uniform(r, 2.2, 3.0) : uniform(r, 1.2, 2.0);
  double t = uniform(r, 6, 14);
  for (int k = 0; k < turns; ++k) {
    Person& p = k % 2 == 0 ? s.a : s.b;
    Person& other = k % 2 == 0 ? s.b : s.a;
    if (k > 0) t = s.react(t, 2, 8);
    const double dur = angry ? uniform(r, 28, 45) : uniform(r, 35, 60);
    // An angry speaker steps in at the start of the first turn.
    if (angry && k == 0) {
      const V3 c = stance_centre(p), c2 = stance_centre(other);
      walk_to(p, t, c + normalized(flat(c2 - c)) * uniform(r, 0.12, 0.22), p.stance_yaw, Gait::shuffle(r));
    }
    t = speak(p, other, t, dur, gain, freq, angry, r);
  }
  s.end = t + 16;
}

}  // namespace

void kind_converse(Scene& s) { talk(s, false); }

void kind_quarrel(Scene& s) {
  talk(s, true);
  s.a.lean = uniform(s.rng, 0.04, 0.08);
}

void kind_comfort(Scene& s) {
  Rng& r = s.rng;
  s.first_realised = 1;
  s.facts.variant = chance(r, 0.5) ? 1 : 0;  // 1: both hands on both shoulders
  s.facts.hand = s.facts.variant == 1 ? -1 : (chance(r, 0.7) ? kRight : kLeft);
  // The distance at which a's shoulder is 0.8 arm lengths from the top of b's facing shoulder.
  const double reach = 0.8 * s.a.body.arm_length;
  double lo = 0.2, hi = 1.5;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    const V3 sa = rest_point(s.a.body, {0, 0, 0}, 0, r_shoulder);
    const V3 sb = rest_point(s.b.body, {0, 0, mid}, kPi, l_shoulder) + V3{0, 0.06 * s.b.body.scale, -0.03};
    (norm(sb - sa) > reach ? hi : lo) = mid;
  }
  const double d = std::max(0.38 * 0.5 * (s.a.body.scale + s.b.body.scale), 0.5 * (lo + hi));
  const bool far = chance(r, 0.4);
  s.facts.distance = far ? 1 : 0;
  s.face_to_face(d + (far ? uniform(r, 0.8, 2.0) : uniform(r, 0.0, 0.04)), far ? 0.25 : 0.06);
  s.b.bend = Curve(uniform(r, 0.15, 0.28));
  s.b.neck_pitch = Curve(uniform(r, 0.25, 0.45));
  s.b.look_w = Curve(0.0);
  const double stand = s.approach(uniform(r, 6, 15), d);
  const double ta = stand + uniform(r, 0, 8), arrive = ta + uniform(r, 14, 20);
  const double tr = arrive + uniform(r, 45, 80);
  const Person* b = &s.b;
  for (int side = 0; side < 2; ++side) {
    if (s.facts.variant == 0 && side != s.facts.hand) continue;
    const int shoulder_b = side == kRight ? l_shoulder : r_shoulder;
    Arm& arm = s.a.arms[side];
    arm.world = [b, shoulder_b](int t) {
      return b->joints[t][shoulder_b] + yaw_forward(b->yaw_at(t)) * 0.03 + V3{0, 0.06 * b->body.scale, 0};
    };
    arm_to(arm, ta, arrive, ArmPose{0.0, -0.1, 0.7, 0.8, -1.0, -0.2});
    grab(arm, ta + 4, arrive);
    let_go(arm, tr, tr + 16);
    arm_to(arm, tr, tr + 20, rest_pose(arm));
    s.add_contact(wrist_joint(side), shoulder_b, arrive, tr);
  }
  s.a.bend.pulse(ta, arrive, tr, tr + 16, uniform(r, 0.1, 0.18));
  s.a.neck_pitch.pulse(ta, arrive, tr, tr + 16, 0.12);
  s.a.side.oscillate(arrive, tr, uniform(r, 0.01, 0.03), uniform(r, 0.3, 0.5), 0, 10);
  const double up = s.react(arrive, 15, 35);
  s.b.neck_pitch.move(up, up + 20, 0.05);
  s.b.look_w.move(up, up + 20, 0.7);
  s.b.bend.move(tr + 4, tr + 24, uniform(r, 0.0, 0.06));
  s.end = std::max(tr + 30, up + 26);
}

}  // namespace hitmm::synth
