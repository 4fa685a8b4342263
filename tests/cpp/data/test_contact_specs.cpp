// A kind's defining contact read from the data: kinds.tsv / contacts.tsv, the joint pairs, their
// touch distance (the trunk rule), height range and duration; malformed files are refused.
#include <gtest/gtest.h>

#include <filesystem>

#include "accuracy_test_support.h"
#include "hitmm/data/contact_specs.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/errors.h"
#include "../test_errors.h"

namespace hitmm {
namespace {

namespace fs = std::filesystem;

TEST(ContactSpecs, TrunkJointsAreTheTorsosNotTheHeadOrLimbs) {
  for (int j : {pelvis, l_hip, r_hip, spine1, spine2, spine3, neck, l_collar, r_collar, l_shoulder, r_shoulder}) {
    EXPECT_TRUE(is_trunk_joint(j)) << joint_names[j];
  }
  for (int j : {head, l_wrist, r_wrist, l_elbow, r_knee, l_foot}) EXPECT_FALSE(is_trunk_joint(j)) << joint_names[j];
  EXPECT_DOUBLE_EQ(touch_distance_m(spine3, spine3), 0.10);
  EXPECT_DOUBLE_EQ(touch_distance_m(r_wrist, r_shoulder), 0.05);
  EXPECT_DOUBLE_EQ(touch_distance_m(r_wrist, r_wrist), 0.05);
}

TEST(ContactSpecs, DerivedFromTheDataFolder) {
  const auto root = test::handshake_folder();
  const auto kinds = read_data_kinds(root);
  EXPECT_EQ(kinds.kind("clip0"), "handshake");
  EXPECT_EQ(kinds.kind("clip3"), "wave");
  EXPECT_EQ(kinds.kind("nowhere"), "unknown");
  ASSERT_EQ(kinds.contacts_of.at("clip1").size(), 1u);

  const auto specs = derive_contact_specs({root});
  ASSERT_EQ(specs.size(), 1u);  // the wave has no contacts
  const auto& spec = specs.at("handshake");
  EXPECT_EQ(spec.clips, 3);
  ASSERT_EQ(spec.pairs.size(), 1u);
  ASSERT_EQ(spec.patterns.size(), 1u);
  const auto& p = spec.pairs[0];
  EXPECT_EQ(p.joint_a, r_wrist);
  EXPECT_EQ(p.joint_b, r_wrist);
  EXPECT_DOUBLE_EQ(p.touch_m, hand_touch_m);
  // 20 frames at each of 0.98, 1.00, 1.02 m: the 5th and 95th percentiles are 0.98 and 1.02,
  // widened by 5 cm each side.
  EXPECT_NEAR(p.height_lo_m, 0.98 - height_margin_m, 1e-5);
  EXPECT_NEAR(p.height_hi_m, 1.02 + height_margin_m, 1e-5);
  EXPECT_EQ(p.min_frames, 10);  // half of 20 frames in contact
  EXPECT_NEAR(spec.onset_fraction, 20.0 / 60.0, 1e-9);
  EXPECT_NEAR(spec.pelvis_distance_m, 1.0, 1e-5);
  EXPECT_NE(describe_contact_spec(spec).find("r_wrist-r_wrist 5 cm"), std::string::npos);
}

TEST(ContactSpecs, MalformedRowsAreRefusedNamingTheFile) {
  const fs::path root = fs::temp_directory_path() / ("hitmm_bad_contacts_" + std::to_string(::getpid()));
  fs::create_directories(root);
  write_file_atomic((root / "contacts.tsv").string(), "c0\thandshake\t30\t21\t20\t39\n");
  test::expect_error<FormatError>([&] { read_data_kinds(root.string()); }, {"contacts.tsv", "joint 30", "0-21"});
  write_file_atomic((root / "contacts.tsv").string(), "c0\thandshake\t21\t21\t40\t39\n");
  test::expect_error<FormatError>([&] { read_data_kinds(root.string()); }, {"contacts.tsv", "first <= last"});
  write_file_atomic((root / "contacts.tsv").string(), "c0\thandshake\t21\tx\t20\t39\n");
  test::expect_error<FormatError>([&] { read_data_kinds(root.string()); }, {"contacts.tsv", "'x' is not an integer"});
  write_file_atomic((root / "contacts.tsv").string(), "c0\thandshake\t21\n");
  test::expect_error<FormatError>([&] { read_data_kinds(root.string()); }, {"contacts.tsv", "6 columns"});
  fs::remove_all(root);
}

}  // namespace
}  // namespace hitmm
