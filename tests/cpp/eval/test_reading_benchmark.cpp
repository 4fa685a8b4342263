// `hitmm bench readings`: a caption counts as understood when its sentence vector is nearest its
// own kind's mean over the training captions; held-out captions are graded beside in-template ones.
#include <gtest/gtest.h>

#include <filesystem>

#include "../data/accuracy_test_support.h"
#include "../test_errors.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/errors.h"
#include "hitmm/data/interhuman_files.h"
#include "hitmm/eval/reading_benchmark.h"

namespace hitmm {
namespace {

namespace fs = std::filesystem;

// Training: two handshakes and two waves. Held out: a handshake phrased as a handshake, and one
// "held-out" caption that says a wave, which must be taken for the wave kind.
std::string reading_folder() {
  const fs::path root = fs::temp_directory_path() / ("hitmm_reading_data_" + std::to_string(::getpid()));
  if (fs::exists(root / "kinds.tsv")) return root.string();
  struct Clip {
    const char* id;
    const char* kind;
    const char* caption;
    const char* held_out;
  };
  const Clip clips[] = {{"t0", "handshake", "two people shake hands", ""},
                        {"t1", "handshake", "one person shakes the other person s hand", ""},
                        {"t2", "wave", "one person waves and the other waves back", ""},
                        {"t3", "wave", "two people wave at each other", ""},
                        {"h0", "handshake", "two people shake hands", "two people shake right hands"},
                        {"h1", "handshake", "one person shakes the other person s hand", "one person waves and the other waves back"}};
  std::string kinds, train, test;
  fs::create_directories(root / "annots_phrasing");
  for (const auto& c : clips) {
    const auto joints = test::face_to_face(40);
    write_interhuman_clip(root.string(), c.id, Interaction::from_joints(joints, c.caption), {c.caption});
    kinds += std::string(c.id) + "\t" + c.kind + "\n";
    (c.id[0] == 't' ? train : test) += std::string(c.id) + "\n";
    if (*c.held_out) write_file_atomic((root / "annots_phrasing" / (std::string(c.id) + ".txt")).string(), std::string(c.held_out) + "\n");
  }
  write_file_atomic((root / "train.txt").string(), train);
  write_file_atomic((root / "val.txt").string(), test);
  write_file_atomic((root / "test.txt").string(), test);
  write_file_atomic((root / "test_phrasing.txt").string(), test);
  write_file_atomic((root / "ignore_list.txt").string(), "");
  write_file_atomic((root / "kinds.tsv").string(), kinds);
  return root.string();
}

TEST(ReadingBenchmark, ACaptionIsUnderstoodWhenNearestItsOwnKind) {
  ReadingBenchmarkOptions o;
  o.data = reading_folder();
  const auto r = benchmark_readings(o);
  EXPECT_EQ(r.kinds, 2);
  EXPECT_EQ(r.training_captions, 4);
  EXPECT_EQ(r.captions, 2);
  ASSERT_TRUE(r.has_held_out);
  ASSERT_EQ(r.rows.size(), 1u);  // only handshakes are graded
  const auto& row = r.rows.front();
  EXPECT_EQ(row.kind, "handshake");
  EXPECT_DOUBLE_EQ(row.in_template, 1.0);
  EXPECT_DOUBLE_EQ(row.held_out, 0.5) << "the caption saying a wave is taken for one";
  EXPECT_EQ(row.held_out_mistaken_for, "wave");
  EXPECT_DOUBLE_EQ(r.held_out, 0.5);
  const auto table = format_reading_benchmark(r);
  EXPECT_NE(table.find("| handshake (2) | 1.00 | 0.50 |"), std::string::npos) << table;
  EXPECT_NE(reading_benchmark_json(r).find("\"held_out_mistaken_for\":\"wave\""), std::string::npos);

  o.split = "test";  // no held-out captions graded
  const auto plain = benchmark_readings(o);
  EXPECT_FALSE(plain.has_held_out);
  EXPECT_EQ(format_reading_benchmark(plain).find("held-out"), std::string::npos);
}

TEST(ReadingBenchmark, BadOptionsAreRefused) {
  ReadingBenchmarkOptions o;
  test::expect_error<InvalidArgument>([&] { benchmark_readings(o); }, {"--data"});
  o.data = fs::temp_directory_path().string();
  test::expect_error<InvalidArgument>([&] { benchmark_readings(o); }, {"kinds.tsv"});
}

}  // namespace
}  // namespace hitmm
