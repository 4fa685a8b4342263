// A tiny, randomly initialised model folder for the sample-layer tests: every stage present and
// consistent, small enough that a generate call takes milliseconds.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>

#include "hitmm/sample/random_model.h"

namespace hitmm::test {

struct TinySizes {
  int64_t codes = 32;
  int64_t layers = 3;
  int64_t width = 16;
};

inline std::string make_tiny_model(const std::string& name, const TinySizes& s = {}) {
  namespace fs = std::filesystem;
  // One folder per process: ctest runs test processes in parallel.
  const fs::path dir = fs::temp_directory_path() / ("hitmm_tiny_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RandomModelSpec spec;
  spec.seed = 3;
  spec.tokenizer.conv.width = s.width;
  spec.tokenizer.conv.depth = 1;
  spec.tokenizer.quantizer.n_layers = s.layers;
  spec.tokenizer.quantizer.n_codes = s.codes;
  spec.tokenizer.quantizer.code_dim = s.width;
  spec.text_width = s.width;
  spec.text_layers = 1;
  spec.text_heads = 2;
  for (auto* c : {&spec.tmt.latent, &spec.trt.latent}) *c = 32;
  for (auto* c : {&spec.tmt.layers, &spec.trt.layers}) *c = 1;
  for (auto* c : {&spec.tmt.heads, &spec.trt.heads}) *c = 2;
  for (auto* c : {&spec.tmt.ff, &spec.trt.ff}) *c = 64;
  write_random_model(dir.string(), spec);
  return dir.string();
}

}  // namespace hitmm::test
