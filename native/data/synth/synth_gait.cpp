// Footstep planning and the feet / root trajectories that follow from it.
#include <cmath>

#include "synth_body.h"

namespace hitmm::synth {

namespace {

std::vector<double> smooth_seq(const std::vector<double>& x, double sigma) {
  const int n = static_cast<int>(x.size());
  const int r = static_cast<int>(std::ceil(3 * sigma));
  std::vector<double> out(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double s = 0, total = 0;
    for (int k = -r; k <= r; ++k) {
      const double w = std::exp(-0.5 * k * k / (sigma * sigma));
      s += w * x[std::min(n - 1, std::max(0, i + k))];
      total += w;
    }
    out[i] = s / total;
  }
  return out;
}

V3 stance_point(const Person& p, V3 centre, double yaw, int foot) {
  return flat(centre) + yaw_left(yaw) * (side_sign(foot) * p.body.stance_half_width);
}

}  // namespace

Gait Gait::walk(Rng& rng, double speed) {
  Gait g;
  g.step = uniform(rng, 0.45, 0.62) * std::sqrt(speed);
  g.swing = uniform(rng, 12, 15) / std::sqrt(speed);
  g.support = uniform(rng, 3, 5) / speed;
  g.lift = uniform(rng, 0.08, 0.11);
  return g;
}

Gait Gait::run(Rng& rng) {
  Gait g;
  g.step = uniform(rng, 0.75, 0.95);
  g.swing = uniform(rng, 11, 13);
  g.support = -uniform(rng, 1.5, 3);
  g.lift = uniform(rng, 0.13, 0.17);
  g.max_turn = 0.5;
  return g;
}

Gait Gait::shuffle(Rng& rng) {
  Gait g;
  g.step = uniform(rng, 0.25, 0.35);
  g.swing = uniform(rng, 9, 11);
  g.support = uniform(rng, 2, 4);
  g.lift = uniform(rng, 0.07, 0.09);
  return g;
}

void Person::place(V3 root_position, double facing_yaw) {
  start = flat(root_position);
  start_yaw = facing_yaw;
  stance_yaw = facing_yaw;
  for (int f = 0; f < 2; ++f) stance[f] = stance_point(*this, start, facing_yaw, f);
  steps.clear();
  plan_end = 0;
}

double Person::yaw_at(double t) const {
  if (yaw.empty()) return stance_yaw;
  return yaw[std::min<size_t>(yaw.size() - 1, static_cast<size_t>(std::max(0.0, t)))];
}

V3 Person::root_at(double t) const {
  if (root.empty()) return (stance[0] + stance[1]) * 0.5;
  return root[std::min<size_t>(root.size() - 1, static_cast<size_t>(std::max(0.0, t)))];
}

double walk_to(Person& p, double t0, V3 centre, double yaw, const Gait& gait) {
  t0 = std::max(t0, p.plan_end);
  centre = flat(centre);
  const V3 c0 = (p.stance[0] + p.stance[1]) * 0.5;
  const V3 move = centre - c0;
  const double dist = norm(move);
  const double dyaw = wrap_angle(yaw - p.stance_yaw);
  if (dist < 0.02 && std::abs(dyaw) < 0.05) return t0;
  const int n = std::max({1, static_cast<int>(std::ceil(dist / gait.step)),
                          static_cast<int>(std::ceil(std::abs(dyaw) / gait.max_turn))});
  // Lead with the foot on the side of a sideways move or of a turn, so the feet never cross.
  const double lat = dot(move, yaw_left(p.stance_yaw)), fw = dot(move, yaw_forward(p.stance_yaw));
  int first = kLeft;
  if (dist > 0.05 && std::abs(lat) > 0.5 * std::abs(fw)) first = lat > 0 ? kLeft : kRight;
  else if (dist <= 0.05) first = dyaw > 0 ? kLeft : kRight;
  const double yaw0 = p.stance_yaw;
  double t = t0;
  auto add = [&](int foot, V3 c, double y) {
    p.steps.push_back({foot, t, t + gait.swing, stance_point(p, c, y, foot), y, gait.lift});
    p.stance[foot] = stance_point(p, c, y, foot);
    p.plan_end = t + gait.swing;
    t += gait.swing + gait.support;
  };
  for (int k = 1; k <= n; ++k) {
    const int foot = (k % 2 == 1) ? first : 1 - first;
    add(foot, c0 + move * (static_cast<double>(k) / n), yaw0 + dyaw * k / n);
  }
  const int last = (n % 2 == 1) ? first : 1 - first;
  add(1 - last, centre, yaw0 + dyaw);
  p.stance_yaw = yaw0 + dyaw;
  return p.plan_end;
}

void plan_locomotion(Person& p) {
  const int T = p.frames;
  const Body& b = p.body;
  for (int f = 0; f < 2; ++f) {
    p.ankle[f].assign(T, V3{});
    p.foot_yaw[f].assign(T, 0.0);
    p.planted[f].assign(T, true);
    V3 pos = stance_point(p, p.start, p.start_yaw, f);
    double fy = p.start_yaw;
    std::vector<const Step*> mine;
    for (const Step& s : p.steps) {
      if (s.foot == f) mine.push_back(&s);
    }
    size_t next = 0;
    for (int t = 0; t < T; ++t) {
      while (next < mine.size() && t >= mine[next]->t1) {
        pos = mine[next]->to;
        fy = mine[next]->yaw;
        ++next;
      }
      V3 a{pos.x, b.ankle_rest_y, pos.z};
      double yaw = fy;
      if (next < mine.size() && t > mine[next]->t0) {
        const Step& s = *mine[next];
        const double u = (t - s.t0) / (s.t1 - s.t0);
        // Lift first, travel while high, come down last: no sliding near the ground.
        const V3 h = lerp(pos, s.to, ease((u - 0.2) / 0.6));
        a = {h.x, b.ankle_rest_y + s.lift * std::pow(std::sin(kPi * u), 0.6), h.z};
        yaw = fy + wrap_angle(s.yaw - fy) * ease(u);
        p.planted[f][t] = false;
      }
      p.ankle[f][t] = a;
      p.foot_yaw[f][t] = yaw + side_sign(f) * 0.08;
    }
  }
  // Root: between the feet, pulled sideways toward the supporting foot, then smoothed.
  std::vector<double> rx(T), rz(T), ys(T), yc(T);
  for (int t = 0; t < T; ++t) {
    const V3 l = p.ankle[kLeft][t], r = p.ankle[kRight][t];
    V3 mid = flat((l + r) * 0.5);
    const double yl = p.foot_yaw[kLeft][t] - 0.08, yr = p.foot_yaw[kRight][t] + 0.08;
    const double yaw = std::atan2(std::sin(yl) + std::sin(yr), std::cos(yl) + std::cos(yr));
    if (p.planted[kLeft][t] != p.planted[kRight][t]) {
      const V3 support = flat(p.planted[kLeft][t] ? l : r);
      const V3 side = yaw_left(yaw);
      mid = mid + side * (0.3 * dot(support - mid, side));
    }
    rx[t] = mid.x;
    rz[t] = mid.z;
    ys[t] = yaw;
  }
  for (int t = 1; t < T; ++t) ys[t] = ys[t - 1] + wrap_angle(ys[t] - ys[t - 1]);
  rx = smooth_seq(rx, 3.0);
  rz = smooth_seq(rz, 3.0);
  ys = smooth_seq(ys, 3.0);
  p.root.assign(T, V3{});
  p.yaw.assign(T, 0.0);
  for (int t = 0; t < T; ++t) {
    p.root[t] = {rx[t], 0.0, rz[t]};
    p.yaw[t] = ys[t];
  }
}

}  // namespace hitmm::synth
