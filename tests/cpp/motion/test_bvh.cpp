#include <ATen/ATen.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/motion/bvh.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/skeleton.h"
#include "../test_errors.h"

namespace {

using hitmm::test::expect_error;

namespace fs = std::filesystem;
using Quat = std::array<double, 4>;
using Vec3 = std::array<double, 3>;
constexpr double kPi = 3.14159265358979323846;

std::string cmu_path(const std::string& name) {
  return std::string(HITMM_TEST_DATA_DIR) + "/cmu/" + name;
}

std::vector<std::string> cmu_files() {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(std::string(HITMM_TEST_DATA_DIR) + "/cmu")) {
    if (entry.path().extension() == ".bvh") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// A fresh directory for one test, removed with everything in it at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = fs::temp_directory_path() /
           ("hitmm_bvh_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};


void expect_bvh_error(const std::string& text, const std::vector<std::string>& parts) {
  expect_error<hitmm::FormatError>([&] { hitmm::parse_bvh(text, "bad.bvh"); }, parts);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

Quat quat_multiply(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

Quat axis_quat(int axis, double degrees) {
  const double half = degrees * kPi / 360.0;
  Quat q{std::cos(half), 0.0, 0.0, 0.0};
  q[1 + axis] = std::sin(half);
  return q;
}

// The quaternion of R = Rz(z) * Ry(y) * Rx(x), angles in degrees.
Quat euler_zyx_to_quat(double z, double y, double x) {
  return quat_multiply(quat_multiply(axis_quat(2, z), axis_quat(1, y)), axis_quat(0, x));
}

Vec3 quat_rotate(const Quat& q, const Vec3& v) {
  const Vec3 u{q[1], q[2], q[3]};
  const Vec3 t{2 * (u[1] * v[2] - u[2] * v[1]), 2 * (u[2] * v[0] - u[0] * v[2]),
               2 * (u[0] * v[1] - u[1] * v[0])};
  return {v[0] + q[0] * t[0] + (u[1] * t[2] - u[2] * t[1]),
          v[1] + q[0] * t[1] + (u[2] * t[0] - u[0] * t[2]),
          v[2] + q[0] * t[2] + (u[0] * t[1] - u[1] * t[0])};
}

double distance_up_to_sign(const Quat& a, const Quat& b) {
  double plus = 0.0, minus = 0.0;
  for (int i = 0; i < 4; ++i) {
    plus = std::max(plus, std::abs(a[i] - b[i]));
    minus = std::max(minus, std::abs(a[i] + b[i]));
  }
  return std::min(plus, minus);
}

Quat normalized(const Quat& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}

// ---------------------------------------------------------------------------------------------
// Reading the CMU files

TEST(BvhRead, CmuFilesHaveTheExpectedLayout) {
  const std::vector<std::string> files = cmu_files();
  ASSERT_GE(files.size(), 2u);
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    const hitmm::BvhData data = hitmm::read_bvh(path);
    EXPECT_EQ(data.n_frames, 244);
    EXPECT_NEAR(data.frame_time, 0.0083333, 1e-12);
    ASSERT_EQ(data.joints.size(), 31u);
    EXPECT_EQ(data.joints[0].name, "Hips");
    EXPECT_EQ(data.joints[0].parent, -1);
    EXPECT_EQ(data.n_channels, 96);
    EXPECT_EQ(data.motion.size(), 244u * 96u);
    EXPECT_EQ(data.joints[0].channels.size(), 6u);
    for (size_t j = 1; j < data.joints.size(); ++j) {
      EXPECT_EQ(data.joints[j].channels.size(), 3u);
      EXPECT_GE(data.joints[j].parent, 0);
      EXPECT_LT(data.joints[j].parent, static_cast<int>(j));
      EXPECT_EQ(data.joints[j].channel_start, 6 + 3 * static_cast<int>(j - 1));
    }
    EXPECT_EQ(data.find_joint("Head"), data.find_joint("Neck1") + 1);
    EXPECT_EQ(data.find_joint("NoSuchJoint"), -1);
  }
}

TEST(BvhRead, CmuValuesAndEndSites) {
  const hitmm::BvhData data = hitmm::read_bvh(cmu_path("20_07.bvh"));
  EXPECT_DOUBLE_EQ(data.motion[0], 3.0012);
  EXPECT_DOUBLE_EQ(data.motion[1], 17.0299);
  EXPECT_DOUBLE_EQ(data.motion[2], -16.7113);
  const hitmm::BvhJoint& left_up_leg = data.joints[data.find_joint("LeftUpLeg")];
  EXPECT_DOUBLE_EQ(left_up_leg.offset[0], 1.37959);
  EXPECT_DOUBLE_EQ(left_up_leg.offset[1], -1.78713);
  const hitmm::BvhJoint& head = data.joints[data.find_joint("Head")];
  EXPECT_TRUE(head.has_end_site);
  EXPECT_DOUBLE_EQ(head.end_site[1], 1.61266);
  EXPECT_FALSE(data.joints[0].has_end_site);
  const std::vector<hitmm::BvhChannel> zyx = {
      hitmm::BvhChannel::Zrotation, hitmm::BvhChannel::Yrotation, hitmm::BvhChannel::Xrotation};
  EXPECT_EQ(head.channels, zyx);
}

TEST(BvhRead, CmuGlobalPositionsAreSane) {
  for (const std::string& path : cmu_files()) {
    SCOPED_TRACE(path);
    const hitmm::BvhData data = hitmm::read_bvh(path);
    const at::Tensor positions = data.global_positions();
    ASSERT_EQ(positions.sizes(), (at::IntArrayRef{244, 31, 3}));
    EXPECT_EQ(positions.scalar_type(), at::kDouble);
    EXPECT_TRUE(at::isfinite(positions).all().item<bool>());
    const auto p = positions.accessor<double, 3>();
    const int hips = data.find_joint("Hips");
    const int head = data.find_joint("Head");
    EXPECT_GT(p[0][head][1], p[0][hips][1] + 5.0);
    for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(p[0][hips][a], data.motion[a]);
    for (size_t j = 1; j < data.joints.size(); ++j) {
      const auto& offset = data.joints[j].offset;
      const double rest =
          std::sqrt(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2]);
      const at::Tensor bone =
          positions.select(1, static_cast<int64_t>(j)) - positions.select(1, data.joints[j].parent);
      const at::Tensor lengths = at::linalg_vector_norm(bone, 2, {-1});
      EXPECT_LT((lengths - rest).abs().max().item<double>(), 1e-9) << data.joints[j].name;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// A hand-written file: several roots, mixed channel orders, position channels on a child

const char* kHandWritten =
    "HIERARCHY\r\n"
    "ROOT Base\n"
    "{\r\n"
    "\tOFFSET 1 2 3\r\n"
    "  CHANNELS 6 Xposition Yposition Zposition Xrotation Zrotation Yrotation\n"
    "\tJOINT Mid\n"
    "\t{\n"
    "\t\tOFFSET 0 2.0 -0.00000\r\n"
    "\t\tCHANNELS 6 Yrotation Xposition Yposition Zposition Zrotation Xrotation\n"
    "\t\tEnd Site\n"
    "\t\t{\n"
    "\t\t\tOFFSET 0 .5 0\n"
    "\t\t}\n"
    "\t}\n"
    "\tJOINT Side\r\n"
    "\t{\r\n"
    "\t\tOFFSET 1 0 0\n"
    "\t\tCHANNELS 3 Xrotation Zrotation Yrotation\n"
    "\t\tJOINT Tip\n"
    "\t\t{\n"
    "\t\t\tOFFSET 0 1 0\n"
    "\t\t\tCHANNELS 3 Yrotation Zrotation Xrotation\n"
    "\t\t\tEnd Site\n"
    "\t\t\t{\n"
    "\t\t\t\tOFFSET 0 1 0\n"
    "\t\t\t}\n"
    "\t\t}\n"
    "\t}\n"
    "}\n"
    "ROOT Second\n"
    "{\n"
    "  OFFSET 5 0 0\n"
    "  CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "  JOINT Leaf\n"
    "  {\n"
    "    OFFSET 1 0 0\n"
    "    CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 1 0 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\r\n"
    "Frames:\t2\r\n"
    "Frame Time: .5\r\n"
    "0 0 0 0 0 0  -0.00000 0 0 0 0 0  0 0 0  0 0 0  0 0 0  0 0 0\r\n"
    "10 0 0 90 90 0  0 0 0 1 90 0  90 90 0  0 0 0  0 90 90  0 0 0\n";

TEST(BvhRead, HandWrittenHierarchy) {
  const hitmm::BvhData data = hitmm::parse_bvh(kHandWritten, "hand.bvh");
  ASSERT_EQ(data.joints.size(), 6u);
  const std::vector<int> parents = {-1, 0, 0, 2, -1, 4};
  for (size_t j = 0; j < parents.size(); ++j) EXPECT_EQ(data.joints[j].parent, parents[j]);
  EXPECT_EQ(data.n_channels, 24);
  EXPECT_EQ(data.n_frames, 2);
  EXPECT_DOUBLE_EQ(data.frame_time, 0.5);
  EXPECT_EQ(data.joints[1].channel_start, 6);
  EXPECT_EQ(data.joints[1].channels[0], hitmm::BvhChannel::Yrotation);
  EXPECT_TRUE(data.joints[1].has_end_site);
  EXPECT_DOUBLE_EQ(data.joints[1].end_site[1], 0.5);
  EXPECT_FALSE(data.joints[2].has_end_site);
  EXPECT_EQ(data.find_joint("Leaf"), 5);
}

TEST(BvhRead, HandWrittenGlobalPositions) {
  const at::Tensor positions = hitmm::parse_bvh(kHandWritten, "hand.bvh").global_positions();
  ASSERT_EQ(positions.sizes(), (at::IntArrayRef{2, 6, 3}));
  // Frame 0: no rotation, so every joint sits at the sum of the offsets above it.
  // Frame 1, by hand (Rz90: (x,y,z) -> (-y,x,z), Rx90: (x,y,z) -> (x,-z,y),
  // Ry90: (x,y,z) -> (z,y,-x)):
  //   Base   = (1,2,3) + (10,0,0) = (11,2,3), R_base = Rx90 * Rz90
  //   Mid    = Base + R_base * ((0,2,0) + (0,0,1)) = (11,2,3) + (-2,-1,0) = (9,1,3)
  //   Side   = Base + R_base * (1,0,0) = (11,2,3) + (0,0,1) = (11,2,4), R_side = Rx90 * Rz90
  //   Tip    = Side + R_base * R_side * (0,1,0) = (11,2,4) + (0,0,-1) = (11,2,3)
  //   Second = (5,0,0), R_second = Rz0 * Rx90 * Ry90
  //   Leaf   = Second + R_second * (1,0,0) = (5,0,0) + (0,1,0) = (5,1,0)
  const std::vector<std::vector<double>> expected = {{1, 2, 3},  {1, 4, 3},  {2, 2, 3},  {2, 3, 3},
                                                     {5, 0, 0},  {6, 0, 0},  {11, 2, 3}, {9, 1, 3},
                                                     {11, 2, 4}, {11, 2, 3}, {5, 0, 0},  {5, 1, 0}};
  const auto p = positions.accessor<double, 3>();
  for (int f = 0; f < 2; ++f) {
    for (int j = 0; j < 6; ++j) {
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(p[f][j][a], expected[f * 6 + j][a], 1e-12) << "frame " << f << " joint " << j;
      }
    }
  }
}

TEST(BvhRead, CompactLayoutOnFewLines) {
  const std::string text =
      "HIERARCHY\nROOT A {\nOFFSET 0 0 0 CHANNELS 3 Xposition Yposition Zposition\n"
      "End Site { OFFSET 0 0 1 }\n}\nMOTION\nFrames: 1\nFrame Time: 1e-2\n1 2 3\n";
  expect_bvh_error(text, {"bad.bvh:3:", "OFFSET needs 3 values, found 8"});
  const std::string fixed = replaced(text, "0 0 0 CHANNELS", "0 0 0\nCHANNELS");
  const hitmm::BvhData data = hitmm::parse_bvh(fixed, "compact.bvh");
  EXPECT_TRUE(data.joints[0].has_end_site);
  EXPECT_DOUBLE_EQ(data.joints[0].end_site[2], 1.0);
  EXPECT_DOUBLE_EQ(data.frame_time, 0.01);
  EXPECT_DOUBLE_EQ(data.global_positions()[0][0][2].item<double>(), 3.0);
}

TEST(BvhRead, ZeroFramesAndNoTrailingNewline) {
  std::string text = kHandWritten;
  text = text.substr(0, text.find("Frames:")) + "Frames: 0\nFrame Time: 0.01";
  const hitmm::BvhData data = hitmm::parse_bvh(text, "empty_motion.bvh");
  EXPECT_EQ(data.n_frames, 0);
  EXPECT_TRUE(data.motion.empty());
  EXPECT_EQ(data.global_positions().sizes(), (at::IntArrayRef{0, 6, 3}));
}

TEST(BvhRead, InconsistentHandBuiltDataIsRefused) {
  hitmm::BvhData data = hitmm::parse_bvh(kHandWritten, "hand.bvh");
  data.motion.pop_back();
  EXPECT_THROW(data.global_positions(), hitmm::InvalidArgument);
  data = hitmm::parse_bvh(kHandWritten, "hand.bvh");
  data.joints[3].parent = 7;
  EXPECT_THROW(data.global_positions(), hitmm::InvalidArgument);
  data = hitmm::parse_bvh(kHandWritten, "hand.bvh");
  data.joints[5].channel_start = 23;
  EXPECT_THROW(data.global_positions(), hitmm::InvalidArgument);
}

// ---------------------------------------------------------------------------------------------
// Writing

struct WrittenMotion {
  at::Tensor offsets;    // [22, 3]
  at::Tensor rotations;  // [T, 22, 4]
  at::Tensor root_pos;   // [T, 3]
};

// Seeded random offsets, positions and rotations, with gimbal-lock cases in the first frames.
WrittenMotion make_motion() {
  std::mt19937 rng(1234);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  const std::vector<std::array<double, 3>> locked = {
      {30, 90, 40},         {-20, -90, 10},       {10, 89.99999, 50}, {70, -89.9999, -60},
      {0, 90, 0},           {180, 0, 0},          {0, 0, 180},        {-45, 90, -135},
      {120, -89.99999, 80}, {179.5, 89.5, -179.5}};
  const int frames = 12;
  WrittenMotion m;
  m.offsets = at::empty({22, 3}, at::kDouble);
  m.rotations = at::empty({frames, 22, 4}, at::kDouble);
  m.root_pos = at::empty({frames, 3}, at::kDouble);
  auto o = m.offsets.accessor<double, 2>();
  auto r = m.rotations.accessor<double, 3>();
  auto p = m.root_pos.accessor<double, 2>();
  for (int j = 0; j < 22; ++j) {
    for (int a = 0; a < 3; ++a) o[j][a] = j == 0 ? 0.0 : 0.2 * normal(rng);
  }
  for (int f = 0; f < frames; ++f) {
    for (int a = 0; a < 3; ++a) p[f][a] = normal(rng);
    for (int j = 0; j < 22; ++j) {
      const auto& e = locked[(f * 22 + j) % locked.size()];
      const bool use_locked = (f + j) % 3 == 0;
      const Quat q = use_locked ? euler_zyx_to_quat(e[0], e[1], e[2])
                                : euler_zyx_to_quat(angle(rng), angle(rng) / 2, angle(rng));
      for (int k = 0; k < 4; ++k) r[f][j][k] = q[k];
    }
  }
  return m;
}

Quat quat_at(const at::Tensor& rotations, int f, int j) {
  const auto r = rotations.accessor<double, 3>();
  return {r[f][j][0], r[f][j][1], r[f][j][2], r[f][j][3]};
}

TEST(BvhWrite, RoundTripKeepsSkeletonRootAndRotations) {
  TempDir dir;
  const WrittenMotion m = make_motion();
  const std::string path = dir.file("round_trip.bvh");
  hitmm::write_bvh(path, m.offsets, m.rotations, m.root_pos, 30.0);
  const hitmm::BvhData data = hitmm::read_bvh(path);
  ASSERT_EQ(data.joints.size(), 22u);
  EXPECT_EQ(data.n_frames, 12);
  EXPECT_NEAR(data.frame_time, 1.0 / 30.0, 1e-9);
  EXPECT_EQ(data.n_channels, 6 + 21 * 3);
  const auto o = m.offsets.accessor<double, 2>();
  const auto root = m.root_pos.accessor<double, 2>();
  for (int j = 0; j < 22; ++j) {
    SCOPED_TRACE(hitmm::joint_names[j]);
    const int k = data.find_joint(hitmm::joint_names[j]);
    ASSERT_GE(k, 0);
    const hitmm::BvhJoint& joint = data.joints[k];
    const int parent = hitmm::joint_parents[j];
    EXPECT_EQ(joint.parent, parent < 0 ? -1 : data.find_joint(hitmm::joint_names[parent]));
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(joint.offset[a], o[j][a], 1e-6);
    const int rot = joint.channel_start + (j == 0 ? 3 : 0);
    for (int f = 0; f < data.n_frames; ++f) {
      const double* row = data.motion.data() + f * data.n_channels;
      const Quat back = euler_zyx_to_quat(row[rot], row[rot + 1], row[rot + 2]);
      EXPECT_LT(distance_up_to_sign(back, normalized(quat_at(m.rotations, f, j))), 1e-5)
          << "frame " << f << " Z " << row[rot] << " Y " << row[rot + 1] << " X " << row[rot + 2];
      if (j == 0) {
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(row[a], root[f][a], 1e-6);
      }
    }
  }
}

TEST(BvhWrite, LeavesHaveEndSitesAlongTheBone) {
  TempDir dir;
  const WrittenMotion m = make_motion();
  const std::string path = dir.file("leaves.bvh");
  hitmm::write_bvh(path, m.offsets, m.rotations, m.root_pos, 20.0);
  const hitmm::BvhData data = hitmm::read_bvh(path);
  for (const hitmm::Joint leaf :
       {hitmm::head, hitmm::l_foot, hitmm::r_foot, hitmm::l_wrist, hitmm::r_wrist}) {
    const hitmm::BvhJoint& joint = data.joints[data.find_joint(hitmm::joint_names[leaf])];
    ASSERT_TRUE(joint.has_end_site) << joint.name;
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(joint.end_site[a], 0.5 * joint.offset[a], 1e-6);
  }
  int end_sites = 0;
  for (const hitmm::BvhJoint& joint : data.joints) end_sites += joint.has_end_site;
  EXPECT_EQ(end_sites, 5);
}

TEST(BvhWrite, GlobalPositionsMatchQuaternionForwardKinematics) {
  TempDir dir;
  const WrittenMotion m = make_motion();
  const std::string path = dir.file("fk.bvh");
  hitmm::write_bvh(path, m.offsets, m.rotations, m.root_pos, 30.0);
  const hitmm::BvhData data = hitmm::read_bvh(path);
  const auto positions = data.global_positions();
  const auto p = positions.accessor<double, 3>();
  const auto o = m.offsets.accessor<double, 2>();
  const auto root = m.root_pos.accessor<double, 2>();
  for (int f = 0; f < data.n_frames; ++f) {
    std::array<Quat, 22> global{};
    std::array<Vec3, 22> expected{};
    for (int j = 0; j < 22; ++j) {
      const Quat local = normalized(quat_at(m.rotations, f, j));
      const int parent = hitmm::joint_parents[j];
      if (parent < 0) {
        global[j] = local;
        expected[j] = {root[f][0], root[f][1], root[f][2]};
      } else {
        global[j] = quat_multiply(global[parent], local);
        const Vec3 moved = quat_rotate(global[parent], {o[j][0], o[j][1], o[j][2]});
        for (int a = 0; a < 3; ++a) expected[j][a] = expected[parent][a] + moved[a];
      }
      const int k = data.find_joint(hitmm::joint_names[j]);
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(p[f][k][a], expected[j][a], 1e-5);
    }
  }
}

TEST(BvhWrite, InvalidArgumentsAreRefused) {
  TempDir dir;
  const WrittenMotion m = make_motion();
  const std::string path = dir.file("bad.bvh");
  expect_error<hitmm::InvalidArgument>(
      [&] { hitmm::write_bvh(path, m.offsets.narrow(0, 0, 21), m.rotations, m.root_pos, 30); },
      {"offsets", "[22, 3]", "[21, 3]"});
  expect_error<hitmm::InvalidArgument>(
      [&] { hitmm::write_bvh(path, m.offsets, m.rotations.narrow(2, 0, 3), m.root_pos, 30); },
      {"rotations", "[T, 22, 4]", "[12, 22, 3]"});
  expect_error<hitmm::InvalidArgument>(
      [&] { hitmm::write_bvh(path, m.offsets, m.rotations, m.root_pos.narrow(0, 0, 5), 30); },
      {"root_pos", "[T, 3]", "[5, 3]"});
  at::Tensor nan_rotations = m.rotations.clone();
  nan_rotations[3][4][1] = std::nan("");
  expect_error<hitmm::InvalidArgument>(
      [&] { hitmm::write_bvh(path, m.offsets, nan_rotations, m.root_pos, 30); },
      {"rotations", "NaN"});
  at::Tensor inf_root = m.root_pos.clone();
  inf_root[0][0] = INFINITY;
  expect_error<hitmm::InvalidArgument>(
      [&] { hitmm::write_bvh(path, m.offsets, m.rotations, inf_root, 30); }, {"root_pos"});
  expect_error<hitmm::InvalidArgument>(
      [&] {
        hitmm::write_bvh(path, m.offsets, at::zeros({2, 22, 4}), m.root_pos.narrow(0, 0, 2), 30);
      },
      {"zero quaternion"});
  for (const double fps : {0.0, -30.0, static_cast<double>(NAN)}) {
    expect_error<hitmm::InvalidArgument>(
        [&] { hitmm::write_bvh(path, m.offsets, m.rotations, m.root_pos, fps); }, {"fps"});
  }
  EXPECT_FALSE(fs::exists(path));
  expect_error<hitmm::IoError>(
      [&] { hitmm::write_bvh(dir.file("missing/x.bvh"), m.offsets, m.rotations, m.root_pos, 30); },
      {dir.file("missing/x.bvh")});
}

TEST(BvhWrite, AcceptsFloat32AndZeroFrames) {
  TempDir dir;
  const WrittenMotion m = make_motion();
  const std::string path = dir.file("float.bvh");
  hitmm::write_bvh(path, m.offsets.to(at::kFloat), m.rotations.to(at::kFloat),
                   m.root_pos.to(at::kFloat), 60.0);
  EXPECT_EQ(hitmm::read_bvh(path).n_frames, 12);
  hitmm::write_bvh(path, m.offsets, m.rotations.narrow(0, 0, 0), m.root_pos.narrow(0, 0, 0), 60.0);
  const hitmm::BvhData empty = hitmm::read_bvh(path);
  EXPECT_EQ(empty.n_frames, 0);
  EXPECT_EQ(empty.joints.size(), 22u);
}

// ---------------------------------------------------------------------------------------------
// Malformed files: a FormatError naming the file, the line and what is wrong

const char* kSmall =
    "HIERARCHY\n"                                                                 // 1
    "ROOT Hips\n"                                                                 // 2
    "{\n"                                                                         // 3
    "  OFFSET 0 0 0\n"                                                            // 4
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"  // 5
    "  JOINT Spine\n"                                                             // 6
    "  {\n"                                                                       // 7
    "    OFFSET 0 1 0\n"                                                          // 8
    "    CHANNELS 3 Zrotation Yrotation Xrotation\n"                              // 9
    "    End Site\n"                                                              // 10
    "    {\n"                                                                     // 11
    "      OFFSET 0 1 0\n"                                                        // 12
    "    }\n"                                                                     // 13
    "  }\n"                                                                       // 14
    "}\n"                                                                         // 15
    "MOTION\n"                                                                    // 16
    "Frames: 2\n"                                                                 // 17
    "Frame Time: 0.1\n"                                                           // 18
    "0 0 0 0 0 0 0 0 0\n"                                                         // 19
    "1 2 3 4 5 6 7 8 9\n";                                                        // 20

TEST(BvhErrors, SmallFileParses) {
  const hitmm::BvhData data = hitmm::parse_bvh(kSmall, "small.bvh");
  EXPECT_EQ(data.n_frames, 2);
  EXPECT_EQ(data.n_channels, 9);
}

TEST(BvhErrors, TruncatedMotion) {
  expect_bvh_error(replaced(kSmall, "1 2 3 4 5 6 7 8 9\n", ""),
                   {"bad.bvh:19:", "truncated", "Frames: 2", "only 1 motion rows"});
  const std::string cmu = hitmm::read_file(cmu_path("20_07.bvh"), hitmm::file_limits::checkpoint);
  const std::string cut = cmu.substr(0, cmu.find("\n", cmu.find("Frame Time")) + 1);
  expect_bvh_error(cut, {"bad.bvh:187:", "truncated", "Frames: 244", "only 0 motion rows"});
  expect_bvh_error(cmu.substr(0, cmu.find('\n', 2000) + 1),
                   {"bad.bvh:", "unbalanced braces: end of file inside"});
}

TEST(BvhErrors, WrongValueCountInARow) {
  expect_bvh_error(replaced(kSmall, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8"),
                   {"bad.bvh:20: expected 9 values in motion row 2, found 8"});
  expect_bvh_error(replaced(kSmall, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8 9 10"),
                   {"bad.bvh:20: expected 9 values in motion row 2, found 10"});
  expect_bvh_error(std::string(kSmall) + "1 2 3 4 5 6 7 8 9\n",
                   {"bad.bvh:21:", "more motion rows than 'Frames: 2'"});
}

TEST(BvhErrors, WrongChannelCount) {
  expect_bvh_error(replaced(kSmall, "CHANNELS 6", "CHANNELS 5"),
                   {"bad.bvh:5:", "CHANNELS says 5 but lists 6 channel names"});
  expect_bvh_error(replaced(kSmall, "CHANNELS 3", "CHANNELS 7"),
                   {"bad.bvh:9:", "CHANNELS count must be an integer from 0 to 6", "'7'"});
  expect_bvh_error(replaced(kSmall, "Yrotation Xrotation\n    End", "Yrotation Yrotation\n    End"),
                   {"bad.bvh:9:", "'Yrotation' listed twice"});
}

TEST(BvhErrors, UnknownChannelName) {
  expect_bvh_error(replaced(kSmall, "Xrotation\n  JOINT", "Wrotation\n  JOINT"),
                   {"bad.bvh:5:", "unknown channel name 'Wrotation'"});
}

TEST(BvhErrors, NonNumericAndNonFiniteValues) {
  expect_bvh_error(replaced(kSmall, "1 2 3 4 5", "1 2 3 4 abc"),
                   {"bad.bvh:20:", "expected a number", "motion row 2", "'abc'"});
  expect_bvh_error(replaced(kSmall, "1 2 3 4 5", "1 2 3 4 nan"),
                   {"bad.bvh:20:", "not finite", "'nan'"});
  expect_bvh_error(replaced(kSmall, "1 2 3 4 5", "1 2 3 4 -inf"), {"bad.bvh:20:", "not finite"});
  expect_bvh_error(replaced(kSmall, "1 2 3 4 5", "1 2 3 4 1e999"), {"bad.bvh:20:", "'1e999'"});
  expect_bvh_error(replaced(kSmall, "OFFSET 0 1 0\n    CHANNELS", "OFFSET 0 x 0\n    CHANNELS"),
                   {"bad.bvh:8:", "OFFSET", "'x'"});
  expect_bvh_error(replaced(kSmall, "OFFSET 0 1 0\n    CHANNELS", "OFFSET 0 1\n    CHANNELS"),
                   {"bad.bvh:8:", "OFFSET needs 3 values, found 2"});
}

TEST(BvhErrors, MissingSectionsAndBraces) {
  expect_bvh_error(replaced(kSmall, "HIERARCHY\n", ""), {"bad.bvh:1:", "missing HIERARCHY"});
  expect_bvh_error(std::string(kSmall).substr(0, std::string(kSmall).find("MOTION")),
                   {"bad.bvh:15:", "missing MOTION"});
  expect_bvh_error(replaced(kSmall, "  }\n}\n", "  }\n"),
                   {"bad.bvh:15:", "unbalanced braces", "joint 'Hips' opened at line 2"});
  expect_bvh_error(replaced(kSmall, "}\nMOTION", "}\n}\nMOTION"),
                   {"bad.bvh:16:", "expected ROOT or MOTION"});
  expect_bvh_error(replaced(kSmall, "  {\n    OFFSET 0 1 0", "    OFFSET 0 1 0"),
                   {"bad.bvh:7:", "expected '{' after JOINT 'Spine'", "'OFFSET'"});
  expect_bvh_error(replaced(kSmall, "    CHANNELS 3 Zrotation Yrotation Xrotation\n", ""),
                   {"bad.bvh:", "joint 'Spine' needs OFFSET and CHANNELS before 'End'"});
  expect_bvh_error("HIERARCHY\nMOTION\nFrames: 0\nFrame Time: 1\n", {"bad.bvh:2:", "no ROOT"});
}

TEST(BvhErrors, BadFramesAndFrameTime) {
  expect_bvh_error(replaced(kSmall, "Frames: 2", "Frames: -2"),
                   {"bad.bvh:17:", "'Frames:' must be a non-negative integer", "'-2'"});
  expect_bvh_error(replaced(kSmall, "Frames: 2", "Frames: 2.5"), {"bad.bvh:17:", "'2.5'"});
  expect_bvh_error(replaced(kSmall, "Frames: 2", "Frames: 99999999999"),
                   {"bad.bvh:17:", "at most 10000000"});
  expect_bvh_error(replaced(kSmall, "Frames: 2", "Frame: 2"),
                   {"bad.bvh:17:", "expected 'Frames:'"});
  expect_bvh_error(replaced(kSmall, "Frame Time: 0.1", "Frame Time: 0"),
                   {"bad.bvh:18:", "'Frame Time:' must be a positive number", "'0'"});
  expect_bvh_error(replaced(kSmall, "Frame Time: 0.1", "Frame Time: -0.1"),
                   {"bad.bvh:18:", "positive"});
  expect_bvh_error(replaced(kSmall, "Frame Time: 0.1", "Frame Time: nan"),
                   {"bad.bvh:18:", "positive"});
  expect_bvh_error(replaced(kSmall, "Frame Time: 0.1", "FrameTime: 0.1"),
                   {"bad.bvh:18:", "expected 'Frame Time:'"});
}

TEST(BvhErrors, TooManyJoints) {
  std::string text = "HIERARCHY\n";
  for (int j = 0; j < 10001; ++j)
    text += "ROOT J" + std::to_string(j) + "\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\n";
  text += "MOTION\nFrames: 0\nFrame Time: 1\n";
  expect_bvh_error(text, {"bad.bvh:", "more than 10000 joints"});
}

TEST(BvhErrors, EmptyAndMissingFiles) {
  TempDir dir;
  const std::string empty = dir.file("empty.bvh");
  hitmm::write_file_atomic(empty, "");
  expect_error<hitmm::FormatError>([&] { hitmm::read_bvh(empty); }, {empty, "empty file"});
  hitmm::write_file_atomic(empty, " \r\n\t\n");
  expect_error<hitmm::FormatError>([&] { hitmm::read_bvh(empty); }, {empty, "empty file"});
  const std::string missing = dir.file("missing.bvh");
  expect_error<hitmm::IoError>([&] { hitmm::read_bvh(missing); }, {missing, "No such file"});
  expect_error<hitmm::IoError>([&] { hitmm::read_bvh(dir.path.string()); }, {dir.path.string()});
}

TEST(BvhErrors, FileNameIsInTheMessage) {
  TempDir dir;
  const std::string path = dir.file("named.bvh");
  hitmm::write_file_atomic(path, replaced(kSmall, "1 2 3 4 5", "1 2 3 4 ?"));
  expect_error<hitmm::FormatError>([&] { hitmm::read_bvh(path); }, {path + ":20:"});
}

}  // namespace
