// refine_contacts: root shifts, foot lock and arm IK over the windows detect_contacts finds.
#include "hitmm/sample/contact_refinement.h"

#include <ATen/ATen.h>

#include <algorithm>
#include <cmath>

#include "hitmm/motion/skeleton.h"
#include "refine_body.h"
#include "refine_math.h"

namespace hitmm {

namespace {

using refine::Body;
using refine::V3;

constexpr int kTrunk[] = {pelvis, spine1, spine2, spine3, neck, head};
// A wrist is sent no further than this fraction of the arm's length from the shoulder before the
// roots shift: a fully straight arm looks locked.
constexpr double kArmReach = 0.97;
// Radius (frames) of the max-then-mean filter that smooths root pushes without lowering them.
constexpr int64_t kPushSmoothing = 4;
// A push leaves the trunks this much beyond the clearance, for rounding.
constexpr double kPushMargin = 0.005;
constexpr int kMaxPushRounds = 3;
// A locked foot whose motion has moved max_foot_drift_m away is planted anew where the motion is,
// in a step of this many frames that lifts it by up to kReplantLift (m).
constexpr int64_t kReplantFrames = 6;
constexpr double kReplantLift = 0.03;
// How far a wrist may lie inside the other's surface (under its standoff) and be left there (m).
constexpr double kRestingDepth = 0.04;
// The foot joints whose flags drive the lock (Interaction::contacts columns) and their legs.
struct FootJoint {
  int flag, joint, hip, knee;
};
constexpr FootJoint kFeet[] = {
    {0, l_ankle, l_hip, l_knee}, {1, l_foot, l_hip, l_knee}, {2, r_ankle, r_hip, r_knee}, {3, r_foot, r_hip, r_knee}};

// How far each frame may change, 0 outside [first, end), fading in inside an interior border. [T]
std::vector<double> region_envelope(int64_t T, const RefineOptions& o) {
  const int64_t stop = o.end < 0 ? T : o.end;
  std::vector<double> env(static_cast<size_t>(T), 0.0);
  const double ramp = static_cast<double>(o.border_frames + 1);
  for (int64_t t = o.first; t < stop; ++t) {
    double e = 1.0;
    if (o.first > 0) e = std::min(e, refine::smoothstep(static_cast<double>(t - o.first + 1) / ramp));
    if (stop < T) e = std::min(e, refine::smoothstep(static_cast<double>(stop - t) / ramp));
    env[t] = e;
  }
  return env;
}

// The weight of a window on each frame: 1 inside it, smoothstep over ease_frames either side. [T]
std::vector<double> window_weight(const ContactWindow& w, int64_t T, int64_t ease, const std::vector<double>& env) {
  std::vector<double> out(static_cast<size_t>(T), 0.0);
  for (int64_t t = std::max<int64_t>(0, w.first - ease); t < std::min(T, w.last + ease + 1); ++t) {
    const int64_t outside = t < w.first ? w.first - t : t > w.last ? t - w.last : 0;
    out[t] = env[t] * refine::smoothstep(1.0 - static_cast<double>(outside) / static_cast<double>(ease + 1));
  }
  return out;
}

// Mean over [t - r, t + r] of the max over [s - r, s + r]: smooth, and never below the input.
std::vector<double> lift_and_smooth(const std::vector<double>& v, int64_t r) {
  const int64_t T = static_cast<int64_t>(v.size());
  std::vector<double> peak(v.size()), out(v.size());
  for (int64_t t = 0; t < T; ++t) {
    double m = 0;
    for (int64_t s = std::max<int64_t>(0, t - r); s <= std::min(T - 1, t + r); ++s) m = std::max(m, v[s]);
    peak[t] = m;
  }
  for (int64_t t = 0; t < T; ++t) {
    double sum = 0;
    for (int64_t s = t - r; s <= t + r; ++s) sum += peak[std::clamp<int64_t>(s, 0, T - 1)];
    out[t] = sum / static_cast<double>(2 * r + 1);
  }
  return out;
}

V3 facing(const Body& b, int64_t t) {
  const V3 across = (b.pos(t, r_hip) - b.pos(t, l_hip)) + (b.pos(t, r_shoulder) - b.pos(t, l_shoulder));
  return refine::unit_or(V3{across.z, 0, -across.x}, V3{0, 0, 1});
}

double arm_length(const Body& b, int64_t t, int wrist) {
  return b.bone_length(t, wrist) + b.bone_length(t, joint_parents[wrist]);
}

// The shares of a correction each person takes: half each, or all for the only movable one.
std::array<double, 2> shares(const RefineOptions& o) {
  if (o.movable[0] && o.movable[1]) return {0.5, 0.5};
  return {o.movable[0] ? 1.0 : 0.0, o.movable[1] ? 1.0 : 0.0};
}

// Where the wrist of a wrist_body window should rest: on the other's surface, on its own side. A
// wrist already up to kRestingDepth inside the surface rests where it is (a hand on a back lies
// between the target joints: pulling it onto one of them, a shoulder, takes it off the others);
// a deeper one comes out to that depth.
V3 body_goal(const Body& reacher, const Body& other, const ContactWindow& w, int64_t t) {
  const V3 j = other.pos(t, w.joint_b);
  const V3 wrist = reacher.pos(t, w.joint_a);
  const V3 away = refine::unit_or(wrist - j, refine::unit_or(reacher.pos(t, joint_parents[joint_parents[w.joint_a]]) - j, V3{0, 1, 0}));
  const double depth = std::clamp(refine::norm(wrist - j), std::max(0.0, w.standoff - kRestingDepth), w.standoff);
  return j + away * depth;
}

// Toward each other where an arm cannot reach its goal or the chests should meet: for each window
// its shortfall (at most max_root_shift_m per person), times the window's weight,
// so the shift is as smooth as the weight and stays inside the window and its ease.
void shift_for_contacts(Body* body[2], const std::vector<ContactWindow>& windows,
                        const std::vector<std::vector<double>>& weights, const RefineOptions& o) {
  const int64_t T = body[0]->n_frames();
  const auto share = shares(o);
  std::vector<V3> shift[2] = {std::vector<V3>(static_cast<size_t>(T)), std::vector<V3>(static_cast<size_t>(T))};
  for (size_t i = 0; i < windows.size(); ++i) {
    const ContactWindow& w = windows[i];
    const int a = w.person_a, b = 1 - a;
    const Body &A = *body[a], &B = *body[b];
    // The shortfall (m) and the direction from a to b on the ground, on frame t.
    auto shortfall = [&](int64_t t, V3& dir) {
      if (w.kind == ContactKind::chest_chest) {
        const V3 d = B.pos(t, spine3) - A.pos(t, spine3);
        dir = refine::flat(d);
        return std::max(0.0, refine::norm(d) - w.standoff);
      }
      const int sa = joint_parents[joint_parents[w.joint_a]];
      if (w.kind == ContactKind::wrist_body) {
        dir = refine::flat(B.pos(t, w.joint_b) - A.pos(t, sa));
        const V3 goal = body_goal(A, B, w, t);
        if (refine::norm(goal - A.pos(t, w.joint_a)) < 1e-6) return 0.0;  // resting: no closer
        return std::max(0.0, refine::norm(goal - A.pos(t, sa)) - kArmReach * arm_length(A, t, w.joint_a));
      }
      const int sb = joint_parents[joint_parents[w.joint_b]];
      const V3 meet = A.pos(t, w.joint_a) + share[a] * (B.pos(t, w.joint_b) - A.pos(t, w.joint_a));
      dir = refine::flat(B.pos(t, sb) - A.pos(t, sa));
      return std::max(0.0, refine::norm(meet - A.pos(t, sa)) - kArmReach * arm_length(A, t, w.joint_a)) +
             std::max(0.0, refine::norm(meet - B.pos(t, sb)) - kArmReach * arm_length(B, t, w.joint_b));
    };
    // Arms must reach on every frame of the window: its largest shortfall. Chests need to meet only
    // at their closest: its smallest (the largest pulled generated hugs' chests to 0.27 m, closer than
    // any hug of the data).
    double need = 0;
    V3 dir;
    if (w.kind == ContactKind::chest_chest) {
      need = std::max(0.0, w.closest_gap);
    } else {
      for (int64_t t = w.first; t <= w.last; ++t) need = std::max(need, shortfall(t, dir));
    }
    if (need <= 0) continue;
    for (int64_t t = 0; t < T; ++t) {
      if (weights[i][t] <= 0) continue;
      shortfall(t, dir);
      const V3 u = refine::unit_or(dir, V3{});
      for (int p : {a, b}) {
        const double amount = std::min(need * share[p], o.max_root_shift_m) * weights[i][t];
        shift[p][t] = shift[p][t] + u * (p == a ? amount : -amount);
      }
    }
  }
  for (int p = 0; p < 2; ++p) {
    if (!o.movable[p]) continue;
    for (int64_t t = 0; t < T; ++t) {
      V3 d = shift[p][t];
      const double n = refine::norm(d);
      if (n <= 0) continue;
      if (n > o.max_root_shift_m) d = d * (o.max_root_shift_m / n);
      body[p]->shift(t, d);
    }
  }
}

double trunk_distance(const Body& a, const Body& b, int64_t t) {
  double best = 1e9;
  for (int i : kTrunk)
    for (int j : kTrunk) best = std::min(best, refine::norm(a.pos(t, i) - b.pos(t, j)));
  return best;
}

// Moves the roots apart (symmetrically, smoothly) where trunk joints are closer than the clearance.
int64_t push_trunks_apart(Body* body[2], const std::vector<double>& env, const RefineOptions& o) {
  const int64_t T = body[0]->n_frames();
  const auto share = shares(o);
  std::vector<uint8_t> pushed(static_cast<size_t>(T), 0);
  for (int round = 0; round < kMaxPushRounds && o.trunk_clearance_m > 0; ++round) {
    std::vector<double> need(static_cast<size_t>(T), 0.0);
    bool any = false;
    for (int64_t t = 0; t < T; ++t) {
      if (env[t] <= 0) continue;
      need[t] = std::max(0.0, o.trunk_clearance_m + kPushMargin - trunk_distance(*body[0], *body[1], t));
      any = any || need[t] > kPushMargin * 0.1;
    }
    if (!any) break;
    need = lift_and_smooth(need, kPushSmoothing);
    for (int64_t t = 0; t < T; ++t) {
      const double amount = need[t] * env[t];
      if (amount <= 0) continue;
      const V3 u = refine::unit_or(refine::flat(body[1]->pos(t, pelvis) - body[0]->pos(t, pelvis)), facing(*body[0], t));
      if (share[0] > 0) body[0]->shift(t, u * (-amount * share[0]));
      if (share[1] > 0) body[1]->shift(t, u * (amount * share[1]));
      pushed[t] = 1;
    }
  }
  return std::count(pushed.begin(), pushed.end(), 1);
}

// Foot lock of one person: while a foot joint's flag is set (a flag covers the step from its frame
// to the next), the joint stays where it was at the run's first frame until the motion has moved
// max_foot_drift_m from it; then it steps (kReplantFrames, lifted) to where the motion is and stays
// there, so a foot whose motion slides under a set flag shuffles instead of skating; after the run
// the offset fades out over foot_release_frames. Leg IK reaches the locked ankle; the ankle turns
// toward a locked foot. Returns the frames on which a lock acted.
int64_t lock_feet(Body& b, const at::Tensor& contacts, const std::vector<double>& env, const RefineOptions& o) {
  if (o.max_foot_drift_m <= 0) return 0;
  const int64_t T = b.n_frames();
  auto flags = contacts.accessor<float, 2>();  // [T, 4]
  // Target offsets of each foot joint, from the shifted motion, before any leg moves. [4][T]
  std::vector<std::vector<V3>> offset(4, std::vector<V3>(static_cast<size_t>(T)));
  for (int k = 0; k < 4; ++k) {
    const FootJoint& f = kFeet[k];
    std::vector<uint8_t> on(static_cast<size_t>(T));
    for (int64_t t = 0; t < T; ++t) on[t] = flags[t][f.flag] > 0.5f || (t > 0 && flags[t - 1][f.flag] > 0.5f);
    V3 lock, held, previous, step_from;
    int64_t released = -1;  // the last locked frame, while its offset fades out
    int64_t step = -1;      // the first frame of a re-plant, while it lasts
    for (int64_t t = 0; t < T; ++t) {
      V3 off;
      if (on[t]) {
        if (t == 0 || !on[t - 1]) {
          lock = b.pos(t, f.joint) + previous;  // from where the refined joint is
          step = -1;
        }
        if (step < 0 && refine::norm(lock - b.pos(t, f.joint)) > o.max_foot_drift_m) {
          step = t;  // the motion has moved on: a short step, not a slide, to where it is now
          step_from = previous;
        }
        if (step >= 0) {
          const double x = static_cast<double>(t - step + 1) / static_cast<double>(kReplantFrames);
          off = step_from * (1.0 - refine::smoothstep(x)) + V3{0, kReplantLift * std::sin(M_PI * std::min(x, 1.0)), 0};
          if (x >= 1.0) {
            step = -1;
            lock = b.pos(t, f.joint);
          }
        } else {
          off = lock - b.pos(t, f.joint);
        }
        held = off;
        released = t;
      } else if (released >= 0) {
        const double x = static_cast<double>(t - released) / static_cast<double>(o.foot_release_frames + 1);
        off = held * (1.0 - refine::smoothstep(x));
        if (x >= 1.0) released = -1;
      }
      previous = off;
      offset[k][t] = off * env[t];
    }
  }
  int64_t n_locked = 0;
  for (int64_t t = 0; t < T; ++t) {
    bool acted = false;
    for (int side = 0; side < 2; ++side) {
      const FootJoint &ankle = kFeet[2 * side], &foot = kFeet[2 * side + 1];
      const V3 oa = offset[2 * side][t], of = offset[2 * side + 1][t];
      if (refine::norm(oa) <= 0 && refine::norm(of) <= 0) continue;
      const V3 foot_goal = b.pos(t, foot.joint) + of;
      b.reach(t, ankle.hip, ankle.knee, ankle.joint, b.pos(t, ankle.joint) + oa, facing(b, t));
      if (refine::norm(of) > 0) b.aim(t, ankle.joint, foot.joint, foot_goal);
      acted = true;
    }
    n_locked += acted;
  }
  return n_locked;
}

// Arm IK toward each window's goal, wrist-to-wrist windows first.
void close_with_arms(Body* body[2], const std::vector<ContactWindow>& windows,
                     const std::vector<std::vector<double>>& weights, const RefineOptions& o) {
  const int64_t T = body[0]->n_frames();
  const auto share = shares(o);
  const V3 down{0, -1, 0};
  auto reach_arm = [&](Body& b, int64_t t, int wrist, V3 goal) {
    const int elbow = joint_parents[wrist], shoulder = joint_parents[elbow];
    b.reach(t, shoulder, elbow, wrist, goal, down);
  };
  for (int pass = 0; pass < 2; ++pass) {
    const ContactKind kind = pass == 0 ? ContactKind::wrist_wrist : ContactKind::wrist_body;
    for (size_t i = 0; i < windows.size(); ++i) {
      const ContactWindow& w = windows[i];
      if (w.kind != kind) continue;
      const int a = w.person_a, b = 1 - a;
      Body &A = *body[a], &B = *body[b];
      for (int64_t t = 0; t < T; ++t) {
        const double wt = weights[i][t];
        if (wt <= 0) continue;
        const V3 pa = A.pos(t, w.joint_a);
        if (kind == ContactKind::wrist_wrist) {
          const V3 pb = B.pos(t, w.joint_b);
          const V3 meet = pa + share[a] * (pb - pa);
          if (share[a] > 0) reach_arm(A, t, w.joint_a, pa + wt * (meet - pa));
          if (share[b] > 0) reach_arm(B, t, w.joint_b, pb + wt * (meet - pb));
        } else if (share[a] > 0) {
          reach_arm(A, t, w.joint_a, pa + wt * (body_goal(A, B, w, t) - pa));
        }
      }
    }
  }
}

// The intended windows first, with their closest gaps on x; found windows of the same wrist (or
// chests) they overlap are dropped.
void merge_intended(std::vector<ContactWindow>& windows, const Interaction& x, const RefineOptions& o) {
  for (auto it = o.intended.rbegin(); it != o.intended.rend(); ++it) {
    ContactWindow w = *it;
    windows.erase(std::remove_if(windows.begin(), windows.end(),
                                 [&](const ContactWindow& f) {
                                   const bool same = (f.kind == ContactKind::chest_chest && w.kind == f.kind) ||
                                                     (f.person_a == w.person_a && f.joint_a == w.joint_a);
                                   return same && f.first <= w.last && w.first <= f.last;
                                 }),
                  windows.end());
    const auto a = x.joints[w.person_a].slice(0, w.first, w.last + 1).select(1, w.joint_a);      // [n, 3]
    const auto b = x.joints[1 - w.person_a].slice(0, w.first, w.last + 1).select(1, w.joint_b);  // [n, 3]
    w.closest_gap = (a - b).norm(2, 1).min().item<double>() - w.standoff;
    windows.insert(windows.begin(), w);
  }
}

}  // namespace

Interaction refine_contacts(const Interaction& x, const RefineOptions& o, RefineReport* report) {
  std::vector<ContactWindow> windows = detect_contacts(x, o);  // validates x and o
  merge_intended(windows, x, o);
  const int64_t T = x.n_frames();
  const auto share = shares(o);
  // A window acts only when a person who may move can close it.
  windows.erase(std::remove_if(windows.begin(), windows.end(),
                               [&](const ContactWindow& w) {
                                 if (w.kind == ContactKind::wrist_body) return share[w.person_a] == 0.0;
                                 return share[0] + share[1] == 0.0;
                               }),
                windows.end());
  const std::vector<double> env = region_envelope(T, o);
  std::vector<std::vector<double>> weights;
  for (const ContactWindow& w : windows) weights.push_back(window_weight(w, T, o.ease_frames, env));

  Body b0(x.joints[0], x.rotations[0], x.offsets(0)), b1(x.joints[1], x.rotations[1], x.offsets(1));
  Body* body[2] = {&b0, &b1};
  shift_for_contacts(body, windows, weights, o);
  const int64_t n_pushed = push_trunks_apart(body, env, o);
  int64_t n_locked = 0;
  for (int p = 0; p < 2; ++p)
    if (o.movable[p]) n_locked += lock_feet(*body[p], x.contacts[p].contiguous(), env, o);
  close_with_arms(body, windows, weights, o);

  Interaction out = x;
  out.joints = x.joints.clone();
  out.rotations = x.rotations.clone();
  out.contacts = x.contacts.clone();
  for (int p = 0; p < 2; ++p) {
    if (!o.movable[p]) continue;
    at::Tensor joints = out.joints[p], rotations = out.rotations[p];  // [T, 22, 3 | 4] views
    body[p]->write(joints, rotations);
  }
  out.validate();
  if (report) {
    report->contacts = std::move(windows);
    report->n_frames_locked = n_locked;
    report->n_frames_pushed = n_pushed;
  }
  return out;
}

}  // namespace hitmm
