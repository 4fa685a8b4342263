#include <gtest/gtest.h>

#include <ATen/ATen.h>
#include <nlohmann/json.hpp>

#include "hitmm/data/interhuman_files.h"
#include "hitmm/motion/bvh.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/interaction.h"
#include "hitmm/motion/interaction_io.h"
#include "hitmm/motion/npy.h"
#include "../test_support.h"

namespace hitmm {
namespace {

double max_abs(const at::Tensor& a, const at::Tensor& b) {
  return (a.to(at::kDouble) - b.to(at::kDouble)).abs().max().item<double>();
}

Interaction sample(int64_t T = 30) {
  return Interaction::from_joints(test::smooth_pair(T, 11), "one waves, the other waves back", 42);
}

TEST(Interaction, FromJointsFillsEveryField) {
  auto in = sample();
  EXPECT_EQ(in.n_frames(), 30);
  EXPECT_EQ(in.rotations.sizes(), (at::IntArrayRef{2, 30, 22, 4}));
  EXPECT_EQ(in.contacts.sizes(), (at::IntArrayRef{2, 30, 4}));
  EXPECT_EQ(in.seed, 42);
  EXPECT_DOUBLE_EQ(in.fps, 30.0);
  auto offsets = in.offsets(1);
  EXPECT_NEAR(offsets[l_knee].norm().item<double>(), default_offsets()[l_knee].norm().item<double>() * 0.9,
              1e-4);
}

TEST(Interaction, ValidationNamesTheField) {
  {  // given rotations are kept as they are; contacts come from the feet as with from_joints
    auto joints = test::smooth_pair(20, 3);
    auto rotations = at::randn({2, 20, 22, 4});
    rotations = rotations / rotations.norm(2, -1, true);
    auto made = Interaction::from_motion(joints, rotations, "x", 1);
    EXPECT_TRUE(made.rotations.equal(rotations));
    EXPECT_TRUE(made.contacts.equal(Interaction::from_joints(joints).contacts));
    EXPECT_THROW(Interaction::from_motion(joints, rotations.narrow(1, 0, 19)), InvalidArgument);
  }
  EXPECT_THROW(Interaction::from_joints(at::zeros({1, 5, 22, 3})), InvalidArgument);
  EXPECT_THROW(Interaction::from_joints(at::zeros({2, 1, 22, 3})), InvalidArgument);
  auto bad = test::smooth_pair(5, 1);
  bad[0][2][3][1] = std::numeric_limits<float>::quiet_NaN();
  try {
    Interaction::from_joints(bad);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("joints"), std::string::npos) << e.what();
  }
  auto in = sample(5);
  in.fps = 0;
  EXPECT_THROW(in.validate(), InvalidArgument);
  EXPECT_THROW(in.offsets(2), InvalidArgument);
}

TEST(InteractionIo, JsonRoundTrip) {
  auto in = sample();
  const std::string path = ::testing::TempDir() + "/hitmm_interaction.json";
  save_interaction_json(in, path);
  auto back = load_interaction_json(path);
  EXPECT_EQ(back.text, in.text);
  EXPECT_EQ(back.seed, in.seed);
  EXPECT_EQ(back.n_frames(), in.n_frames());
  EXPECT_LT(max_abs(back.joints, in.joints), 1e-6);
  EXPECT_LT(max_abs(back.rotations, in.rotations), 1e-6);
  EXPECT_TRUE(at::equal(back.contacts, in.contacts));
}

TEST(InteractionIo, JsonWithoutRotationsRecoversThem) {
  const std::string text = interaction_to_json(sample(10));
  auto full = interaction_from_json(text, "full.json");
  auto j = nlohmann::json::parse(text);
  for (auto& person : j["persons"]) {
    person.erase("rotations");
    person.erase("contacts");
  }
  auto recovered = interaction_from_json(j.dump(), "stripped.json");
  EXPECT_LT(max_abs(recovered.joints, full.joints), 1e-6);
  EXPECT_LT(max_abs(recovered.rotations, full.rotations), 1e-4);
  EXPECT_TRUE(at::equal(recovered.contacts, full.contacts));
}

TEST(InteractionIo, TheReadingIsAnOptionalStringField) {
  auto in = sample(10);
  EXPECT_FALSE(nlohmann::json::parse(interaction_to_json(in)).contains("reading"));  // "" is not written
  EXPECT_EQ(interaction_from_json(interaction_to_json(in), "plain.json").reading, "");
  in.reading = "\"two old friends hug warmly\" (embrace -> hug; unknown: old)";
  const std::string text = interaction_to_json(in);
  EXPECT_EQ(nlohmann::json::parse(text)["reading"], in.reading);
  EXPECT_EQ(interaction_from_json(text, "read.json").reading, in.reading);
  auto j = nlohmann::json::parse(text);
  j["reading"] = 3;
  try {
    interaction_from_json(j.dump(), "bad_reading.json");
    FAIL() << "expected FormatError";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_reading.json: \"reading\" must be a string"), std::string::npos)
        << e.what();
  }
}

TEST(InteractionIo, BadJsonIsAFormatErrorNamingTheFile) {
  for (const std::string bad :
       {std::string("not json"), std::string(R"({"format":"other"})"),
        std::string(R"({"format":"hitmm.interaction","version":1,"persons":[]})"),
        std::string(R"({"format":"hitmm.interaction","version":1,"persons":[{"joints":[[1,2]]},{}]})")}) {
    try {
      interaction_from_json(bad, "scene.json");
      FAIL() << "expected FormatError for " << bad;
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find("scene.json"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(load_interaction_json(::testing::TempDir() + "/no_such_file.json"), IoError);
}

TEST(InteractionIo, BvhExportReproducesTheJoints) {
  auto in = sample();
  const std::string path = ::testing::TempDir() + "/hitmm_person2.bvh";
  save_interaction_bvh(in, 1, path);
  auto bvh = read_bvh(path);
  ASSERT_EQ(bvh.n_frames, 30);
  ASSERT_EQ(bvh.joints.size(), static_cast<size_t>(n_joints));
  EXPECT_NEAR(bvh.frame_time, 1.0 / 30.0, 1e-6);
  auto positions = bvh.global_positions().to(at::kFloat);  // [T, 22, 3] metres, file order
  std::vector<int64_t> order;
  for (const char* name : joint_names) order.push_back(bvh.find_joint(name));
  EXPECT_LT(max_abs(positions.index_select(1, at::tensor(order)), in.joints[1]), 1e-3);
}

TEST(InteractionIo, InterHumanClipRoundTrip) {
  auto in = sample(20);
  const std::string root = ::testing::TempDir() + "/hitmm_interhuman";
  write_interhuman_clip(root, "7", in, {"first caption", "second caption"});
  auto raw = read_npy(root + "/motions_processed/person1/7.npy");
  EXPECT_EQ(raw.sizes(), (at::IntArrayRef{20, interhuman_raw_min_columns}));
  auto back = read_interhuman_clip(root, "7");
  EXPECT_EQ(back.text, "first caption");
  auto floor_shift = in.joints.select(-1, 1).min().item<double>();
  auto expected = in.joints.clone();
  expected.select(-1, 1).sub_(floor_shift);
  EXPECT_LT(max_abs(back.joints, expected), 1e-5);
  auto r_in = quat_to_matrix(in.rotations.slice(2, 1));
  auto r_back = quat_to_matrix(back.rotations.slice(2, 1));
  EXPECT_LT(max_abs(r_in, r_back), 1e-5);
  EXPECT_THROW(read_interhuman_clip(root, "8"), IoError);
}

}  // namespace
}  // namespace hitmm
