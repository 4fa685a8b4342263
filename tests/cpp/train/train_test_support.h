// Shared by the trainers' tests: a tiny InterHuman-format dataset (5 training clips and 1 test
// clip of smooth random two-person motion, written once per test process), a tiny tokenizer
// config file, and a model folder holding only a tiny random tokenizer.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "hitmm/data/interhuman_files.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/motion/interaction.h"
#include "hitmm/sample/random_model.h"
#include "hitmm/tokenizer/tokenizer_config.h"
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

// A tiny tokenizer config (3 layers of 32 codes x 16 dims, width 32) as a JSON file; without
// dead-code resets when dead_code_resets is false.
inline std::string tiny_tokenizer_config(bool dead_code_resets = true) {
  const std::string path = ::testing::TempDir() + "/tiny_tokenizer_" + (dead_code_resets ? "" : "no_reset_") +
                           std::to_string(::getpid()) + ".json";
  TokenizerConfig c = TokenizerConfig::default_config();
  c.name = "tiny";
  c.conv.width = 32;
  c.conv.depth = 1;
  c.quantizer.n_layers = 3;
  c.quantizer.n_codes = 32;
  c.quantizer.code_dim = 16;
  if (!dead_code_resets) c.quantizer.dead_code_threshold = 0.0;
  write_file_atomic(path, c.to_json());
  return path;
}

// A model folder holding only a (random, tiny) tokenizer, for the generator stages' trainers.
inline std::string tokenizer_only_model(const std::string& name, int64_t n_codes = 32) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RandomModelSpec spec;
  spec.tokenizer.conv.width = 16;
  spec.tokenizer.conv.depth = 1;
  spec.tokenizer.quantizer.n_layers = 3;
  spec.tokenizer.quantizer.n_codes = n_codes;
  spec.tokenizer.quantizer.code_dim = 16;
  write_random_model(dir.string(), spec);
  for (const char* f : {"text_encoder.pt", "tmt.ckpt", "trt.ckpt", "length.ckpt", "placement.ckpt", "manifest.json"}) {
    fs::remove(dir / f);
  }
  return dir.string();
}

}  // namespace hitmm::test
