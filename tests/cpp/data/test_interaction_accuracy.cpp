// The interaction-accuracy metric on hand-made poses with known answers: hands together, 20 cm
// apart, together at the wrong height or too briefly; trunk-to-trunk contacts; the pelvis
// distance, facing and interpenetration against a reference; the per-kind summary.
#include <gtest/gtest.h>

#include <ATen/ATen.h>

#include <cmath>

#include "accuracy_test_support.h"
#include "hitmm/data/interaction_accuracy.h"
#include "hitmm/core/errors.h"
#include "../test_errors.h"

namespace hitmm {
namespace {

const KindContactSpec& handshake() {
  static const auto specs = derive_contact_specs({test::handshake_folder()});
  return specs.at("handshake");
}

TEST(InteractionAccuracy, HandsTogetherAtTheDatasHeightAreAContact) {
  const auto m = measure_contact(test::hands_meet(test::face_to_face(90), 30, 55, 1.0), handshake());
  EXPECT_TRUE(m.happened);
  EXPECT_NEAR(m.best_m, 0.0, 1e-6);
  EXPECT_EQ(m.onset, 30);
  EXPECT_EQ(m.frames, 90);
}

TEST(InteractionAccuracy, HandsTwentyCentimetresApartAreNot) {
  const auto m = measure_contact(test::hands_meet(test::face_to_face(90), 30, 55, 1.0, 0.20), handshake());
  EXPECT_FALSE(m.happened);
  EXPECT_NEAR(m.best_m, 0.20, 1e-5);
  EXPECT_EQ(m.onset, -1);
  // 4 cm apart is within the 5 cm of a hand pair.
  EXPECT_TRUE(measure_contact(test::hands_meet(test::face_to_face(90), 30, 55, 1.0, 0.04), handshake()).happened);
}

TEST(InteractionAccuracy, HandsTogetherAtTheWrongHeightAreNot) {
  const auto m = measure_contact(test::hands_meet(test::face_to_face(90), 30, 55, 0.40), handshake());
  EXPECT_FALSE(m.happened);
  EXPECT_NEAR(m.best_m, 0.0, 1e-6);  // they do meet, only not where a handshake happens
  EXPECT_EQ(m.onset, -1);
  // Just inside the widened range (0.93-1.07 m) they count.
  EXPECT_TRUE(measure_contact(test::hands_meet(test::face_to_face(90), 30, 55, 1.06), handshake()).happened);
}

TEST(InteractionAccuracy, HandsTogetherTooBrieflyAreNot) {
  // The data's handshakes touch for 20 frames: at least 10 are needed.
  EXPECT_FALSE(measure_contact(test::hands_meet(test::face_to_face(90), 30, 39, 1.0), handshake()).happened);
  EXPECT_TRUE(measure_contact(test::hands_meet(test::face_to_face(90), 30, 40, 1.0), handshake()).happened);
}

KindContactSpec single_pair(int joint_a, int joint_b) {
  KindContactSpec spec;
  spec.kind = "test";
  PairSpec p;
  p.joint_a = joint_a;
  p.joint_b = joint_b;
  p.touch_m = touch_distance_m(joint_a, joint_b);
  p.height_lo_m = 0.0;
  p.height_hi_m = 3.0;
  p.min_frames = 5;
  spec.pairs = {p};
  spec.patterns = {{{0}, 1}};
  return spec;
}

TEST(InteractionAccuracy, TrunkToTrunkCountsWithinTenCentimetres) {
  // Person 2's chest 8 cm from person 1's: the persons' spine3 joints face to face.
  auto joints = test::face_to_face(20, 1.0);
  const double gap = joints[1][0][spine3][2].item<double>() - joints[0][0][spine3][2].item<double>();
  joints[1].select(2, 2).sub_(gap - 0.08);  // person 2 moved toward person 1
  const auto trunk = measure_contact(joints, single_pair(spine3, spine3));
  EXPECT_TRUE(trunk.happened);
  EXPECT_NEAR(trunk.best_m, 0.08, 1e-5);
  // 12 cm is too far even for two trunks.
  joints[1].select(2, 2).add_(0.04);
  EXPECT_FALSE(measure_contact(joints, single_pair(spine3, spine3)).happened);
}

TEST(InteractionAccuracy, AHandAtEightCentimetresFromTheShoulderIsNotATouch) {
  auto joints = test::face_to_face(20, 1.0);
  auto w = joints[0].select(1, r_wrist);                              // [T, 3]
  w.copy_(joints[1].select(1, l_shoulder) + at::tensor({0.0f, 0.0f, -0.08f}));
  EXPECT_FALSE(measure_contact(joints, single_pair(r_wrist, l_shoulder)).happened);
  w.copy_(joints[1].select(1, l_shoulder) + at::tensor({0.0f, 0.0f, -0.03f}));
  EXPECT_TRUE(measure_contact(joints, single_pair(r_wrist, l_shoulder)).happened);
}

TEST(InteractionAccuracy, AnyPatternOfTheKindCounts) {
  KindContactSpec spec = single_pair(r_wrist, r_wrist);
  PairSpec left = spec.pairs[0];
  left.joint_a = left.joint_b = l_wrist;
  spec.pairs.push_back(left);
  spec.patterns = {{{0}, 2}, {{1}, 1}};
  auto joints = test::face_to_face(20, 1.0);
  for (int p = 0; p < 2; ++p) joints[p].select(1, l_wrist).copy_(at::tensor({0.0f, 1.0f, 0.5f}));
  const auto m = measure_contact(joints, spec);
  EXPECT_TRUE(m.happened);
  EXPECT_NEAR(m.best_m, 0.0, 1e-6);
}

TEST(InteractionAccuracy, PelvisDistanceErrorAgainstTheReference) {
  const auto reference = test::face_to_face(60, 1.0);
  EXPECT_NEAR(pelvis_distances(reference).mean().item<double>(), 1.0, 1e-6);
  const auto farther = grade_interaction(test::face_to_face(60, 1.3), reference, "wave", nullptr);
  EXPECT_NEAR(farther.pelvis_error_m, 0.30, 1e-5);
  EXPECT_NEAR(farther.pelvis_distance_m, 1.3, 1e-5);
  EXPECT_FALSE(farther.contact_kind);
  // Another length is resampled onto the reference's frames.
  EXPECT_NEAR(grade_interaction(test::face_to_face(97, 1.3), reference, "wave", nullptr).pelvis_error_m, 0.30, 1e-5);
  EXPECT_NEAR(grade_interaction(reference, reference, "wave", nullptr).pelvis_error_m, 0.0, 1e-9);
}

TEST(InteractionAccuracy, FacingAnglesAndTheirError) {
  const auto reference = test::face_to_face(30, 1.0);
  const auto facing = facing_angles_deg(reference);  // [2, T]
  EXPECT_NEAR(facing.abs().max().item<double>(), 0.0, 1e-4);
  auto turned = test::face_to_face(30, 1.0);
  turned.select(0, 1).copy_(test::standing(0, 1.0, M_PI / 2).unsqueeze(0).expand({30, n_joints, 3}));
  const auto angles = facing_angles_deg(turned);
  EXPECT_NEAR(angles[0].mean().item<double>(), 0.0, 1e-4);
  EXPECT_NEAR(angles[1].mean().item<double>(), 90.0, 1e-3);
  EXPECT_NEAR(grade_interaction(turned, reference, "wave", nullptr).facing_error_deg, 45.0, 1e-3);
  auto away = test::face_to_face(30, 1.0);
  away.select(0, 1).copy_(test::standing(0, 1.0, 0.0).unsqueeze(0).expand({30, n_joints, 3}));
  EXPECT_NEAR(facing_angles_deg(away)[1].mean().item<double>(), 180.0, 1e-3);
}

TEST(InteractionAccuracy, InterpenetrationIsTheExistingTrunkOverlap) {
  EXPECT_DOUBLE_EQ(trunk_overlap_fraction(test::face_to_face(10, 1.0)), 0.0);
  EXPECT_DOUBLE_EQ(trunk_overlap_fraction(test::face_to_face(10, 0.1)), 1.0);
  EXPECT_DOUBLE_EQ(grade_interaction(test::face_to_face(10, 0.1), test::face_to_face(10, 1.0), "hug", nullptr)
                       .interpenetration,
                   1.0);
}

TEST(InteractionAccuracy, SummaryPerKind) {
  const auto reference = test::hands_meet(test::face_to_face(60), 20, 40, 1.0);
  std::vector<ClipAccuracy> clips = {
      grade_interaction(reference, reference, "handshake", &handshake()),
      grade_interaction(test::hands_meet(test::face_to_face(60), 30, 50, 1.0, 0.2), reference, "handshake",
                        &handshake()),
      grade_interaction(test::hands_meet(test::face_to_face(60), 32, 52, 1.0, 0.01), reference, "handshake",
                        &handshake()),
      grade_interaction(test::face_to_face(60, 1.5), test::face_to_face(60), "wave", nullptr)};
  const auto rows = summarize_accuracy(clips);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].kind, "handshake");
  EXPECT_TRUE(rows[0].contact_kind);
  EXPECT_EQ(rows[0].clips, 3);
  EXPECT_NEAR(rows[0].contact_rate, 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(rows[0].best_median_cm, 1.0, 1e-3);        // 0, 1 and 20 cm
  EXPECT_NEAR(rows[0].best_p90_cm, 1.0 + 0.8 * 19.0, 1e-3);
  EXPECT_EQ(rows[0].onset_clips, 2);                     // the 20 cm one never touches
  EXPECT_NEAR(rows[0].onset_error, 6.0 / 60.0, 1e-9);    // median of 0 and 12 frames
  EXPECT_EQ(rows[1].kind, "wave");
  EXPECT_FALSE(rows[1].contact_kind);
  EXPECT_NEAR(rows[1].pelvis_error_cm, 50.0, 1e-3);
}

TEST(InteractionAccuracy, TheGroundTruthAgainstItself) {
  const auto root = test::handshake_folder();
  const auto rows = ground_truth_accuracy(root, derive_contact_specs({root}), 2);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].kind, "handshake");
  EXPECT_DOUBLE_EQ(rows[0].contact_rate, 1.0);
  EXPECT_NEAR(rows[0].best_median_cm, 0.0, 1e-4);
  EXPECT_DOUBLE_EQ(rows[0].onset_error, 0.0);
  EXPECT_DOUBLE_EQ(rows[0].pelvis_error_cm, 0.0);
  EXPECT_DOUBLE_EQ(rows[0].facing_error_deg, 0.0);
  EXPECT_EQ(rows[1].kind, "wave");
  EXPECT_NE(format_accuracy(rows).find("| handshake | 3 | 1.00 |"), std::string::npos) << format_accuracy(rows);
}

TEST(InteractionAccuracy, BadJointsAreRefused) {
  test::expect_error<InvalidArgument>([] { measure_contact(at::zeros({2, 10, 21, 3}), handshake()); },
                                      {"joints", "22"});
  auto nan = test::face_to_face(10);
  nan[0][3][0][0] = NAN;
  EXPECT_THROW(grade_interaction(nan, test::face_to_face(10), "wave", nullptr), InvalidArgument);
  KindContactSpec empty;
  empty.kind = "nothing";
  test::expect_error<InvalidArgument>([] { pelvis_distances(at::zeros({3, 10, 22, 3})); }, {"joints"});
  test::expect_error<InvalidArgument>([&] { measure_contact(test::face_to_face(10), empty); },
                                      {"nothing", "no patterns"});
}

// Touching bodies meet at their surfaces: the data's own gap while touching (a wrist on a chest
// 12 cm from the chest's joint) is added to 5 cm (10 cm trunk to trunk), at most 25 cm of it.
TEST(InteractionAccuracy, TouchDistanceAddsTheDatasSurfaceGap) {
  EXPECT_DOUBLE_EQ(touch_distance_m(r_wrist, r_wrist), 0.05);
  EXPECT_NEAR(touch_distance_m(r_wrist, spine3, 0.12), 0.17, 1e-12);
  EXPECT_NEAR(touch_distance_m(spine3, spine3, 0.15), 0.25, 1e-12);
  EXPECT_NEAR(touch_distance_m(r_wrist, spine3, 0.9), 0.05 + max_surface_gap_m, 1e-12);
  EXPECT_DOUBLE_EQ(touch_distance_m(r_wrist, r_wrist, -0.01), 0.05);
  // Derived from the handshake folder, whose right hands meet exactly: the plain 5 cm.
  EXPECT_NEAR(handshake().pairs.at(0).touch_m, 0.05, 1e-6);
}

TEST(InteractionAccuracy, ClosestHandsFindsTheFrameAndTheWrists) {
  const auto joints = test::hands_meet(test::face_to_face(40), 12, 13, 1.0, 0.03);
  const ClosestHands c = closest_hands(joints);
  EXPECT_NEAR(c.distance_m, 0.03, 1e-5);
  EXPECT_EQ(c.frame, 12);
  EXPECT_EQ(c.joint_a, r_wrist);
  EXPECT_EQ(c.joint_b, r_wrist);
}

}  // namespace
}  // namespace hitmm
