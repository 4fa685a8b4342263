// The action measures on hand-made motions with known answers (a raised hand, a raised foot, a
// step away, a reach, a walk), the spec derivation on made-up measures and on a small folder, and
// the errors for bad input.
#include <gtest/gtest.h>

#include <ATen/ATen.h>

#include <filesystem>

#include "accuracy_test_support.h"
#include "hitmm/core/errors.h"
#include "hitmm/data/action_specs.h"
#include "../test_errors.h"

namespace hitmm {
namespace {

constexpr double fps = 30.0;

double measure(const at::Tensor& joints, int person, ActionMeasure m) {
  return action_measures(joints, person, fps)[static_cast<size_t>(m)];
}

// Person `p`'s right wrist `above` metres over its head on frames [from, to).
at::Tensor raise_hand(at::Tensor joints, int p, int64_t from, int64_t to, double above) {
  auto w = joints[p].slice(0, from, to).select(1, r_wrist);  // [n, 3]
  w.select(1, 1).copy_(joints[p].slice(0, from, to).select(1, head).select(1, 1) + above);
  return joints;
}

// Person `p` moved by `dz` along Z over frames [from, to), linearly, and held there after.
at::Tensor shift(at::Tensor joints, int p, int64_t from, int64_t to, double dz) {
  const int64_t T = joints.size(1);
  for (int64_t t = from; t < T; ++t) {
    const double f = t >= to ? 1.0 : static_cast<double>(t - from) / static_cast<double>(to - from);
    joints[p][t].select(1, 2).add_(f * dz);
  }
  return joints;
}

TEST(ActionMeasures, ARaisedHandIsMeasuredAboveTheHead) {
  const auto joints = raise_hand(test::face_to_face(60), 1, 20, 40, 0.3);
  EXPECT_NEAR(measure(joints, 1, ActionMeasure::hand_above_head), 0.3, 1e-5);
  EXPECT_LT(measure(joints, 0, ActionMeasure::hand_above_head), 0.0);  // T-pose wrists stay below the head
}

TEST(ActionMeasures, ARaisedFootAndALoweredHead) {
  auto joints = test::face_to_face(60);
  joints[0].slice(0, 10, 20).select(1, r_ankle).select(1, 1).add_(0.5);
  joints[1].slice(0, 10, 20).select(1, head).select(1, 1).sub_(0.4);
  EXPECT_NEAR(measure(joints, 0, ActionMeasure::foot_raised), 0.5, 1e-5);
  EXPECT_NEAR(measure(joints, 1, ActionMeasure::foot_raised), 0.0, 1e-6);
  EXPECT_NEAR(measure(joints, 1, ActionMeasure::head_drop), 0.4, 1e-5);
  EXPECT_NEAR(measure(joints, 0, ActionMeasure::head_drop), 0.0, 1e-6);
}

TEST(ActionMeasures, AStepAwayIsAwayAndNotToward) {
  // Person 2 stands 1 m ahead on +Z: +Z moves it away, 0.6 m in one second.
  const auto away = shift(test::face_to_face(90), 1, 30, 60, 0.6);
  EXPECT_NEAR(measure(away, 1, ActionMeasure::away_from_other), 0.6, 1e-4);
  EXPECT_NEAR(measure(away, 1, ActionMeasure::toward_other), 0.0, 1e-6);
  EXPECT_NEAR(measure(away, 0, ActionMeasure::away_from_other), 0.0, 1e-6);
  // 0.9 m toward the other over three seconds is 0.3 m within any one second.
  const auto slow = shift(test::face_to_face(120, 2.0), 0, 0, 90, 0.9);
  EXPECT_NEAR(measure(slow, 0, ActionMeasure::toward_other), 0.3, 1e-3);
  EXPECT_NEAR(measure(slow, 0, ActionMeasure::speed), 0.9 * fps / 119.0, 1e-4);
}

TEST(ActionMeasures, AReachIsTheWristInFrontTowardTheOther) {
  auto joints = test::face_to_face(30, 1.5);
  EXPECT_LT(measure(joints, 0, ActionMeasure::hand_reach), 0.1);  // arms out sideways
  joints[0].slice(0, 10, 12).select(1, l_wrist).select(1, 2).fill_(0.55);
  EXPECT_NEAR(measure(joints, 0, ActionMeasure::hand_reach), 0.55, 1e-5);
  // Person 2 faces -Z: its reach toward person 1 is along -Z.
  joints[1].slice(0, 5, 6).select(1, r_wrist).select(1, 2).fill_(1.5 - 0.4);
  EXPECT_NEAR(measure(joints, 1, ActionMeasure::hand_reach), 0.4, 1e-5);
}

using Measures = std::array<std::array<double, n_action_measures>, 2>;

Measures made_up(double hand_of_person_2) {
  Measures m{};
  m[1][static_cast<size_t>(ActionMeasure::hand_above_head)] = hand_of_person_2;
  return m;
}

TEST(ActionSpecs, TheMeasureThatSetsAKindApartIsChosen) {
  std::vector<Measures> measures;
  std::vector<std::string> kinds;
  for (int c = 0; c < 8; ++c) {
    measures.push_back(made_up(0.2 + 0.02 * c));  // person 2 waves: its hand 0.2-0.34 m above its head
    kinds.push_back("wave");
    measures.push_back(made_up(-0.3 + 0.01 * c));  // a talk: hands below the head
    kinds.push_back("talk");
  }
  const auto specs = derive_action_specs(measures, kinds);
  ASSERT_TRUE(specs.at("wave")[1].has_value());
  const ActionSpec& wave = *specs.at("wave")[1];
  EXPECT_EQ(wave.measure, ActionMeasure::hand_above_head);
  EXPECT_EQ(wave.person, 1);
  EXPECT_NEAR(wave.threshold, 0.2, 1e-9);
  EXPECT_DOUBLE_EQ(wave.kind_rate, 1.0);
  EXPECT_DOUBLE_EQ(wave.others_rate, 0.0);
  EXPECT_EQ(wave.clips, 8);
  EXPECT_FALSE(specs.at("wave")[0].has_value());  // person 1 does the same in both kinds
  EXPECT_FALSE(specs.at("talk")[1].has_value());  // lower hands set nothing apart: measures grow with actions
  EXPECT_NE(describe_action_spec(wave).find("person 2: hand_above_head >= 0.20 m"), std::string::npos);

  const auto raised = raise_hand(test::face_to_face(40), 1, 10, 20, 0.25);
  EXPECT_TRUE(action_happens(raised, wave, fps));
  EXPECT_FALSE(action_happens(raise_hand(test::face_to_face(40), 1, 10, 20, 0.1), wave, fps));
}

TEST(ActionSpecs, AKindWithFewClipsOrAWeakMarginHasNone) {
  std::vector<Measures> measures;
  std::vector<std::string> kinds;
  for (int c = 0; c < min_action_clips - 1; ++c) {
    measures.push_back(made_up(0.3));
    kinds.push_back("rare");
  }
  for (int c = 0; c < 10; ++c) {
    measures.push_back(made_up(c % 2 ? 0.3 : -0.3));  // some clips of both kinds raise the hand
    kinds.push_back(c < 5 ? "half" : "other");
  }
  const auto specs = derive_action_specs(measures, kinds);
  EXPECT_FALSE(specs.at("rare")[1].has_value());
  EXPECT_FALSE(specs.at("half")[1].has_value());
}

TEST(ActionSpecs, AFolderIsReadThroughItsKinds) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("hitmm_action_data_" + std::to_string(::getpid()));
  fs::remove_all(root);
  std::string kinds, ids;
  for (int i = 0; i < 12; ++i) {
    const std::string id = "clip" + std::to_string(i);
    const bool wave = i % 2 == 0;
    auto joints = test::face_to_face(45);
    if (wave) joints = raise_hand(joints, 1, 10, 30, 0.2 + 0.01 * i);
    const std::string caption = wave ? "one waves, the other waves back" : "two people stand";
    write_interhuman_clip(root.string(), id, Interaction::from_joints(joints, caption), {caption});
    kinds += id + "\t" + (wave ? "wave" : "stand") + "\n";
    ids += id + "\n";
  }
  for (const char* split : {"train.txt", "val.txt", "test.txt"}) write_file_atomic((root / split).string(), ids);
  write_file_atomic((root / "ignore_list.txt").string(), "");
  write_file_atomic((root / "kinds.tsv").string(), kinds);
  const auto specs = derive_action_specs({root.string()}, fps);
  ASSERT_TRUE(specs.at("wave")[1].has_value());
  EXPECT_EQ(specs.at("wave")[1]->measure, ActionMeasure::hand_above_head);
  EXPECT_NEAR(specs.at("wave")[1]->threshold, 0.2, 0.02);
  EXPECT_EQ(specs.at("wave")[1]->clips, 6);
  fs::remove_all(root);
}

TEST(ActionMeasures, BadInputIsRefused) {
  test::expect_error<InvalidArgument>([] { action_measures(at::zeros({2, 10, 21, 3}), 0, fps); },
                                      {"joints [2, T >= 1, 22, 3]"});
  test::expect_error<InvalidArgument>([] { action_measures(test::face_to_face(5), 2, fps); },
                                      {"person must be 0 or 1"});
  test::expect_error<InvalidArgument>([] { derive_action_specs(std::vector<Measures>(2), {"one"}); },
                                      {"one kind per clip"});
}

}  // namespace
}  // namespace hitmm
