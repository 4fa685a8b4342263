// Inputs of a hostile or unlucky user (issue 26): devices and oversized files refused before a
// byte is read, wrong JSON types and inconsistent fields named, zero quaternions and invalid
// UTF-8 refused, temporary files of a killed writer cleaned up.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <ATen/ATen.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/utf8.h"
#include "hitmm/motion/bvh.h"
#include "hitmm/motion/interaction.h"
#include "hitmm/motion/interaction_io.h"
#include "hitmm/motion/npy.h"
#include "../test_errors.h"
#include "../test_support.h"

namespace hitmm {
namespace {

namespace fs = std::filesystem;
using test::expect_error;

struct Folder {
  fs::path path = fs::temp_directory_path() / ("hitmm_hostile_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Folder() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

Interaction sample() { return Interaction::from_joints(test::smooth_pair(20, 5), "two people wave", 7); }

TEST(BoundedRead, DevicesAndFifosAreRefusedBeforeReading) {
  expect_error<IoError>([] { read_file("/dev/zero", 1 << 20); }, {"/dev/zero", "not a regular file"});
  expect_error<IoError>([] { load_interaction_json("/dev/zero"); }, {"/dev/zero", "not a regular file"});
  expect_error<IoError>([] { read_bvh("/dev/zero"); }, {"/dev/zero"});
  expect_error<IoError>([] { read_npy("/dev/zero"); }, {"/dev/zero"});
  Folder dir;
  const std::string fifo = (dir.path / "pipe.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_error<IoError>([&] { load_interaction_json(fifo); }, {"pipe.json", "not a regular file"});
  expect_error<IoError>([&] { read_file(dir.path.string(), 1 << 20); }, {"directory"});
}

TEST(AtomicFile, DevicesFifosAndFoldersAreNeverReplaced) {
  Folder dir;
  const std::string fifo = (dir.path / "out.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_error<IoError>([&] { write_file_atomic(fifo, "{}"); }, {"out.json", "not a regular file"});
  struct stat info {};
  ASSERT_EQ(::stat(fifo.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
  expect_error<IoError>([&] { write_file_atomic(dir.path.string(), "{}"); }, {"not a regular file"});
  EXPECT_TRUE(fs::is_directory(dir.path));
  expect_error<IoError>([&] { write_file_atomic((dir.path / "out.json" / "x").string(), "{}"); }, {"out.json"});
  size_t left = 0;
  for (const auto& e : fs::directory_iterator(dir.path)) left += e.path().filename() != "out.json";
  EXPECT_EQ(left, 0u);
}

TEST(BoundedRead, FilesOverTheLimitAreRefusedNamingTheLimit) {
  Folder dir;
  const std::string path = (dir.path / "big.txt").string();
  write_file_atomic(path, std::string(3 << 20, 'x'));
  expect_error<FormatError>([&] { read_file(path, 2 << 20); }, {"big.txt", "2 MiB"});
  EXPECT_EQ(read_file(path, 3 << 20).size(), size_t{3} << 20);
  expect_error<FormatError>([&] { check_file_to_read(path, 100); }, {"big.txt", "100 bytes"});
}

nlohmann::json sample_json() { return nlohmann::json::parse(interaction_to_json(sample())); }

std::string with(const char* key, const nlohmann::json& value) {
  auto j = sample_json();
  j[key] = value;
  return j.dump();
}

TEST(InteractionJson, WrongTypesAndInconsistentCountsNameTheField) {
  const auto bad = [](const std::string& text, const std::string& needle) {
    expect_error<FormatError>([&] { interaction_from_json(text, "clip.json"); }, {"clip.json", needle});
  };
  bad(with("version", "1"), "version");
  bad(with("version", 2), "version");
  bad(with("fps", "thirty"), "fps");
  bad(with("text", 5), "text");
  bad(with("seed", "seven"), "seed");
  bad(with("seed", -2), "seed");
  bad(with("seed", nlohmann::json(uint64_t{1} << 63)), "seed");
  bad(with("format", 3), "format");
  bad(with("n_frames", 19), "n_frames");
  bad(with("n_frames", "20"), "n_frames");
  auto persons_not_objects = sample_json();
  persons_not_objects["persons"] = {1, 2};
  bad(persons_not_objects.dump(), "persons[0]");
  EXPECT_EQ(interaction_from_json(with("n_frames", 20), "clip.json").n_frames(), 20);
  EXPECT_EQ(interaction_from_json(with("seed", INT64_MAX), "clip.json").seed, INT64_MAX);
}

TEST(InteractionJson, ZeroQuaternionsAreRefused) {
  auto j = sample_json();
  j["persons"][1]["rotations"][4][6] = {0.0, 0.0, 0.0, 0.0};
  expect_error<FormatError>([&] { interaction_from_json(j.dump(), "zero.json"); },
                            {"zero.json", "person 1, frame 4, joint 6", "zero quaternion"});
  auto in = sample();
  in.rotations = in.rotations.clone();
  in.rotations[0][2][0].zero_();
  expect_error<InvalidArgument>([&] { in.validate(); }, {"zero quaternion"});
}

TEST(InteractionJson, InvalidUtf8TextIsRefusedNotDumped) {
  expect_error<InvalidArgument>([] { Interaction::from_joints(test::smooth_pair(20, 5), "two \xff people"); },
                                {"text", "invalid UTF-8 at byte 4"});
  auto in = sample();
  in.text = "caf\xc3";
  expect_error<InvalidArgument>([&] { interaction_to_json(in); }, {"text", "UTF-8"});
  Folder dir;
  expect_error<InvalidArgument>([&] { save_interaction_json(in, (dir.path / "x.json").string()); }, {"UTF-8"});
  EXPECT_FALSE(fs::exists(dir.path / "x.json"));
  in.text = "ok";
  in.reading = "\xed\xa0\x80";  // an encoded surrogate
  expect_error<InvalidArgument>([&] { in.validate(); }, {"reading"});
  EXPECT_EQ(first_invalid_utf8("ab\xe2\x82"), 2u);
  EXPECT_TRUE(is_valid_utf8("\xe2\x82\xac euro"));
}

TEST(InteractionJson, SeedsBelowMinusOneAreRefused) {
  auto in = sample();
  in.seed = -5;
  expect_error<InvalidArgument>([&] { in.validate(); }, {"seed = -5"});
}

TEST(AtomicFile, TemporaryFilesOfDeadWritersAreRemoved) {
  Folder dir;
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // its pid now names no process
  const auto touch = [&](const std::string& name) { std::ofstream(dir.path / name) << "x"; };
  const std::string orphan = "tmt.state.tmp." + std::to_string(child) + ".0";
  const std::string live = "tmt.ckpt.tmp." + std::to_string(::getpid()) + ".3";
  touch(orphan);
  touch(live);
  touch("notes.tmp.txt");
  touch("tmt.state");
  const auto removed = remove_orphaned_temp_files(dir.path.string());
  ASSERT_EQ(removed.size(), 1u);
  EXPECT_EQ(fs::path(removed[0]).filename(), orphan);
  EXPECT_FALSE(fs::exists(dir.path / orphan));
  for (const char* kept : {"notes.tmp.txt", "tmt.state"}) EXPECT_TRUE(fs::exists(dir.path / kept)) << kept;
  EXPECT_TRUE(fs::exists(dir.path / live));
  EXPECT_TRUE(remove_orphaned_temp_files((dir.path / "missing").string()).empty());
}

}  // namespace
}  // namespace hitmm
