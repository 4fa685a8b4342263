// A tiny InterHuman-format dataset for the trainers' tests: 5 training clips and 1 test clip of
// smooth random two-person motion, written once per test process.
#pragma once
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "hitmm/data/interhuman_files.h"
#include "hitmm/motion/atomic_file.h"
#include "hitmm/motion/interaction.h"
#include "../test_support.h"

namespace hitmm::test {

inline std::string tiny_dataset() {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(::testing::TempDir()) / "train_tiny";
  if (fs::exists(root / "test.txt")) return root.string();
  std::string train, test;
  for (int i = 0; i < 6; ++i) {
    auto in = Interaction::from_joints(smooth_pair(70 + 5 * i, 300 + i));
    write_interhuman_clip(root.string(), std::to_string(i), in, {i % 2 ? "two people move" : "two people wave"});
    (i < 5 ? train : test) += std::to_string(i) + "\n";
  }
  write_file_atomic((root / "train.txt").string(), train);
  write_file_atomic((root / "val.txt").string(), "");
  write_file_atomic((root / "test.txt").string(), test);
  return root.string();
}

}  // namespace hitmm::test
