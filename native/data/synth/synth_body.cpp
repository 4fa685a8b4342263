#include <ATen/ATen.h>

#include "hitmm/motion/skeleton.h"
#include "synth_body.h"

namespace hitmm::synth {

namespace {

const std::array<V3, 22>& default_offsets_d() {
  static const std::array<V3, 22> offsets = [] {
    std::array<V3, 22> out;
    at::Tensor t = hitmm::default_offsets().to(at::kDouble).contiguous();  // [22, 3]
    auto a = t.accessor<double, 2>();
    for (int j = 0; j < 22; ++j) out[j] = {a[j][0], a[j][1], a[j][2]};
    return out;
  }();
  return offsets;
}

enum Group { kTorso, kLegs, kArms };
Group group_of(int j) {
  switch (j) {
    case l_knee: case r_knee: case l_ankle: case r_ankle: case l_foot: case r_foot: return kLegs;
    case l_shoulder: case r_shoulder: case l_elbow: case r_elbow: case l_wrist: case r_wrist: return kArms;
    default: return kTorso;
  }
}

// Gaussian smoothing of a sequence (edges clamped).
std::vector<double> smooth(const std::vector<double>& x, double sigma) {
  const int n = static_cast<int>(x.size());
  const int r = static_cast<int>(std::ceil(3 * sigma));
  std::vector<double> w(2 * r + 1);
  double total = 0;
  for (int k = -r; k <= r; ++k) total += w[k + r] = std::exp(-0.5 * k * k / (sigma * sigma));
  std::vector<double> out(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double s = 0;
    for (int k = -r; k <= r; ++k) s += w[k + r] * x[std::min(n - 1, std::max(0, i + k))];
    out[i] = s / total;
  }
  return out;
}

}  // namespace

V3 Body::rest(int j) const {
  V3 p{0, pelvis_rest_y, 0};
  std::vector<int> chain;
  for (int k = j; k > 0; k = joint_parents[k]) chain.push_back(k);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) p = p + offsets[*it];
  return p;
}

Body make_body(Rng& rng) {
  Body b;
  b.scale = uniform(rng, 0.88, 1.12);
  const double g[3] = {b.scale * uniform(rng, 0.96, 1.04), b.scale * uniform(rng, 0.96, 1.04),
                       b.scale * uniform(rng, 0.96, 1.04)};
  const auto& d = default_offsets_d();
  for (int j = 0; j < 22; ++j) b.offsets[j] = d[j] * std::min(1.14, std::max(0.86, g[group_of(j)]));
  b.arm_length = norm(b.offsets[l_elbow]) + norm(b.offsets[l_wrist]);
  b.leg_length = norm(b.offsets[l_knee]) + norm(b.offsets[l_ankle]);
  b.ankle_rest_y = 0.015 - b.offsets[l_foot].y;
  b.stance_half_width = std::abs(b.offsets[l_hip].x) + 0.015;
  b.pelvis_rest_y = b.ankle_rest_y + b.leg_length - b.offsets[l_hip].y;
  return b;
}

void two_bone_ik(V3 base, V3 target, double l1, double l2, V3 pole, V3& middle, V3& end) {
  const V3 d = target - base;
  double dist = norm(d);
  const V3 dir = dist > 1e-9 ? d * (1.0 / dist) : V3{0, -1, 0};
  dist = std::min((l1 + l2) * (1 - 1e-6), std::max(std::abs(l1 - l2) + 1e-4, dist));
  const double c = std::min(1.0, std::max(-1.0, (l1 * l1 + dist * dist - l2 * l2) / (2 * l1 * dist)));
  const double s = std::sqrt(std::max(0.0, 1 - c * c));
  V3 perp = pole - dir * dot(pole, dir);
  if (norm(perp) < 1e-6) perp = cross(dir, std::abs(dir.y) < 0.9 ? V3{0, 1, 0} : V3{1, 0, 0});
  perp = normalized(perp);
  middle = base + dir * (l1 * c) + perp * (l1 * s);
  end = base + dir * dist;
}

void realise(Person& p) {
  const int T = p.frames;
  const Body& b = p.body;
  const auto& off = b.offsets;
  // Feet after lifts (kicks): ankle targets [T] per foot, and their pitch.
  std::vector<V3> ankle[2];
  std::vector<double> pitch[2];
  std::vector<V3> pelvis_xz(T);
  std::vector<Quat> pelvis_rot(T);
  std::vector<double> desired(T), limit(T);
  for (int t = 0; t < T; ++t) {
    const double yaw = p.yaw[t];
    const V3 fwd = yaw_forward(yaw), left = yaw_left(yaw);
    for (int f = 0; f < 2; ++f) {
      const FootLift& lift = p.feet[f];
      const double w = lift.w.at(t);
      V3 a = p.ankle[f][t];
      if (w > 0) {
        const V3 target = p.root[t] + left * (side_sign(f) * lift.out.at(t)) + fwd * lift.fwd.at(t) +
                          V3{0, b.ankle_rest_y + lift.up.at(t), 0};
        a = lerp(a, target, w);
      }
      ankle[f].push_back(a);
      pitch[f].push_back(lift.pitch.at(t));
    }
    const double bend = p.bend.at(t) + p.lean;
    const double sway = p.sway_amp * std::sin(2 * kPi * 0.11 * t / kFps + p.sway_phase);
    pelvis_xz[t] = p.root[t] + fwd * (p.shift_fwd.at(t) - 0.10 * b.scale * bend) +
                   left * (p.shift_lat.at(t) + sway);
    pelvis_rot[t] = ypr(yaw + 0.35 * p.twist.at(t), 0.3 * bend, 0.3 * p.side.at(t));
    desired[t] = b.ankle_rest_y - off[l_hip].y + 0.975 * b.leg_length - p.crouch.at(t);
    limit[t] = desired[t];
    for (int f = 0; f < 2; ++f) {
      if (ankle[f][t].y > b.ankle_rest_y + 0.03) continue;
      const V3 hip = rotate(pelvis_rot[t], off[f == kLeft ? l_hip : r_hip]);
      const double d = norm(flat(pelvis_xz[t] + hip - ankle[f][t]));
      const double reach = 0.985 * b.leg_length;
      const double up = d < reach ? std::sqrt(reach * reach - d * d) : 0.3 * reach;
      limit[t] = std::min(limit[t], ankle[f][t].y + up - hip.y);
    }
  }
  // Pelvis height: smooth, but never above what the planted legs reach.
  std::vector<double> y(T);
  for (int t = 0; t < T; ++t) y[t] = std::min(desired[t], limit[t]);
  for (int it = 0; it < 4; ++it) {
    y = smooth(y, 2.5);
    for (int t = 0; t < T; ++t) y[t] = std::min(y[t], limit[t]);
  }

  p.joints.assign(T, Pose{});
  const V3 z_axis{0, 0, 1};
  for (int t = 0; t < T; ++t) {
    Pose& J = p.joints[t];
    const double bend = p.bend.at(t) + p.lean, roll = p.side.at(t), twist = p.twist.at(t);
    const double breath = std::sin(2 * kPi * p.breath_rate * t / kFps + p.breath_phase);
    std::array<Quat, 22> G;
    J[pelvis] = {pelvis_xz[t].x, y[t], pelvis_xz[t].z};
    G[pelvis] = pelvis_rot[t];
    const Quat spine_local = ypr(0.65 * twist / 3, 0.7 * bend / 3, 0.7 * roll / 3);
    const int spine[3] = {spine1, spine2, spine3};
    for (int k = 0; k < 3; ++k) {
      const int j = spine[k], parent = joint_parents[j];
      G[j] = G[parent] * (k == 2 ? spine_local * rot_x(-0.012 * breath) : spine_local);
      J[j] = J[parent] + rotate(G[parent], off[j]);
    }
    // Head: turn toward look_at, within the neck's range.
    J[neck] = J[spine3] + rotate(G[spine3], off[neck]);
    double look_yaw = 0, look_pitch = 0;
    const double lw = p.look_w.at(t);
    if (p.look_at && lw > 0) {
      const V3 dir = p.look_at(t) - J[neck];
      const V3 chest_fwd = rotate(G[spine3], z_axis);
      look_yaw = std::max(-1.2, std::min(1.2, wrap_angle(std::atan2(dir.x, dir.z) -
                                                            std::atan2(chest_fwd.x, chest_fwd.z))));
      look_pitch = std::max(-0.5, std::min(0.5, -std::atan2(dir.y, norm(flat(dir))))) -
                   0.5 * std::asin(std::max(-1.0, std::min(1.0, -chest_fwd.y)));
    }
    G[neck] = G[spine3] * ypr(lw * look_yaw + p.neck_yaw.at(t), 0.6 * lw * look_pitch + p.neck_pitch.at(t) + p.head_down, 0);
    J[head] = J[neck] + rotate(G[neck], off[head]);
    // Arms.
    const V3 fwd = yaw_forward(p.yaw[t]);
    for (int s = 0; s < 2; ++s) {
      const Arm& arm = p.arms[s];
      const double ss = side_sign(s), L = b.arm_length;
      const int collar = s == kLeft ? l_collar : r_collar, shoulder = collar + 3, elbow = shoulder + 2,
                wrist = elbow + 2;
      const double up = arm.up.at(t);
      const double raise = 0.12 * std::max(0.0, up + 0.2) + 0.01 * breath;
      G[collar] = G[spine3] * rot_z(ss * raise);
      J[collar] = J[spine3] + rotate(G[spine3], off[collar]);
      J[shoulder] = J[collar] + rotate(G[collar], off[shoulder]);
      const double foot_rel = dot(ankle[s][t] - p.root[t], fwd);
      const double swing = -p.arm_swing_gain.at(t) * arm.swing.at(t) * foot_rel / L;
      V3 target = J[shoulder] + rotate(G[spine3], V3{ss * arm.out.at(t), up, arm.fwd.at(t) + swing} * L);
      const double w = arm.world_w.at(t);
      if (w > 0 && arm.world) target = lerp(target, arm.world(t), std::min(1.0, w));
      const V3 pole = rotate(G[spine3], V3{ss * arm.pole_out.at(t), arm.pole_up.at(t), arm.pole_fwd.at(t)});
      two_bone_ik(J[shoulder], target, norm(off[elbow]), norm(off[wrist]), pole, J[elbow], J[wrist]);
    }
    // Legs.
    for (int f = 0; f < 2; ++f) {
      const int hip = f == kLeft ? l_hip : r_hip, knee = hip + 3, ank = knee + 3, foot = ank + 3;
      J[hip] = J[pelvis] + rotate(G[pelvis], off[hip]);
      const double fy = p.foot_yaw[f][t];
      const V3 pole = yaw_forward(fy) + V3{0, 0.05, 0} + yaw_left(fy) * (0.1 * side_sign(f));
      two_bone_ik(J[hip], ankle[f][t], norm(off[knee]), norm(off[ank]), pole, J[knee], J[ank]);
      J[foot] = J[ank] + rotate(rot_y(fy) * rot_x(pitch[f][t]), off[foot]);
    }
  }
}

}  // namespace hitmm::synth
