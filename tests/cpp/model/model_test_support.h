// Helpers shared by the model-layer tests.
#pragma once
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>
#include <vector>

#include "hitmm/motion/errors.h"

namespace hitmm {

// Expects `body` to throw InvalidArgument whose message contains `needle`.
template <typename F>
void expect_invalid(F&& body, const std::string& needle) {
  try {
    body();
    ADD_FAILURE() << "expected InvalidArgument mentioning \"" << needle << "\"";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

// A [n] int64 tensor holding `values`.
inline torch::Tensor longs(std::initializer_list<int64_t> values) {
  std::vector<int64_t> v(values);
  return torch::from_blob(v.data(), {static_cast<int64_t>(v.size())}, torch::kLong).clone();
}

}  // namespace hitmm
