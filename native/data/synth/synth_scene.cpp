#include "synth_scene.h"

#include <ATen/ATen.h>

#include "hitmm/motion/skeleton.h"
#include "synth_retime.h"

namespace hitmm::synth {

V3 rest_point(const Body& body, V3 centre, double yaw, int j) {
  return flat(centre) + rotate(rot_y(yaw), body.rest(j));
}

V3 head_point(const Person& p, double t) {
  return p.root_at(t) + V3{0, p.body.rest(head).y, 0};
}

Scene::Scene(Rng& r) : rng(r) {
  for (Person* p : {&a, &b}) {
    p->body = make_body(rng);
    p->breath_phase = uniform(rng, 0, 2 * kPi);
    p->breath_rate = uniform(rng, 0.2, 0.33);
    p->sway_phase = uniform(rng, 0, 2 * kPi);
    p->sway_amp = uniform(rng, 0.006, 0.02);
    p->arm_swing_gain = Curve(uniform(rng, 0.35, 0.6));
    for (Arm& arm : p->arms) {
      arm.out = Curve(uniform(rng, 0.06, 0.16));
      arm.fwd = Curve(uniform(rng, 0.02, 0.12));
    }
  }
  a.look_at = [this](int t) { return head_point(b, t); };
  b.look_at = [this](int t) { return head_point(a, t); };
}

void Scene::face_to_face(double distance, double yaw_error) {
  a.place({0, 0, 0}, uniform(rng, -yaw_error, yaw_error));
  b.place({uniform(rng, -0.1, 0.1) * std::min(1.0, distance / 2.0), 0, distance}, kPi + uniform(rng, -yaw_error, yaw_error));
}

double Scene::react(double t, double lo, double hi) { return t + uniform(rng, lo, hi); }

double Scene::approach(double t0, double distance) {
  const V3 ca = (a.stance[0] + a.stance[1]) * 0.5, cb = (b.stance[0] + b.stance[1]) * 0.5;
  const V3 dir = normalized(flat(cb - ca));
  const V3 goal = cb - dir * distance;
  double done = t0;
  if (norm(goal - ca) > 0.08) {
    facts.approach = true;
    done = walk_to(a, t0, goal, yaw_towards(ca, cb), Gait::walk(rng));
  } else {
    done = walk_to(a, t0, ca, yaw_towards(ca, cb), Gait::shuffle(rng));
  }
  // b turns to face a once a has started to come closer; a standing start leaves b as it is
  // unless it faces well away.
  const double face = yaw_towards(cb, goal);
  if (std::abs(wrap_angle(face - b.stance_yaw)) > (facts.approach ? 0.08 : 0.2)) {
    done = std::max(done, walk_to(b, react(t0 + 24), cb, face, Gait::shuffle(rng)));
  }
  return done;
}

namespace {

V3 shoulder_of(const Person& p, int side) {
  return rest_point(p.body, (p.stance[0] + p.stance[1]) * 0.5, p.stance_yaw,
                    side == kLeft ? l_shoulder : r_shoulder);
}

}  // namespace

V3 Scene::meeting_point(int side_a, int side_b, double height) const {
  const V3 sa = shoulder_of(a, side_a), sb = shoulder_of(b, side_b);
  const double la = a.body.arm_length, lb = b.body.arm_length;
  const V3 m = sa + (sb - sa) * (la / (la + lb));
  return {m.x, height, m.z};
}

double Scene::contact_distance(int side_a, int side_b, double height, double frac) const {
  double lo = 0.2, hi = 2.5;
  for (int it = 0; it < 40; ++it) {
    const double d = 0.5 * (lo + hi);
    const V3 sa = rest_point(a.body, {0, 0, 0}, 0, side_a == kLeft ? l_shoulder : r_shoulder);
    const V3 sb = rest_point(b.body, {0, 0, d}, kPi, side_b == kLeft ? l_shoulder : r_shoulder);
    const double la = a.body.arm_length, lb = b.body.arm_length;
    V3 m = sa + (sb - sa) * (la / (la + lb));
    m.y = height;
    const double need = std::max(norm(m - sa) / la, norm(m - sb) / lb);
    (need > frac ? hi : lo) = d;
  }
  return std::max(0.5 * (lo + hi), 0.4 * 0.5 * (a.body.scale + b.body.scale));
}

double Scene::hand_height(double drop) const {
  return 0.5 * (a.body.rest(l_shoulder).y - drop * a.body.arm_length + b.body.rest(l_shoulder).y -
                drop * b.body.arm_length);
}

double Scene::shoulder_height() const {
  return 0.5 * (a.body.rest(l_shoulder).y + b.body.rest(l_shoulder).y);
}

double Scene::amp(double lo, double hi) {
  const double third = (hi - lo) / 3.0;
  if (facts.amplitude < 0) return uniform(rng, lo, lo + third);
  if (facts.amplitude > 0) return uniform(rng, hi - third, hi);
  return uniform(rng, lo, hi);
}

int Scene::count(int max) {
  facts.repeats = uniform_int(rng, 1, max);
  return facts.repeats;
}

void Scene::add_contact(int joint_a, int joint_b, double first, double last) {
  contacts.push_back({joint_a, joint_b, static_cast<int>(std::ceil(first)), static_cast<int>(std::floor(last))});
}

at::Tensor Scene::finish() {
  const int n = std::max(60, std::min(300, static_cast<int>(std::ceil(end + uniform(rng, 12, 40)))));
  a.frames = b.frames = n;
  plan_locomotion(a);
  plan_locomotion(b);
  Person* order[2] = {first_realised == 0 ? &a : &b, first_realised == 0 ? &b : &a};
  realise(*order[0]);
  realise(*order[1]);
  // A slower or faster clip: the realised motion resampled, at most 300 frames and at least 60.
  const int T = std::max(60, std::min(300, static_cast<int>(std::lround(n * tempo))));
  if (T != n) {
    a.joints = retime(a.joints, T);
    b.joints = retime(b.joints, T);
  }
  const double stretch = static_cast<double>(T - 1) / (n - 1);
  for (Contact& c : contacts) {
    c.first = std::max(0, std::min(T - 1, static_cast<int>(std::ceil(c.first * stretch))));
    c.last = std::max(c.first, std::min(T - 1, static_cast<int>(std::floor(c.last * stretch))));
  }
  const Quat world = rot_y(uniform(rng, -kPi, kPi));
  const V3 shift{uniform(rng, -1.0, 1.0), 0, uniform(rng, -1.0, 1.0)};
  at::Tensor out = at::empty({2, T, 22, 3}, at::kFloat);  // [2, T, 22, 3]
  float* dst = out.data_ptr<float>();
  for (const Person* p : {&a, &b}) {
    for (int t = 0; t < T; ++t) {
      for (int j = 0; j < 22; ++j) {
        const V3 v = rotate(world, p->joints[t][j]) + shift;
        *dst++ = static_cast<float>(v.x);
        *dst++ = static_cast<float>(v.y);
        *dst++ = static_cast<float>(v.z);
      }
    }
  }
  return out;
}

}  // namespace hitmm::synth
