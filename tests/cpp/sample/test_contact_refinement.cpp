// Contact refinement on hand-made two-person poses built with forward kinematics: hands that
// approach to 15 cm and hold are closed, a pair 60 cm apart is left alone, planted feet stay,
// overlapping trunks are pushed apart; bone lengths, rotations, frames outside the windows and
// outside an edit's region are checked.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "hitmm/core/errors.h"
#include "hitmm/motion/kinematics.h"
#include "hitmm/motion/rotations.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/sample/contact_refinement.h"

namespace hitmm {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int64_t kFrames = 80;
constexpr double kStandHeight = 0.93;

at::Tensor quat_about(double x, double y, double z, double angle) {
  return axis_angle_to_quat(torch::tensor({x * angle, y * angle, z * angle}, torch::kFloat));
}

// Local rotations [22, 4] of a person facing `yaw`, arms hanging; with reach, the right arm points
// forward with the elbow bent by elbow_bend (radians); knee_bend bends both knees.
at::Tensor pose(double yaw, bool reach, double elbow_bend, double knee_bend = 0.0) {
  auto local = quat_identity({n_joints});
  local[pelvis].copy_(quat_about(0, 1, 0, yaw));
  local[l_shoulder].copy_(quat_about(0, 0, 1, -1.35));  // the left arm down
  local[r_shoulder].copy_(reach ? quat_about(0, 1, 0, kPi / 2) : quat_about(0, 0, 1, 1.35));
  if (reach) local[r_elbow].copy_(quat_about(0, 1, 0, elbow_bend));
  for (int hip : {l_hip, r_hip}) local[hip].copy_(quat_about(1, 0, 0, -knee_bend / 2));
  for (int knee : {l_knee, r_knee}) local[knee].copy_(quat_about(1, 0, 0, knee_bend));
  return local;
}

struct Track {
  at::Tensor rotations;  // [T, 22, 4]
  at::Tensor root;       // [T, 3]
  at::Tensor joints() const { return forward_kinematics(rotations, root, default_offsets()); }
};

Track standing(double yaw, bool reach, double elbow_bend, double x, double z, double knee_bend = 0.0) {
  Track k;
  k.rotations = pose(yaw, reach, elbow_bend, knee_bend).unsqueeze(0).repeat({kFrames, 1, 1}).contiguous();
  k.root = torch::tensor({x, kStandHeight, z}, torch::kFloat).repeat({kFrames, 1}).contiguous();
  return k;
}

Interaction pair(const Track& a, const Track& b) {
  auto x = Interaction::from_motion(torch::stack({a.joints(), b.joints()}), torch::stack({a.rotations, b.rotations}));
  x.contacts.zero_();  // no planted feet unless a test sets them
  return x;
}

// Person 1 (b, facing person 0) walks up (3 cm/frame) until its joint_b is `hold` m from person
// 0's joint_a in Z (frames 20-49), then walks back.
Interaction approach(const Track& a, Track b, int joint_a, int joint_b, double hold) {
  const auto ja = a.joints()[0][joint_a], jb = b.joints()[0][joint_b];  // [3]
  for (int64_t t = 0; t < kFrames; ++t) {
    const double gap = t < 20 ? hold + 0.03 * (20 - t) : t < 50 ? hold : hold + 0.03 * (t - 49);
    b.root[t].copy_(b.root[t] + ja - jb + torch::tensor({0.0, 0.0, gap}, torch::kFloat));
  }
  return pair(a, b);
}

// The handshake approach: the right wrists `hold` m apart.
Interaction handshake(double hold, double elbow_bend = 1.6) {
  return approach(standing(0, true, elbow_bend, 0, 0), standing(kPi, true, elbow_bend, 0, 0), r_wrist, r_wrist, hold);
}

double wrist_distance(const Interaction& x, int64_t t) {
  return (x.joints[0][t][r_wrist] - x.joints[1][t][r_wrist]).norm().item<double>();
}

at::Tensor bones(const at::Tensor& joints) {  // [2, T, 22, 3] -> [2, T, 21]
  auto parents = torch::tensor(std::vector<int64_t>(joint_parents.begin() + 1, joint_parents.end()));
  return (joints.narrow(2, 1, n_joints - 1) - joints.index_select(2, parents)).norm(2, -1);
}

void expect_consistent_rotations(const Interaction& x) {
  for (int p = 0; p < 2; ++p) {
    auto fk = forward_kinematics(x.rotations[p], x.joints[p].select(1, 0), default_offsets());
    EXPECT_LT((fk - x.joints[p]).abs().max().item<double>(), 1e-4) << "person " << p;
  }
}

TEST(ContactRefinement, HandsThatHoldFifteenCentimetresApartMeet) {
  const auto x = handshake(0.15);
  RefineReport report;
  const auto y = refine_contacts(x, {}, &report);
  ASSERT_EQ(report.contacts.size(), 1u);
  const ContactWindow& w = report.contacts[0];
  EXPECT_EQ(w.kind, ContactKind::wrist_wrist);
  EXPECT_EQ(w.joint_a, r_wrist);
  EXPECT_EQ(w.joint_b, r_wrist);
  EXPECT_LE(w.first, 21);
  EXPECT_GE(w.last, 48);
  for (int64_t t = w.first; t <= w.last; ++t) {
    EXPECT_NEAR(wrist_distance(x, t), 0.15, 1e-4);
    EXPECT_LT(wrist_distance(y, t), 0.015) << "frame " << t;
  }
  // Nothing moved but the arms, within reach.
  EXPECT_TRUE(y.joints.select(2, pelvis).equal(x.joints.select(2, pelvis)));
  EXPECT_LT((bones(y.joints) - bones(x.joints)).abs().max().item<double>(), 1e-5);
  expect_consistent_rotations(y);
  // Frames outside the window and its ease are exactly as given.
  const int64_t ease = RefineOptions{}.ease_frames;
  for (int64_t t = 0; t < kFrames; ++t) {
    if (t >= w.first - ease && t <= w.last + ease) continue;
    EXPECT_TRUE(y.joints.select(1, t).equal(x.joints.select(1, t))) << "frame " << t;
    EXPECT_TRUE(y.rotations.select(1, t).equal(x.rotations.select(1, t))) << "frame " << t;
  }
  // The ease: a wrist moves the approach's 3 cm/frame plus its share of the 15 cm spread over the
  // 8-frame smoothstep (its peak rate 1.5 x 7.5 / 9 cm/frame, more along the elbow's arc), far
  // from the 10.5 cm of closing the gap in one frame.
  auto step = (y.joints.slice(1, 1) - y.joints.slice(1, 0, -1)).select(2, r_wrist).norm(2, -1);  // [2, T-1]
  EXPECT_LT(step.max().item<double>(), 0.06);
}

TEST(ContactRefinement, ArmsThatCannotReachShiftTheRootsAtMostTenCentimetres) {
  const auto x = handshake(0.15, 0.15);  // nearly straight arms: the wrists cannot meet by IK alone
  const auto y = refine_contacts(x);
  for (int64_t t = 25; t <= 45; ++t) EXPECT_LT(wrist_distance(y, t), 0.02) << "frame " << t;
  auto root_shift = (y.joints.select(2, pelvis) - x.joints.select(2, pelvis)).norm(2, -1);  // [2, T]
  EXPECT_GT(root_shift.max().item<double>(), 0.01);
  EXPECT_LE(root_shift.max().item<double>(), 0.10 + 1e-6);
  EXPECT_LT((bones(y.joints) - bones(x.joints)).abs().max().item<double>(), 1e-5);
  expect_consistent_rotations(y);
}

TEST(ContactRefinement, APairSixtyCentimetresApartIsLeftAlone) {
  const auto x = handshake(0.60);
  RefineReport report;
  const auto y = refine_contacts(x, {}, &report);
  EXPECT_TRUE(report.contacts.empty());
  EXPECT_TRUE(y.joints.equal(x.joints));
  EXPECT_TRUE(y.rotations.equal(x.rotations));
}

// Person 1 (arms down) walks up until person 0's forward-reaching right wrist is `hold` m in front
// of person 1's chest joint (spine3). The elbow is bent: the arm reaches without the roots moving.
Interaction hand_on_chest(double hold) {
  return approach(standing(0, true, 1.2, 0, 0), standing(kPi, false, 0, 0, 0), r_wrist, spine3, hold);
}

double wrist_to_chest(const Interaction& x, int64_t t) {
  return (x.joints[0][t][r_wrist] - x.joints[1][t][spine3]).norm().item<double>();
}

// A hand on the other's chest 2 cm inside the chest's surface (its standoff, 15 cm from spine3)
// is touching already and stays where it is; one 9 cm inside comes out to 4 cm inside.
TEST(ContactRefinement, AWristJustInsideTheOthersSurfaceStaysAndADeeperOneComesOut) {
  for (const auto& [hold, rests] : {std::pair{0.13, 0.13}, std::pair{0.06, 0.11}}) {
    const auto x = hand_on_chest(hold);
    RefineReport report;
    const auto y = refine_contacts(x, {}, &report);
    // The hand's window (chest to chest, 40 cm apart, may be one more).
    const auto hand = std::find_if(report.contacts.begin(), report.contacts.end(),
                                   [](const ContactWindow& w) { return w.kind == ContactKind::wrist_body; });
    ASSERT_NE(hand, report.contacts.end()) << "hold " << hold;
    EXPECT_EQ(hand->joint_b, spine3);
    EXPECT_EQ(std::count_if(report.contacts.begin(), report.contacts.end(),
                            [](const ContactWindow& w) { return w.kind != ContactKind::chest_chest; }), 1);
    for (int64_t t = 25; t <= 45; ++t) {
      EXPECT_NEAR(wrist_to_chest(x, t), hold, 1e-4);
      EXPECT_NEAR(wrist_to_chest(y, t), rests, 0.005) << "hold " << hold << " frame " << t;
    }
    EXPECT_LT((bones(y.joints) - bones(x.joints)).abs().max().item<double>(), 1e-5);
  }
}

TEST(ContactRefinement, IsDeterministic) {
  const auto x = handshake(0.15, 0.3);
  const auto a = refine_contacts(x), b = refine_contacts(x);
  EXPECT_TRUE(a.joints.equal(b.joints));
  EXPECT_TRUE(a.rotations.equal(b.rotations));
}

TEST(ContactRefinement, APlantedFootStaysWithinAMillimetreWhileFlagged) {
  Track a = standing(0, false, 0, 0, 0, 0.5), b = standing(0, false, 0, 2.0, 0);
  for (int64_t t = 0; t < kFrames; ++t) a.root[t][0] = 0.04 * std::sin(2 * kPi * static_cast<double>(t) / 40.0);
  auto x = pair(a, b);
  x.contacts[0].slice(0, 10, 41).select(1, 0).fill_(1);  // l_ankle flagged on frames 10-40
  x.contacts[0].slice(0, 10, 41).select(1, 1).fill_(1);  // l_foot
  RefineReport report;
  const auto y = refine_contacts(x, {}, &report);
  EXPECT_GT(report.n_frames_locked, 30);
  for (int joint : {l_ankle, l_foot}) {
    const auto held = y.joints[0][10][joint];
    // A flag covers the step to the next frame: frames 10-41 stay where frame 10 was.
    for (int64_t t = 10; t <= 41; ++t) {
      EXPECT_LT((y.joints[0][t][joint] - held).norm().item<double>(), 1e-3) << joint_names[joint] << " frame " << t;
    }
    EXPECT_GT((x.joints[0][30][joint] - x.joints[0][10][joint]).norm().item<double>(), 0.02);  // it did slide
  }
  EXPECT_TRUE(y.joints[0].slice(0, 0, 10).equal(x.joints[0].slice(0, 0, 10)));
  EXPECT_TRUE(y.joints[1].equal(x.joints[1]));
  EXPECT_LT((bones(y.joints) - bones(x.joints)).abs().max().item<double>(), 1e-5);
  expect_consistent_rotations(y);
  // The knee bends only about its hinge (x), though the foot is held sideways of the leg's plane:
  // a knee turned about another axis is what a rig shows as a knee bending sideways.
  const auto knee = y.rotations[0].select(1, l_knee);  // [T, 4]
  EXPECT_LT(knee.slice(1, 2, 4).abs().max().item<double>(), 1e-4);
  EXPECT_GT((knee - x.rotations[0].select(1, l_knee)).abs().max().item<double>(), 1e-3);  // it did bend
  // The release after the run is smooth: no step of the foot larger than 2 cm.
  auto step = (y.joints[0].slice(0, 1) - y.joints[0].slice(0, 0, -1)).select(1, l_ankle).norm(2, -1);
  EXPECT_LT(step.max().item<double>(), 0.02);
}

TEST(ContactRefinement, AFootWhoseFlagStaysOnThroughAStepIsHeldOnlyAsFarAsTheDriftLimit) {
  Track a = standing(0, false, 0, 0, 0, 0.5), b = standing(0, false, 0, 2.0, 0);
  for (int64_t t = 0; t < kFrames; ++t) a.root[t][2] = 0.01f * static_cast<float>(t);  // 1 cm/frame forward
  auto x = pair(a, b);
  x.contacts[0].slice(0, 10, 41).select(1, 0).fill_(1);  // l_ankle flagged while it moves 30 cm
  RefineOptions o;
  const auto y = refine_contacts(x, o);
  double held = 0;
  for (int64_t t = 10; t <= 41; ++t) {
    held = std::max(held, (y.joints[0][t][l_ankle] - x.joints[0][t][l_ankle]).norm().item<double>());
  }
  EXPECT_LE(held, o.max_foot_drift_m + 1e-3);
  EXPECT_GE(held, o.max_foot_drift_m - 0.01);  // held until the limit, then dragged along
  expect_consistent_rotations(y);
}

// A flagged foot whose motion slides on (1 cm/frame for 60 frames, the body walking on a foot
// the model calls planted) is held, then planted anew in short steps: on every frame it either
// stays (under 1 mm) or steps (at least 2 cm), never skates at the motion's speed, and it is never
// more than the drift limit from its motion.
TEST(ContactRefinement, AFootWhoseMotionSlidesUnderItsFlagStepsInsteadOfSkating) {
  Track a = standing(0, false, 0, 0, 0, 0.5), b = standing(0, false, 0, 2.0, 0);
  for (int64_t t = 0; t < kFrames; ++t) a.root[t][2] = 0.01f * static_cast<float>(std::min<int64_t>(t, 70));
  auto x = pair(a, b);
  x.contacts[0].slice(0, 10, 70).select(1, 0).fill_(1);  // l_ankle flagged on frames 10-69
  RefineOptions o;
  const auto y = refine_contacts(x, o);
  int64_t held = 0, stepped = 0;
  for (int64_t t = 10; t < 70; ++t) {
    auto d = y.joints[0][t + 1][l_ankle] - y.joints[0][t][l_ankle];
    const double flat = std::hypot(d[0].item<double>(), d[2].item<double>());
    EXPECT_TRUE(flat < 1e-3 || flat >= 0.02) << "frame " << t << ": " << flat;
    held += flat < 1e-3;
    stepped += flat >= 0.02;
    auto off = y.joints[0][t][l_ankle] - x.joints[0][t][l_ankle];
    EXPECT_LE(std::hypot(off[0].item<double>(), off[2].item<double>()), o.max_foot_drift_m + 1e-3) << "frame " << t;
    EXPECT_LE(off[1].item<double>(), 0.03 + 1e-3) << "frame " << t;
  }
  EXPECT_GE(held, 40);
  EXPECT_GE(stepped, 6);  // 60 cm of motion: three or four steps of a few frames
  expect_consistent_rotations(y);
}

double closest_trunks(const Interaction& x, int64_t t) {
  auto idx = torch::tensor({0, 3, 6, 9, 12, 15});
  return torch::cdist(x.joints[0][t].index_select(0, idx), x.joints[1][t].index_select(0, idx)).min().item<double>();
}

TEST(ContactRefinement, TrunksTenCentimetresApartArePushedToTwenty) {
  const auto x = pair(standing(0, false, 0, 0, 0), standing(0, false, 0, 0.10, 0));
  RefineReport report;
  const auto y = refine_contacts(x, {}, &report);
  EXPECT_EQ(report.n_frames_pushed, kFrames);
  for (int64_t t = 0; t < kFrames; ++t) {
    EXPECT_NEAR(closest_trunks(x, t), 0.10, 1e-4);
    EXPECT_GE(closest_trunks(y, t), 0.20) << "frame " << t;
  }
  // Symmetric: each person moved by the same amount, the one to -X, the other to +X.
  auto d0 = y.joints[0][40][pelvis] - x.joints[0][40][pelvis], d1 = y.joints[1][40][pelvis] - x.joints[1][40][pelvis];
  EXPECT_NEAR(d0[0].item<double>(), -d1[0].item<double>(), 1e-5);
  EXPECT_LT(d0[0].item<double>(), 0);
  EXPECT_LT((bones(y.joints) - bones(x.joints)).abs().max().item<double>(), 1e-5);
}

TEST(ContactRefinement, AnEditRegionAndAKeptPersonStayExactlyAsGiven) {
  const auto x = handshake(0.15);
  RefineOptions o;
  o.first = 25;
  o.end = 60;
  o.movable = {false, true};
  const auto y = refine_contacts(x, o);
  EXPECT_TRUE(y.joints[0].equal(x.joints[0]));
  EXPECT_TRUE(y.rotations[0].equal(x.rotations[0]));
  EXPECT_TRUE(y.joints.slice(1, 0, 25).equal(x.joints.slice(1, 0, 25)));
  EXPECT_TRUE(y.joints.slice(1, 60).equal(x.joints.slice(1, 60)));
  // Inside, past the region's fade-in, the second person's hand meets the first's.
  for (int64_t t = 35; t <= 49; ++t) EXPECT_LT(wrist_distance(y, t), 0.015) << "frame " << t;
  expect_consistent_rotations(y);
}

// A wrist held 55 cm from the other's chest is beyond the reach at which a contact is found; a
// contact said to be intended there (as a placed edit passes its text's own generation's) is closed,
// by the arm and a root shift within the limit given, only on its frames and their ease, only by
// the person that may move.
TEST(ContactRefinement, AnIntendedContactBeyondReachIsClosed) {
  const auto x = hand_on_chest(0.55);
  RefineReport found;
  refine_contacts(x, {}, &found);
  EXPECT_TRUE(found.contacts.empty()) << "55 cm is beyond the reach a contact is found within";
  RefineOptions o;
  o.movable = {true, false};
  o.max_root_shift_m = 0.3;
  ContactWindow w;
  w.kind = ContactKind::wrist_body;
  w.person_a = 0;
  w.joint_a = r_wrist;
  w.joint_b = spine3;
  w.standoff = 0.15;
  w.first = 25;
  w.last = 45;
  o.intended = {w};
  RefineReport report;
  const auto y = refine_contacts(x, o, &report);
  ASSERT_FALSE(report.contacts.empty());
  EXPECT_NEAR(report.contacts[0].closest_gap, 0.55 - 0.15, 1e-3);
  for (int64_t t = 25; t <= 45; ++t) EXPECT_LT(wrist_to_chest(y, t), 0.15 + 0.03) << "frame " << t;
  EXPECT_TRUE(y.joints[1].equal(x.joints[1])) << "the kept person stays as given";
  const int64_t ease = RefineOptions{}.ease_frames;
  for (int64_t t : {int64_t{0}, 25 - ease - 1, 45 + ease + 1, kFrames - 1}) {
    EXPECT_TRUE(y.joints.select(1, t).equal(x.joints.select(1, t))) << "frame " << t;
  }
  EXPECT_LT((bones(y.joints) - bones(x.joints)).abs().max().item<double>(), 1e-5);
  const auto shift = (y.joints[0].select(1, pelvis) - x.joints[0].select(1, pelvis)).norm(2, -1);  // [T]
  EXPECT_LE(shift.max().item<double>(), 0.3 + 1e-6);
  w.last = kFrames;
  o.intended = {w};
  EXPECT_THROW(refine_contacts(x, o), InvalidArgument);
}

TEST(ContactRefinement, BadOptionsNameTheField) {
  const auto x = handshake(0.15);
  auto message = [&](const std::function<void(RefineOptions&)>& change) {
    RefineOptions o;
    change(o);
    try {
      refine_contacts(x, o);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("(no InvalidArgument)");
  };
  EXPECT_NE(message([](RefineOptions& o) { o.reach_m = -1; }).find("reach_m"), std::string::npos);
  EXPECT_NE(message([](RefineOptions& o) { o.ease_frames = -2; }).find("ease_frames"), std::string::npos);
  EXPECT_NE(message([](RefineOptions& o) { o.first = 70; o.end = 20; }).find("region"), std::string::npos);
  EXPECT_NE(message([](RefineOptions& o) { o.end = kFrames + 1; }).find("region"), std::string::npos);
}

}  // namespace
}  // namespace hitmm
