// detect_contacts: where the generated motion intends a contact between the two persons.
#include <ATen/ATen.h>

#include <algorithm>
#include <string>

#include "hitmm/core/errors.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/sample/contact_refinement.h"
#include "refine_math.h"

namespace hitmm {

namespace {

using refine::V3;

// A joint the other's wrist may rest on, and the depth from its surface to the joint (m).
struct BodyTarget {
  int joint;
  double standoff;
};
constexpr BodyTarget kBodyTargets[] = {
    {l_shoulder, 0.06}, {r_shoulder, 0.06},  // on top of the shoulder
    {l_elbow, 0.05},    {r_elbow, 0.05},     // the upper arm, at its lower end
    {spine3, 0.15},                          // chest or back
    {neck, 0.07},
};
constexpr int kWrists[] = {l_wrist, r_wrist};
// The chest joints of two persons chest to chest (a hug), arms between them: the procedural hugs'
// closest chest joints are 0.36 m apart at the 10th percentile (median 0.40); two chest
// half-depths (0.26 m) pulled generated hugs 14 cm closer than any, and their hands off the backs.
constexpr double kChestStandoff = 0.36;
// A wrist this close to a body target's surface touches it (the evaluator's hand tolerance).
constexpr double kTouchMargin = 0.05;
// Runs of close frames interrupted by at most this many frames are one window.
constexpr int64_t kMaxInterruption = 4;

// Joint positions of both persons in double: p[((person * T) + t) * 22 + joint].
struct Positions {
  int64_t T;
  std::vector<V3> p;
  V3 at(int person, int64_t t, int joint) const { return p[static_cast<size_t>((person * T + t) * n_joints + joint)]; }
};

Positions positions_of(const Interaction& x) {
  const at::Tensor j = x.joints.to(at::kDouble).contiguous();  // [2, T, 22, 3]
  const double* d = j.data_ptr<double>();
  Positions out{x.n_frames(), std::vector<V3>(static_cast<size_t>(2 * x.n_frames() * n_joints))};
  for (size_t i = 0; i < out.p.size(); ++i) out.p[i] = {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
  return out;
}

int priority(ContactKind k) { return k == ContactKind::wrist_wrist ? 0 : k == ContactKind::wrist_body ? 1 : 2; }

// The windows of one pair (joint ja of person pa, joint jb of the other).
void pair_windows(const Positions& P, const RefineOptions& o, ContactKind kind, int pa, int ja, int jb,
                  double standoff, std::vector<ContactWindow>& out) {
  const int64_t T = P.T;
  const int pb = 1 - pa;
  std::vector<double> gap(static_cast<size_t>(T));
  std::vector<V3> rel(static_cast<size_t>(T));
  for (int64_t t = 0; t < T; ++t) {
    rel[t] = P.at(pb, t, jb) - P.at(pa, t, ja);
    gap[t] = refine::norm(rel[t]) - standoff;
  }
  std::vector<uint8_t> close(static_cast<size_t>(T));
  for (int64_t t = 0; t < T; ++t) {
    const int64_t lo = std::max<int64_t>(t - 1, 0), hi = std::min(t + 1, T - 1);
    const double speed = refine::norm(rel[hi] - rel[lo]) / static_cast<double>(std::max<int64_t>(hi - lo, 1));
    const double reach = kind == ContactKind::chest_chest ? o.chest_reach_m : o.reach_m;
    close[t] = gap[t] < reach && speed < o.slow_m_per_frame;
  }
  int64_t t = 0;
  while (t < T) {
    if (!close[t]) {
      ++t;
      continue;
    }
    int64_t last = t;
    for (int64_t u = t + 1; u < T && u - last <= kMaxInterruption + 1; ++u)
      if (close[u]) last = u;
    const int64_t first = t;
    t = last + 1;
    if (last - first + 1 < o.min_frames) continue;
    double closest = gap[first];
    for (int64_t u = first; u <= last; ++u) closest = std::min(closest, gap[u]);
    double before = gap[first];
    for (int64_t u = std::max<int64_t>(0, first - o.approach_frames); u <= first; ++u) before = std::max(before, gap[u]);
    if (before - closest < o.approach_m) continue;  // no approach: the pair was this close already
    ContactWindow w;
    w.kind = kind;
    w.person_a = pa;
    w.joint_a = ja;
    w.joint_b = jb;
    w.standoff = standoff;
    w.first = first;
    w.last = last;
    w.closest_gap = closest;
    out.push_back(w);
  }
}

bool overlaps(const ContactWindow& a, const ContactWindow& b, int64_t margin) {
  return a.first <= b.last + margin && b.first <= a.last + margin;
}

// The wrists (person, joint) a window moves.
bool shares_wrist(const ContactWindow& a, const ContactWindow& b) {
  auto uses = [](const ContactWindow& w, int person, int joint) {
    if (w.kind == ContactKind::chest_chest) return false;
    if (w.person_a == person && w.joint_a == joint) return true;
    return w.kind == ContactKind::wrist_wrist && 1 - w.person_a == person && w.joint_b == joint;
  };
  for (int p = 0; p < 2; ++p)
    for (int j : kWrists)
      if (uses(a, p, j) && uses(b, p, j)) return true;
  return false;
}

// Whether person pa's wrist lies on the other's surface (within kTouchMargin of some body target's
// standoff, or inside it) on frame t: a hand resting on a back or a shoulder. `except`: a target
// joint not to count (-1: none).
bool rests_on_body(const Positions& P, int pa, int wrist, int64_t t, int except) {
  for (const BodyTarget& b : kBodyTargets) {
    if (b.joint != except && refine::norm(P.at(1 - pa, t, b.joint) - P.at(pa, t, wrist)) <= b.standoff + kTouchMargin) return true;
  }
  return false;
}

// A window that would pull a wrist (its gap stays open) while that wrist rests elsewhere on the
// other's body on most of the window's frames: following it would take the hand off the body part it
// lies on (a hug's hand on the back, pulled onto an elbow).
bool pulls_a_resting_wrist(const Positions& P, const ContactWindow& w) {
  if (w.kind == ContactKind::chest_chest || w.closest_gap <= 0) return false;
  std::vector<std::pair<int, int>> wrists{{w.person_a, w.joint_a}};
  if (w.kind == ContactKind::wrist_wrist) wrists.emplace_back(1 - w.person_a, w.joint_b);
  const int except = w.kind == ContactKind::wrist_body ? w.joint_b : -1;
  for (const auto& [person, wrist] : wrists) {
    int64_t resting = 0;
    for (int64_t t = w.first; t <= w.last; ++t) resting += rests_on_body(P, person, wrist, t, except);
    if (2 * resting > w.last - w.first + 1) return true;
  }
  return false;
}

}  // namespace

void RefineOptions::validate(int64_t n_frames) const {
  auto bad = [](const std::string& what) { throw InvalidArgument("refine options: " + what); };
  if (!(reach_m > 0 && reach_m <= 2)) bad("reach_m must be in (0, 2] m");
  if (!(chest_reach_m > 0 && chest_reach_m <= 2)) bad("chest_reach_m must be in (0, 2] m");
  if (!(slow_m_per_frame > 0 && slow_m_per_frame <= 1)) bad("slow_m_per_frame must be in (0, 1] m/frame");
  if (!(approach_m >= 0 && approach_m <= 2)) bad("approach_m must be in [0, 2] m");
  if (approach_frames < 0 || approach_frames > 1000) bad("approach_frames must be in [0, 1000]");
  if (min_frames < 1 || min_frames > 1000) bad("min_frames must be in [1, 1000]");
  if (ease_frames < 0 || ease_frames > 100) bad("ease_frames must be in [0, 100]");
  if (!(max_root_shift_m >= 0 && max_root_shift_m <= 1)) bad("max_root_shift_m must be in [0, 1] m");
  if (!(trunk_clearance_m >= 0 && trunk_clearance_m <= 1)) bad("trunk_clearance_m must be in [0, 1] m");
  if (foot_release_frames < 0 || foot_release_frames > 100) bad("foot_release_frames must be in [0, 100]");
  if (!(max_foot_drift_m >= 0 && max_foot_drift_m <= 1)) bad("max_foot_drift_m must be in [0, 1] m");
  if (border_frames < 0 || border_frames > 100) bad("border_frames must be in [0, 100]");
  const int64_t stop = end < 0 ? n_frames : end;
  if (first < 0 || stop > n_frames || first >= stop) {
    bad("the region [" + std::to_string(first) + ", " + std::to_string(stop) + ") must satisfy 0 <= first < end <= " +
        std::to_string(n_frames) + " (end -1 = all frames)");
  }
  for (const ContactWindow& w : intended) {
    if (w.person_a < 0 || w.person_a > 1 || w.joint_a < 0 || w.joint_a >= 22 || w.joint_b < 0 || w.joint_b >= 22 ||
        w.first < 0 || w.last < w.first || w.last >= n_frames || !(w.standoff >= 0 && w.standoff <= 1)) {
      bad("an intended contact needs person_a 0 or 1, joints in [0, 22), 0 <= first <= last < " +
          std::to_string(n_frames) + " and a standoff in [0, 1] m");
    }
  }
}

std::vector<ContactWindow> detect_contacts(const Interaction& x, const RefineOptions& o) {
  x.validate();
  o.validate(x.n_frames());
  const Positions P = positions_of(x);
  std::vector<ContactWindow> found;
  for (int ja : kWrists)
    for (int jb : kWrists) pair_windows(P, o, ContactKind::wrist_wrist, 0, ja, jb, 0.0, found);
  for (int pa = 0; pa < 2; ++pa)
    for (int ja : kWrists)
      for (const BodyTarget& b : kBodyTargets) pair_windows(P, o, ContactKind::wrist_body, pa, ja, b.joint, b.standoff, found);
  pair_windows(P, o, ContactKind::chest_chest, 0, spine3, spine3, kChestStandoff, found);
  std::stable_sort(found.begin(), found.end(), [](const ContactWindow& a, const ContactWindow& b) {
    if (priority(a.kind) != priority(b.kind)) return priority(a.kind) < priority(b.kind);
    return a.closest_gap < b.closest_gap;
  });
  std::vector<ContactWindow> kept;
  for (const ContactWindow& w : found) {
    if (pulls_a_resting_wrist(P, w)) continue;
    bool free = true;
    for (const ContactWindow& k : kept) {
      if (overlaps(w, k, 2 * o.ease_frames) && (shares_wrist(w, k) || (w.kind == ContactKind::chest_chest && k.kind == w.kind))) {
        free = false;
        break;
      }
    }
    if (free) kept.push_back(w);
  }
  return kept;
}

}  // namespace hitmm
